"""Tests of what the commands share: usage errors (one line, exit 2, nothing written), the
registry's OptionError under the flag the user gave, value parsing, strict JSON, and ``-`` for
standard input."""

import io
import math
import sys

import pytest

from uavplan.cli.parser import build_parser
from uavplan.cli.usage import (
    UsageError,
    as_json,
    as_usage,
    flag_of,
    parse_path,
    parse_weights,
    progress_printer,
    reliability_of,
    turning_of,
    writable,
)
from uavplan.model import Parameters, Reliability, Turning, load
from uavplan.model.files import OutputError
from uavplan.model.option_error import OptionError
from uavplan.model.own_format import own_text
from uavplan.solvers.pipeline.options import OPTIONS
from uavplan.solvers.pipeline.task import make_task

from helpers import FIXTURES, E, S, V, make_instance

T, R = Turning(), Reliability()
"""Stand-ins for the turning and reliability the flags build (the registry checks the type)."""

# (solve flags, the same call of registry.task, the flag the error must name)
REGISTRY_REFUSALS = [
    (["--method", "bnb"], dict(method="bnb"), "--method"),
    (["--problem", "3", "--method", "ga"], dict(problem=3, method="ga"), "--method"),
    (["--objective", "tradeoff"], dict(objective="tradeoff"), "--objective"),
    (["--problem", "3", "--objective", "pareto"], dict(problem=3, objective="pareto"),
     "--objective"),
    (["--problem", "3", "--method", "milp", "--objective", "max-probability"],
     dict(problem=3, method="milp", objective="max-probability"), "--method"),
    (["--method", "ga", "--objective", "pareto"], dict(method="ga", objective="pareto"),
     "--objective"),
    (["--objective", "weighted"], dict(objective="weighted"), "--preference"),
    (["--objective", "weighted", "--preference", "1"],
     dict(objective="weighted", preference=1.0), "--preference"),
    (["--preference", "0.5"], dict(preference=0.5), "--preference"),
    (["--method", "astar", "--preference", "0.5"], dict(method="astar", preference=0.5),
     "--preference"),
    (["--method", "ga", "--preference", "1.5"], dict(method="ga", preference=1.5),
     "--preference"),
    (["--time-limit", "-1"], dict(time_limit=-1.0), "--time-limit"),
    (["--method", "label", "--backend", "highs"], dict(method="label", backend="highs"),
     "--backend"),
    (["--problem", "3", "--method", "milp", "--formulation", "big-m"],
     dict(problem=3, method="milp", formulation="big-m"), "--formulation"),
    (["--radius", "300"], dict(turning=T), "--radius"),
    (["--turn-model", "paper"], dict(turning=T), "--turn-model"),
    (["--problem", "3", "--heading-at-a", "1,0,0"], dict(problem=3, turning=T),
     "--heading-at-a"),
    (["--success", "0.5"], dict(reliability=R), "--success"),
    (["--cap", "3"], dict(reliability=R), "--cap"),
    (["--budget", "3"], dict(budget=3), "--budget"),
    (["--problem", "3", "--objective", "max-probability", "--budget", "-1"],
     dict(problem=3, objective="max-probability", budget=-1), "--budget"),
    (["--problem", "2", "--warm", "hint"], dict(problem=2, warm="hint"), "--warm"),
    (["--problem", "2", "--start", "label"], dict(problem=2, start="label"), "--start"),
    (["--problem", "2", "--method", "milp", "--start", "none"],
     dict(problem=2, method="milp", start="none"), "--start"),
    (["--method", "certify", "--start", "label"], dict(method="certify", start="label"),
     "--start"),
    (["--seed", "3"], dict(seed=3), "--seed"),
    (["--method", "astar", "--seed", "3"], dict(method="astar", seed=3), "--seed"),
    (["--problem", "3", "--seed", "1"], dict(problem=3, seed=1), "--seed"),
    (["--method", "ga", "--seed", "-1"], dict(method="ga", seed=-1), "--seed"),
    (["--method", "ga", "--weights", "1,1,1"], dict(method="ga", weights=(1.0, 1.0, 1.0)),
     "--weights"),
    (["--method", "astar", "--weights", "1,2"], dict(method="astar", weights=(1.0, 2.0)),
     "--weights"),
    (["--method", "astar", "--weights", "1,-2,1"],
     dict(method="astar", weights=(1.0, -2.0, 1.0)), "--weights"),
    (["--method", "ga", "--generations", "0"], dict(method="ga", generations=0),
     "--generations"),
    (["--method", "ga", "--population", "2"], dict(method="ga", population=2), "--population"),
]  # fmt: skip


