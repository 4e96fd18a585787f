"""Tests of ``uavplan report``: the solve's options, the page written, and the exit codes."""

import re

import pytest

import uavplan
from uavplan.cli.parser import build_parser
from uavplan.solvers.certificates.certificate import instance_digest
from uavplan.solvers.pipeline.options import OPTIONS

FLAGGED = [o.flag for o in OPTIONS.values() if o.flag is not None]


def embedded_certificate(text):
    """The certificate the page embeds."""
    import json

    body = re.search(r'<script type="application/json" id="certificate">(.*?)</script>', text, re.S)
    return json.loads(body.group(1))


def test_report_takes_every_solve_option():
    """report offers solve's instance, problem and solve flags, built by the same helpers."""
    parser = build_parser()
    (sub,) = [a for a in parser._actions if a.dest == "command"]
    solve, report = sub.choices["solve"], sub.choices["report"]
    shared = [*FLAGGED, "--method", "--objective", "--problem", "--radius", "--success", "--alpha1"]
    for flag in shared:
        a, b = solve._option_string_actions[flag], report._option_string_actions[flag]
        assert (a.dest, a.choices, a.help, a.default) == (b.dest, b.choices, b.help, b.default)


def test_a_report_is_written_with_exit_0(run_cli, dataset2):
    """With a path: exit 0, the page written, its provenance the solve's certificate."""
    ran = run_cli("report", "dataset2", "--method", "certify", "-o", "d2.html", "--quiet")
    assert (ran.code, ran.out, ran.err) == (0, "", "")
    assert ran.written() == ["d2.html"]
    certificate = embedded_certificate((ran.folder / "d2.html").read_text(encoding="utf-8"))
    assert certificate["instance"]["sha256"] == instance_digest(dataset2)
    assert certificate["instance"]["source"] == "dataset2"
    assert (certificate["solve"]["method"], certificate["status"]) == ("certify", "optimal")
    assert uavplan.verify(certificate).holds


def test_it_says_where_the_report_went(run_cli):
    """Without --quiet: the front's summary and the 'written' line on stdout."""
    ran = run_cli("report", "dataset2", "-o", "r.html")
    assert ran.code == 0 and ran.out.endswith("report written to r.html\n")


def test_no_path_is_exit_1_and_the_page_still_written(run_cli):
    """An instance with no path: exit 1, as solve, and the page says so."""
    ran = run_cli("report", "dataset1", "--alpha2", "9", "--beta1", "9", "-o", "r.html", "--quiet")
    assert ran.code == 1
    assert "No path." in (ran.folder / "r.html").read_text(encoding="utf-8")


@pytest.mark.parametrize(
    ("argv", "words"),
    [
        (["-o", "r.png"], "r.png: the file name must end in .html"),
        (["-o", "missing/r.html"], "does not exist"),
        (["--backend", "highs", "-o", "r.html"], "--backend: not used by method label"),
        (["--problem", "3", "--radius", "100", "-o", "r.html"], "--radius"),
        ([], "the following arguments are required: -o/--output"),
    ],
)
def test_bad_input_is_exit_2_and_nothing_written(run_cli, argv, words):
    """A bad suffix, a missing folder, an option that does not apply: exit 2, one line,
    nothing written."""
    ran = run_cli("report", "dataset2", *argv)
    assert ran.code == 2 and words in ran.err and len(ran.err.splitlines()) == 1
    assert ran.written() == []
