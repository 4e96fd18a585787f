"""Tests of ``uavplan solve --certificate``, ``--require-optimal`` and ``uavplan verify``."""

import json

import pytest


@pytest.fixture
def certificate(run_cli):
    """Data set 1's front certified by label-setting, in c.json."""
    ran = run_cli("solve", "dataset1", "--certificate", "c.json", "--quiet")
    assert ran.code == 0 and "certificate written to c.json" in ran.out
    return ran.folder / "c.json"


def tampered(path, change):
    """Write a tampered copy of the certificate at ``path`` next to it and return its name."""
    doc = json.loads(path.read_text())
    change(doc)
    out = path.with_name("bad.json")
    out.write_text(json.dumps(doc))
    return out.name


def test_a_certificate_verifies_and_three_tampered_copies_fail(run_cli, certificate):
    """verify: 0 for the certificate; 1 naming the claim for a changed path point, a changed
    parameter and a shortened length."""
    ran = run_cli("verify", "c.json")
    assert (ran.code, ran.err) == (0, "") and ran.out.endswith("certificate: every claim holds\n")
    cases = [
        (lambda d: d["front"][0]["path"].__setitem__(2, 250),
         "FAILED: front point 1 (8 corrections): the path is infeasible: "),
        (lambda d: d["instance"]["parameters"].__setitem__("alpha1", 30.0),
         "the points, the parameters or the no-fly zones are not those certified (dataset1 "
         "has alpha1 = 25.0, not 30.0)\n"),
        (lambda d: d["front"][1].__setitem__("length", 103000.0),
         "FAILED: front point 2 (9 corrections): length is 103000.0, the checker's 103516.88"),
    ]  # fmt: skip
    for change, failure in cases:
        ran = run_cli("verify", tampered(certificate, change))
        assert ran.code == 1 and ran.err == ""
        assert failure in ran.out, ran.out


@pytest.mark.slow
def test_verify_resolve_and_json(run_cli, certificate):
    """--resolve re-solves by the MILP; --json gives the verdict as one strict JSON object."""
    ran = run_cli("verify", "c.json", "dataset1", "--resolve", "--json")
    assert ran.code == 0
    out = json.loads(ran.out)
    assert out["holds"] is True and out["failures"] == []
    assert out["checked"][-1] == "re-solve by milp: the same front"


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("{", "bad.json: not a JSON document"),
        ('{"format": "uavplan-certificate"}', "bad.json: field (the document): 'format_version'"),
        ("[]", "bad.json: field (the document): [] is not of type 'object'"),
    ],
)
def test_a_malformed_certificate_is_exit_2_in_one_line(run_cli, text, message):
    """Not JSON, missing fields or the wrong type: exit 2, one line naming the file."""
    (run_cli("solve", "--help").folder / "bad.json").write_text(text)
    ran = run_cli("verify", "bad.json")
    assert ran.code == 2 and ran.out == "" and ran.err.count("\n") == 1
    assert ran.err.startswith(f"uavplan: error: {message}"), ran.err


def test_verify_usage(run_cli, certificate):
    """--time-limit only with --resolve; a missing certificate file is exit 2."""
    ran = run_cli("verify", "c.json", "--time-limit", "5")
    assert ran.code == 2 and "--time-limit: only used with --resolve" in ran.err
    ran = run_cli("verify", "none.json")
    assert ran.code == 2 and "none.json: cannot be read" in ran.err


def test_require_optimal_makes_an_unproved_answer_exit_4(run_cli):
    """A heuristic's path is not a proof: exit 4 with one line; a proved front is 0; no path
    is still 1."""
    ran = run_cli("solve", "dataset2", "--method", "ga", "--require-optimal", "--quiet")
    assert ran.code == 4
    assert ran.err == (
        "uavplan: not proved optimal (--require-optimal): status feasible; not proved: the "
        "points with 12 corrections\n"
    )
    assert run_cli("solve", "dataset2", "--require-optimal", "--quiet").code == 0
    ran = run_cli("solve", "dataset2", "--delta", "1", "--require-optimal", "--quiet")
    assert ran.code == 1


def test_the_certificate_target_is_refused_before_solving(run_cli):
    """A certificate that cannot be written: exit 2 and nothing solved or written."""
    ran = run_cli("solve", "dataset1", "--certificate", "c.txt")
    assert ran.code == 2 and ran.out == ""
    assert ran.err == "uavplan: error: c.txt: the file name must end in .json\n"
    assert ran.written() == []


def test_a_certificate_of_standard_input_records_no_source(tmp_path, processes):
    """An instance read from '-' cannot be reopened: the certificate names no source, and
    verify is given the instance instead."""
    import sys

    uavplan = [sys.executable, "-m", "uavplan"]
    text = processes.run([*uavplan, "convert", "dataset2", "-o", "-"], capture_output=True,
                          text=True, check=True).stdout  # fmt: skip
    ran = processes.run([*uavplan, "solve", "-", "--certificate", "c.json", "--quiet"],
                         input=text, capture_output=True, text=True, cwd=tmp_path)  # fmt: skip
    assert ran.returncode == 0, ran.stderr
    assert json.loads((tmp_path / "c.json").read_text())["instance"]["source"] is None
    ran = processes.run([*uavplan, "verify", "c.json", "dataset2", "--quiet"],
                         capture_output=True, text=True, cwd=tmp_path)  # fmt: skip
    assert (ran.returncode, ran.stdout) == (0, "certificate: every claim holds\n")


def test_export_model_quiet_says_nothing(run_cli):
    """export-model --quiet writes the file and prints nothing."""
    ran = run_cli("export-model", "dataset2", "--budget", "12", "-o", "d2.mps", "--quiet")
    assert (ran.code, ran.out, ran.err) == (0, "", "") and (ran.folder / "d2.mps").stat().st_size