@pytest.mark.parametrize(("flags", "call", "flag"), REGISTRY_REFUSALS)
def test_every_registry_refusal_is_one_usage_line(run_cli, flags, call, flag):
    """A registry refusal is `uavplan: error: --flag: reason`, exit 2, before anything runs."""
    with pytest.raises(OptionError) as refused:
        make_task(**call)
    ran = run_cli("solve", "dataset9", *flags, "--plot", "f.png")
    assert ran.code == 2
    assert ran.err == f"uavplan: error: {flag}: {refused.value.reason}\n"
    assert ran.out == "" and ran.written() == []


def test_refusals_cover_every_flagged_option():
    """The table above refuses every solve option that has a flag of its own."""
    named = {flag for _, _, flag in REGISTRY_REFUSALS}
    flagged = {o.flag for o in OPTIONS.values() if o.flag is not None}
    assert flagged <= named


BAD_INPUT = [
    (["solve", "dataset9"], "dataset9: no such file or bundled instance"),
    (["solve", "--method", "gaa"], "argument --method: invalid choice: 'gaa'"),
    (["solve", "--method", "astar", "--weights", "1,x,1"], "--weights: expected three numbers"),
    (["solve", "--problem", "2", "--radius", "-5"], "--radius: must be a positive number"),
    (["solve", "--radius", "0"], "--radius: must be a positive number"),
    (["solve", "--problem", "2", "--heading-at-a", "1,2"], "--heading-at-a: expected free or"),
    (["solve", "--problem", "2", "--heading-at-a", "0,0,0"], "must not be the zero vector"),
    (["solve", "--problem", "3", "--success", "1.5"], "--success: must be a probability"),
    (["solve", "--problem", "3", "--cap", "-1"], "--cap: must be an error >= 0"),
    (["solve", "--delta", "0"], "--delta: must be positive"),
    (["solve", "--plot", "nowhere/f.png"], "folder 'nowhere' does not exist"),
    (["solve", "--plot", "f.eps"], "f.eps: the file name must end in .png or .svg or .pdf"),
    (["solve", "--problem", "3", "--plot", "f.jpg"], "the file name must end in .png or .svg"),
    (["check", "--path", "0,x,612"], "--path: expected comma-separated point numbers"),
    (["check", "--path", "0,612", "--theta", "abc"], "argument --theta: invalid float value"),
    (["check", "--path", "0,612", "--turn-model", "paper"], "--turn-model: only used by Prob"),
    (["check", "--path", "0,612", "--success", "0.5"], "--success: only used by Problem 3"),
    (["convert", "{contest}", "-o", "out.csv"], "a contest file carries no parameters"),
    (
        ["solve", "{bad}", "--params", "dataset1", "--plot", "f.png"],
        "row 2: field 'x': not a number: 'abc'",
    ),
]


@pytest.mark.parametrize(("args", "message"), BAD_INPUT)
def test_bad_input_is_one_line_exit_2_nothing_written(run_cli, tmp_path, args, message):
    """Bad input or usage: one line on stderr, exit code 2, no output file left behind."""
    bad = tmp_path / "bad.csv"
    bad.write_text("0,0,0,0,-1,0\n1,abc,0,0,1,0\n2,9000,0,0,2,0\n")
    contest = FIXTURES / "dataset2_contest.csv"
    ran = run_cli(*(a.format(bad=bad, contest=contest) for a in args))
    assert ran.code == 2 and ran.out == ""
    assert ran.err.count("\n") == 1 and ran.err.startswith("uavplan: error: ")
    assert message in ran.err
    assert ran.written() == ["bad.csv"]


