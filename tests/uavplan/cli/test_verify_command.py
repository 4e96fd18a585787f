"""Tests of ``uavplan solve --certificate``, ``--require-optimal`` and ``uavplan verify``."""

import copy
import json

import pytest
from tampered import CLAIMS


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
    assert (ran.code, ran.err) == (0, "") and ran.out.endswith(
        "certificate: every checked claim holds; not checked: optimality (run with --resolve)\n"
    )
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
    assert out["complete"] is True and out["unchecked"] == []
    assert out["checked"][-1] == (
        "optimality (the answer is complete and every point optimal): re-proved by milp, the "
        "same answer"
    )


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
    assert (ran.returncode, ran.stdout) == (
        0,
        "certificate: every checked claim holds; not checked: optimality (run with --resolve)\n",
    )


def test_export_model_quiet_says_nothing(run_cli):
    """export-model --quiet writes the file and prints nothing."""
    ran = run_cli("export-model", "dataset2", "--budget", "12", "-o", "d2.mps", "--quiet")
    assert (ran.code, ran.out, ran.err) == (0, "", "") and (ran.folder / "d2.mps").stat().st_size


@pytest.fixture(scope="module")
def milp_certificate(tmp_path_factory):
    """A 40-point instance in i.csv whose front has two points, certified by the MILP in
    c.json (``--resolve`` re-solves it by label-setting, in milliseconds)."""
    import uavplan
    from uavplan.model import load, write_instance

    from helpers import random_instance

    folder = tmp_path_factory.mktemp("milp")
    write_instance(random_instance(5, n=40), folder / "i.csv")
    inst = load(folder / "i.csv")
    uavplan.solve(inst, method="milp", certificate=folder / "c.json", source=folder / "i.csv")
    return json.loads((folder / "c.json").read_text()), inst


@pytest.mark.parametrize("resolve", [False, True], ids=["plain", "resolve"])
@pytest.mark.parametrize("claim", CLAIMS, ids=lambda c: c.what)
def test_each_false_claim_is_exit_1_or_named_as_not_checked(
    run_cli, milp_certificate, claim, resolve
):
    """verify of each class of false claim: exit 1 naming it, or exit 0 with the claim listed
    as not checked and a last line that says so, never "every claim holds"."""
    doc, inst = milp_certificate
    (run_cli("--help").folder / "bad.json").write_text(json.dumps(claim.apply(doc, inst)))
    ran = run_cli("verify", "bad.json", *(["--resolve"] if resolve else []))
    expected = claim.resolved if resolve else claim.plain
    assert (ran.code, ran.err) == (expected.code, ""), ran.out
    assert all(words in ran.out for words in expected.words), ran.out
    assert "every claim holds" not in ran.out
    quiet = run_cli("verify", "bad.json", "--quiet", *(["--resolve"] if resolve else []))
    assert quiet.code == expected.code and "every claim holds" not in quiet.out
    out = run_cli("verify", "bad.json", "--json", *(["--resolve"] if resolve else [])).json()
    assert out["complete"] is False and out["holds"] is (expected.code == 0)


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (lambda d: (d["solve"].__setitem__("objective", "bogus"), d["front"].reverse()),
         "field solve.objective: 'bogus' is not one of ['pareto', "),
        (lambda d: d["solve"].__setitem__("backend", "gurobi"),
         "field solve.backend: 'gurobi' is not one of ['highs', "),
        (lambda d: d["solve"].__setitem__("formulation", "mtz"),
         "field solve.formulation: 'mtz' is not one of ['big-m', "),
        (lambda d: d["solve"].__setitem__("method", "simplex"),
         "field solve.method: 'simplex' is not one of ['label', "),
        (lambda d: d.__setitem__("status", "proved"),
         "field status: 'proved' is not one of ['optimal', "),
        (lambda d: d["instance"]["parameters"].__setitem__("gamma", 1.0),
         "field instance.parameters: Additional properties are not allowed ('gamma' was "),
        (lambda d: d["front"][0]["waypoints"][1].__setitem__("note", "x"),
         "field front[0].waypoints[1]: Additional properties are not allowed ('note' was "),
    ],
)  # fmt: skip
def test_an_unknown_name_or_key_is_exit_2_naming_the_field(run_cli, milp_certificate, change,
                                                           message):  # fmt: skip
    """An unknown objective (the front reversed besides), backend, formulation, method or
    status, or an unknown key in a nested object: exit 2, one line naming the field, with
    or without --resolve."""
    doc = copy.deepcopy(milp_certificate[0])
    change(doc)
    (run_cli("--help").folder / "bad.json").write_text(json.dumps(doc))
    for resolve in ([], ["--resolve"]):
        ran = run_cli("verify", "bad.json", *resolve)
        assert (ran.code, ran.out) == (2, "") and ran.err.count("\n") == 1
        assert ran.err.startswith(f"uavplan: error: bad.json: {message}"), ran.err


def test_the_reported_certificates_are_exit_2_naming_the_field(run_cli, certificate):
    """Data set 1's certificate with an unknown key in instance.turning, a cap of 1e999 and a
    probability fraction 1/0: exit 2 naming the field, not a pass and not a crash (exit 3)."""
    text = certificate.read_text()
    doc = json.loads(text)
    turning = copy.deepcopy(doc)
    turning["solve"]["problem"] = 2
    turning["instance"]["turning"] = {"radius": 200.0, "heading_at_a": None,
                                      "model": "geometric", "extra": 1}  # fmt: skip
    cases = [
        (json.dumps(turning), "field instance.turning: Additional properties are not allowed"),
        (json.dumps(doc).replace('"reliability": null', '"reliability": {"success": 0.8, '
                                 '"cap": 1e999}'),
         "field instance.reliability.cap: a number beyond the range of a double"),
    ]  # fmt: skip
    point = doc["front"][0]
    point.update(probability=1.0, probability_fraction="1/0")
    cases.append((json.dumps(doc), "field front[0].probability_fraction: '1/0' does not match"))
    for text, message in cases:
        (certificate.parent / "bad.json").write_text(text)
        ran = run_cli("verify", "bad.json")
        assert (ran.code, ran.out) == (2, ""), ran.err
        assert ran.err.startswith(f"uavplan: error: bad.json: {message}"), ran.err