def test_a_valid_instance_without_a_chain_of_legs_is_infeasible_not_bad_input(run_cli):
    """Limits that join A to B by no chain of legs are an answer (exit 1, the reason on
    stdout), not a refusal of the input: the instance loads and every method says why."""
    for method in ("label", "milp", "certify"):
        ran = run_cli("solve", "--delta", "1", "--method", method)
        assert (ran.code, ran.err) == (1, ""), ran.err
        assert "infeasible: A -> B is impossible under these thresholds" in ran.out


def args_of(*argv):
    """The parsed namespace of ``uavplan solve ARGV``."""
    return build_parser().parse_args(["solve", *argv])


@pytest.mark.parametrize(
    ("option", "argv", "flag"),
    [
        ("turning", [], "--radius"),
        ("turning", ["--turn-model", "paper", "--radius", "5"], "--radius"),
        ("turning", ["--turn-model", "paper"], "--turn-model"),
        ("reliability", [], "--success"),
        ("reliability", ["--cap", "1"], "--cap"),
        ("time_limit", [], "--time-limit"),
        ("method", [], "--method"),
        ("seeds", [], "--seeds"),
        ("max_nodes", [], "--max-nodes"),
    ],
)
def test_flag_of_names_the_flag_the_user_gave(option, argv, flag):
    """An option's flag: the turning/reliability flag given, the table's, or the keyword's."""
    assert flag_of(option, args_of(*argv)) == flag


def test_as_usage_keeps_the_reason_word_for_word():
    """as_usage swaps the keyword for the flag and keeps the registry's reason."""
    error = OptionError("time_limit", "must be a positive number of seconds, got -1")
    usage = as_usage(error, args_of())
    assert isinstance(usage, UsageError)
    assert str(usage) == "--time-limit: must be a positive number of seconds, got -1"


def test_turning_is_built_only_when_problem_2_or_a_flag_asks():
    """No turning for Problem 1 without turning flags; the instance's radius otherwise."""
    params = Parameters(
        alpha1=9, alpha2=9, beta1=9, beta2=9, theta=9, delta=1.0, turning_radius=350.0
    )
    tiny = make_instance([(S, 0, 0, 0), (V, 3, 0, 0), (E, 6, 0, 0)], params)
    assert turning_of(args_of(), tiny) is None
    assert turning_of(args_of("--problem", "2"), tiny) == Turning(350.0)
    assert turning_of(args_of("--problem", "2"), None) == Turning(200.0)
    given = turning_of(args_of("--heading-at-a=-2,0,0", "--turn-model", "paper"), tiny)
    assert given == Turning(350.0, (-1.0, 0.0, 0.0), "paper")
    assert turning_of(args_of("--problem", "2", "--heading-at-a", "FREE"), tiny).heading is None


def test_reliability_is_built_only_when_problem_3_or_a_flag_asks(dataset1):
    """No reliability for Problem 1 without its flags; the instance's values otherwise."""
    assert reliability_of(args_of(), dataset1) is None
    assert reliability_of(args_of("--problem", "3"), dataset1) == Reliability(0.8, 5.0)
    assert reliability_of(args_of("--success", "1", "--cap", "0"), None) == Reliability(1.0, 0.0)


def test_compare_gets_no_reliability():
    """compare has no --success or --cap (no Problem 3), so it builds no reliability."""
    args = build_parser().parse_args(["compare"])
    assert reliability_of(args, None) is None


def test_weights_and_paths_parse_or_say_why():
    """--weights gives numbers (the registry checks three), --path point numbers."""
    assert parse_weights("2,1,0.5") == (2.0, 1.0, 0.5)
    assert parse_weights("1,2") == (1.0, 2.0)
    with pytest.raises(UsageError, match="--weights: expected three numbers"):
        parse_weights("a,b,c")
    assert parse_path("0, 503,612,") == [0, 503, 612]
    with pytest.raises(UsageError, match="--path: expected comma-separated point numbers"):
        parse_path("0;612")


def test_writable_checks_the_suffix_and_the_folder(tmp_path):
    """An output name needs one of the suffixes and an existing folder; case is ignored."""
    writable(str(tmp_path / "f.PNG"), ".png", ".svg")
    with pytest.raises(OutputError, match="must end in .png or .svg"):
        writable(str(tmp_path / "f.jpg"), ".png", ".svg")
    with pytest.raises(OutputError, match="does not exist"):
        writable(str(tmp_path / "no" / "f.csv"), ".csv")
    assert list(tmp_path.iterdir()) == []  # the folder's probe file is gone


def test_json_is_strict_with_null_for_non_finite_numbers():
    """as_json writes NaN and infinities, however nested, as null."""
    text = as_json({"a": math.inf, "b": [1.5, -math.inf, {"c": math.nan}], "d": (2, "x")})
    assert text == '{"a": null, "b": [1.5, null, {"c": null}], "d": [2, "x"]}'


def test_progress_lines_go_to_stderr_unless_quiet(capsys):
    """progress_printer prints on stderr, and nothing at all when quiet."""
    progress_printer(False)("working")
    progress_printer(True)("hush")
    out, err = capsys.readouterr()
    assert (out, err) == ("", "working\n")


@pytest.fixture
def stdin(monkeypatch):
    """Give standard input these bytes (``None``: standard input closed)."""

    def feed(data: bytes | None) -> None:
        stream = None if data is None else io.TextIOWrapper(io.BytesIO(data))
        monkeypatch.setattr(sys, "stdin", stream)

    return feed


@pytest.mark.parametrize(
    ("data", "args", "name"),
    [
        (own_text(load("dataset2")).encode(), [], "dataset2"),
        (
            (FIXTURES / "dataset2_contest.csv").read_bytes(),
            ["--params", "dataset2"],
            "standard input",
        ),
        ((FIXTURES / "dataset2.xlsx").read_bytes(), ["--params", "dataset2"], "standard input"),
    ],
    ids=["own CSV", "contest CSV", "contest XLSX"],
)
def test_dash_reads_the_instance_from_standard_input(run_cli, stdin, data, args, name):
    """solve - and check - read any layout from standard input, as from a file."""
    stdin(data)
    ran = run_cli("solve", "-", *args, "--json", "--quiet")
    assert ran.code == 0, ran.err
    got = ran.json()
    assert (got["instance"], got["front"][0]["corrections"]) == (name, 12)
    stdin(data)
    path = ",".join(map(str, got["front"][0]["path"]))
    checked = run_cli("check", "-", *args, "--path", path, "--json")
    assert checked.code == 0 and checked.json()["feasible"], checked.err
    assert ran.written() == []


@pytest.mark.parametrize(
    ("data", "message"),
    [
        (b"\xff\xfe\x00", "standard input: not a UTF-8 text file"),
        (
            b"0,0,0,0,-1,0\n1,abc,0,0,1,0\n2,9000,0,0,2,0\n",
            "standard input: row 2: field 'x': not a number",
        ),
        (b"PK\x03\x04", "standard input: not a readable .xlsx workbook"),
        (b"", "standard input: field 'parameters': a contest file carries no parameters"),
        (None, "standard input: is closed"),
    ],
)
def test_bad_standard_input_is_one_line_naming_it(run_cli, stdin, data, message):
    """Bad data on standard input is one line naming 'standard input', exit 2, nothing else."""
    stdin(data)
    ran = run_cli("solve", "-", "--plot", "f.png")
    assert (ran.code, ran.out) == (2, "")
    assert ran.err.startswith(f"uavplan: error: {message}") and ran.err.count("\n") == 1
    assert ran.written() == []
