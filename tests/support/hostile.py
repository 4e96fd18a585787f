"""Bad and awkward inputs thrown at the command line, each with the exit code the contract
gives it and the start of its one stderr line.

Each :class:`Case` runs ``python -m uavplan`` in a fresh folder, as a user would: some with
standard output on ``/dev/full`` or closed, some without the privilege to override file
permissions (``setpriv``, so that a read-only folder is read-only even to root), some
interrupted by a signal once the command has started. ``tests/uavplan/cli/test_hostile.py``
asserts every case; ``scripts/exit_codes.py`` prints them as a table.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from processes import HANG_GUARD, Processes, terminal_sigint

DATA = Path(__file__).resolve().parents[2] / "data"
PATH1 = "0,503,294,91,607,540,250,340,277,612"
"""Data set 1's optimum with 8 corrections."""

NO_PRIVILEGE = ["setpriv", "--bounding-set=-dac_override,-dac_read_search", "--"]


@dataclass
class Case:
    """One command, its expected exit code and the start of its stderr's first line."""

    name: str
    args: list[str]
    code: int
    stderr: str
    setup: Callable[[Path], None] | None = None
    stdout: str | None = None  # a file standard output goes to ("/dev/full")
    close_stdout: bool = False  # the reader closes standard output at once
    unprivileged: bool = False  # run without CAP_DAC_OVERRIDE (see the module)
    interrupt: tuple[int, str] | None = None  # (signal, stderr text to wait for)
    untouched: list[str] = field(default_factory=list)  # files that must keep their bytes
    timeout: float | None = None  # seconds before the command is killed (a hang fails)


@dataclass
class Outcome:
    code: int
    first: str  # stderr's first line ("" if none); its last for an interrupt
    lines: int  # stderr's line count; for an interrupt, its lines that start "uavplan:"
    out: str
    traceback: bool  # whether stderr holds a traceback anywhere
    files: list[str]  # the folder's files afterwards, hidden ones included


def run(case: Case, folder: Path, processes: Processes | None = None) -> Outcome:
    """Run ``case`` in ``folder`` (its setup first), through ``processes`` (the test's
    fixture, which ends the process whatever happens; without one, ended here)."""
    if processes is None:
        own = Processes()
        try:
            return run(case, folder, own)
        finally:
            own.end_all()
    if case.setup is not None:
        case.setup(folder)
    before = {name: (folder / name).read_bytes() for name in case.untouched}
    argv = [sys.executable, "-m", "uavplan", *case.args]
    if case.unprivileged:
        argv = NO_PRIVILEGE + argv
    stdout = open(case.stdout, "w") if case.stdout else subprocess.PIPE  # noqa: SIM115
    proc = processes.start(
        argv,
        cwd=folder,
        stdout=stdout,
        stderr=subprocess.PIPE,
        text=True,
        preexec_fn=terminal_sigint,
    )
    try:
        if case.close_stdout and proc.stdout is not None:
            proc.stdout.close()
        err = ""
        if case.interrupt is not None:
            signum, marker = case.interrupt
            assert proc.stderr is not None
            while marker not in err:  # by character: a progress bar ends its lines with \r
                char = proc.stderr.read(1)
                if not char:
                    break
                err += char
            time.sleep(0.5)
            proc.send_signal(signum)
            err += proc.stderr.read()  # through the same buffer (the little stdout waits)
        if case.close_stdout:
            assert proc.stderr is not None
            err += proc.stderr.read()
            proc.wait(timeout=case.timeout or HANG_GUARD)
            out = ""
        else:
            out, rest = proc.communicate(timeout=case.timeout or HANG_GUARD)
            err += rest
    finally:
        if case.stdout:
            stdout.close()  # type: ignore[union-attr]
    for name, data in before.items():
        assert (folder / name).read_bytes() == data, f"{case.name}: {name} was changed"
    lines = err.splitlines()
    first, count = (lines[0] if lines else ""), len(lines)
    if case.interrupt is not None:  # the progress before the signal is not the answer to it
        first, count = lines[-1], sum(line.startswith("uavplan:") for line in lines)
    files = sorted(str(p.relative_to(folder)) for p in folder.rglob("*"))
    return Outcome(proc.returncode, first, count, out or "", "Traceback" in err, files)


# --- setups -------------------------------------------------------------------------------


def _lines(name: str = "dataset2.csv") -> list[str]:
    return (DATA / name).read_text(encoding="utf-8").splitlines()


def _write(folder: Path, name: str, lines: list[str]) -> None:
    (folder / name).write_text("\n".join(lines) + "\n", encoding="utf-8")


def _row(index: int, column: int, value: str) -> Callable[[Path], None]:
    """Data set 2 with one cell of data row ``index`` replaced."""

    def setup(folder: Path) -> None:
        lines = _lines()
        header = next(i for i, line in enumerate(lines) if line.startswith("id,"))
        cells = lines[header + index].split(",")
        cells[column] = value
        lines[header + index] = ",".join(cells)
        _write(folder, "bad.csv", lines)

    return setup


def _header(old: str, new: str | None, extra: str | None = None) -> Callable[[Path], None]:
    """Data set 2 with one header line replaced (or an extra one added)."""

    def setup(folder: Path) -> None:
        lines = _lines()
        if extra is not None:
            lines.insert(2, extra)
        else:
            lines = [new if line == old else line for line in lines]  # type: ignore[misc]
        _write(folder, "bad.csv", lines)

    return setup


def _read_only_folder(folder: Path) -> None:
    (folder / "ro").mkdir()
    (folder / "ro").chmod(0o555)


def _directory(name: str) -> Callable[[Path], None]:
    return lambda folder: (folder / name).mkdir()


def _read_only_file(folder: Path) -> None:
    (folder / "ro.csv").write_text("keep\n", encoding="utf-8")
    (folder / "ro.csv").chmod(0o444)


def _fifo(folder: Path) -> None:
    os.mkfifo(folder / "fifo.csv")


def _fifo_named(name: str, then: Callable[[Path], None] | None = None) -> Callable[[Path], None]:
    """A FIFO ``name`` (nobody writes to it: a reader that opens it blocking hangs), after
    ``then``'s setup."""

    def setup(folder: Path) -> None:
        if then is not None:
            then(folder)
        (folder / name).parent.mkdir(exist_ok=True)
        os.mkfifo(folder / name)

    return setup


FIFO_WAIT = 60.0
"""Seconds a reader of a FIFO gets before it is killed: the refusal takes a second."""


def _grid(text: str, out: bytes | None = None) -> Callable[[Path], None]:
    def setup(folder: Path) -> None:
        (folder / "grid.toml").write_text(text, encoding="utf-8")
        if out is not None:
            (folder / "out.csv").write_bytes(out)

    return setup


def _bad_parquet(folder: Path) -> None:
    _grid(ONE_RUN)(folder)
    (folder / "out.parquet").write_bytes(b"PAR1\x00\x01broken")


def _file(name: str, data: bytes = b"keep\n") -> Callable[[Path], None]:
    return lambda folder: (folder / name).write_bytes(data)


def _grid_instance(folder: Path) -> None:
    """A grid naming an own-CSV instance file, i.csv (data set 2)."""
    _write(folder, "i.csv", _lines())
    _grid('methods = ["label"]\n\n[[instances]]\nname = "i.csv"\n')(folder)


def _no_chain(folder: Path) -> None:
    """Data set 2 with δ so large that no leg fits any limit: a valid instance, no path."""
    _header("# delta = 0.001", "# delta = 100.0")(folder)


ONE_RUN = 'methods = ["label"]\n\n[[instances]]\nname = "dataset2"\n'
SLOW_GRID = (
    'methods = ["label", "milp"]\n\n[[instances]]\nname = "dataset1"\n\n'
    '[[instances]]\nname = "dataset2"\n'
)
NO_CHAIN_GRID = 'methods = ["label"]\n\n[[instances]]\nname = "bad.csv"\n'


def _no_chain_grid(folder: Path) -> None:
    _no_chain(folder)
    _grid(NO_CHAIN_GRID)(folder)


def _certificate(tamper: Callable[[dict], None] | None = None) -> Callable[[Path], None]:
    """Data set 2's certificate in c.json, changed by ``tamper``."""

    def setup(folder: Path) -> None:
        import json

        import uavplan

        uavplan.solve(uavplan.load("dataset2"), certificate=folder / "c.json", source="dataset2")
        if tamper is not None:
            doc = json.loads((folder / "c.json").read_text(encoding="utf-8"))
            tamper(doc)
            (folder / "c.json").write_text(json.dumps(doc), encoding="utf-8")

    return setup


def _not_json(folder: Path) -> None:
    (folder / "c.json").write_text('{"format": "uavplan-certificate",', encoding="utf-8")


def _shorter(doc: dict) -> None:
    doc["front"][0]["length"] -= 1.0


def _bogus_objective(doc: dict) -> None:
    doc["solve"]["objective"] = "bogus"


def _certificate_text(old: str, new: str) -> Callable[[Path], None]:
    """Data set 2's certificate in c.json, its text changed (for what JSON cannot hold once
    read, such as a number that overflows)."""

    def setup(folder: Path) -> None:
        _certificate()(folder)
        text = (folder / "c.json").read_text(encoding="utf-8")
        assert old in text
        (folder / "c.json").write_text(text.replace(old, new), encoding="utf-8")

    return setup


# --- the cases ------------------------------------------------------------------------------

WRITERS = {
    "convert -o": ["convert", "dataset2", "-o"],
    "generate -o": ["generate", "--area-km", "10", "-o"],
    "solve --plot": ["solve", "dataset2", "--quiet", "--plot"],
    "bench -o": ["bench", "grid.toml", "--quiet", "--workers", "1", "-o"],
    "compare --csv": ["compare", "dataset2", "--seeds", "1", "--generations", "3", "--quiet",
                      "--csv"],
    "solve --certificate": ["solve", "dataset2", "--quiet", "--certificate"],
    "export-model -o": ["export-model", "dataset2", "-o"],
}  # fmt: skip
"""Every command option that writes a file, without its file name."""


SUFFIXES = {"solve --plot": ".png", "solve --certificate": ".json", "export-model -o": ".mps"}


def _suffix(what: str) -> str:
    return SUFFIXES.get(what, ".csv")


def _output_cases() -> list[Case]:
    cases = []
    for what, args in WRITERS.items():
        grid = _grid(ONE_RUN) if what.startswith("bench") else None
        name = "x" + _suffix(what)

        def with_grid(
            setup: Callable[[Path], None], grid: Callable[[Path], None] | None = grid
        ) -> Callable[[Path], None]:
            def both(folder: Path) -> None:
                setup(folder)
                if grid is not None:
                    grid(folder)

            return both

        cases += [
            Case(f"{what} into a read-only folder", [*args, f"ro/{name}"], 2,
                 f"uavplan: error: ro/{name}: cannot create a file in folder 'ro' "
                 "(Permission denied)", with_grid(_read_only_folder), unprivileged=True),
            Case(f"{what} onto a directory", [*args, name], 2,
                 f"uavplan: error: {name}: is a directory", with_grid(_directory(name))),
            Case(f"{what} under /proc", [*args, f"/proc/{name}"], 2,
                 f"uavplan: error: /proc/{name}: cannot create a file in folder '/proc'",
                 with_grid(lambda folder: None)),
        ]  # fmt: skip
    return cases


def _fifo_cases() -> list[Case]:
    """A FIFO at every place a file is read: instance files of every format, certificates,
    run files and folder entries, grids and the instances they name, resumed tables."""
    reg = "is not a regular file"
    return [
        Case(f"a FIFO as {what}", args, 2, f"uavplan: error: {blamed}", setup, timeout=FIFO_WAIT)
        for what, args, blamed, setup in [
            ("a contest XLSX", ["solve", "f.xlsx", "--params", "dataset1"], f"f.xlsx: {reg}",
             _fifo_named("f.xlsx")),
            ("an own CSV, by check", ["check", "f.csv", "--path", "0,1"], f"f.csv: {reg}",
             _fifo_named("f.csv")),
            ("the instance of report", ["report", "f.csv", "-o", "r.html"], f"f.csv: {reg}",
             _fifo_named("f.csv")),
            ("the instance of export-model", ["export-model", "f.csv", "-o", "m.lp"],
             f"f.csv: {reg}", _fifo_named("f.csv")),
            ("a certificate", ["verify", "c.json"], f"c.json: cannot be read ({reg}",
             _fifo_named("c.json")),
            ("the instance of verify", ["verify", "c.json", "f.csv"], f"f.csv: {reg}",
             _fifo_named("f.csv", _certificate())),
            ("a run file", ["library", "score", "--methods", "--runs", "r.json"],
             f"r.json: cannot read ({reg}", _fifo_named("r.json")),
            ("a run folder's entry", ["library", "score", "--methods", "--runs", "d"],
             f"d/r.json: cannot read ({reg}", _fifo_named("d/r.json")),
            ("a grid", ["bench", "g.toml", "--quiet"], "g.toml: ", _fifo_named("g.toml")),
            ("a grid's instance", ["bench", "grid.toml", "--quiet"], "grid.toml: ",
             _fifo_named("f.csv", _grid('methods = ["label"]\n\n[[instances]]\nname = '
                                        '"f.csv"\n'))),
        ]
    ]  # fmt: skip


DEEP = 100_000
"""Levels of nesting of the deep documents: far past any parser's recursion."""


def _deep_file(name: str, text: Callable[[str], str]) -> Callable[[Path], None]:
    """A file ``name`` holding ``text`` of a JSON/TOML array nested :data:`DEEP` levels."""
    deep = "[" * DEEP + "]" * DEEP
    return lambda folder: (folder / name).write_text(text(deep), encoding="utf-8")


def _deep_header(line: Callable[[str], str]) -> Callable[[Path], None]:
    """Data set 2 with one more header line, ``line`` of a value nested :data:`DEEP` levels."""

    def setup(folder: Path) -> None:
        lines = _lines()
        lines.insert(2, line("[" * DEEP + "]" * DEEP))
        _write(folder, "deep.csv", lines)

    return setup


def _deep_cases() -> list[Case]:
    """A document nested :data:`DEEP` levels deep at every reader that parses nesting."""
    return [
        Case(f"{what} nested {DEEP} levels deep", args, 2, f"uavplan: error: {blamed}", setup)
        for what, args, blamed, setup in [
            ("a certificate", ["verify", "c.json"],
             "c.json: not a JSON document (nested deeper than", _deep_file("c.json", str)),
            ("a run file", ["library", "score", "--methods", "--runs", "r.json"],
             "r.json: not a run file (nested deeper than",
             _deep_file("r.json", lambda d: '{"paths": ' + d + "}")),
            ("a grid", ["bench", "g.toml"], "g.toml: not valid TOML (nested deeper than",
             _deep_file("g.toml", lambda d: f"methods = {d}\n")),
            ("an own CSV header line", ["check", "deep.csv", "--path", "0,326"],
             "deep.csv: row 3: ", _deep_header(lambda d: f"# alpha1 = {d}")),
            ("a zone line", ["check", "deep.csv", "--path", "0,326"], "deep.csv: row 3: ",
             _deep_header(lambda d: "# zone = " + "{a = " * DEEP + "1" + "}" * DEEP)),
        ]
    ]  # fmt: skip


BIG = 2_000_000
"""Characters of the value in the documents whose errors must not quote it whole."""


def _big_certificate(doc: dict) -> None:
    doc["format"] = "o" * BIG


def _big_run(folder: Path) -> None:
    import json

    doc = {"format": "uavplan.library-run", "version": 1, "method": "m", "instance": "i" * BIG,
           "runtime_s": 1, "paths": [[0, 1]]}  # fmt: skip
    (folder / "r.json").write_text(json.dumps(doc), encoding="utf-8")


def _big_cases() -> list[Case]:
    """A 2 MB value at every reader that quotes a bad value: each line stays short (the
    test asserts every case's line is at most ``LINE`` characters)."""
    x = "x" * BIG
    cell = "x" * 100_000  # below the csv module's field limit, which stops a longer one
    return [
        Case(f"a 2 MB value in {what}", args, 2, f"uavplan: error: {blamed}", setup)
        for what, args, blamed, setup in [
            ("a certificate", ["verify", "c.json"], "c.json: field format: ",
             _certificate(_big_certificate)),
            ("a run file", ["library", "score", "--methods", "--runs", "r.json"],
             "r.json: instance: ", _big_run),
            ("a grid", ["bench", "g.toml"], "g.toml: methods: ",
             _deep_file("g.toml", lambda d: f'methods = "{x}"\n')),
            ("an own CSV cell", ["check", "bad.csv", "--path", "0,326"],
             "bad.csv: row 17: field 'x': not a number: ", _row(5, 1, cell)),
            ("an own CSV header line", ["check", "bad.csv", "--path", "0,326"],
             "bad.csv: row 3: ", _header("", "", extra=f"# {x} = 1")),
            ("a contest CSV cell", ["check", "c.csv", "--params", "dataset1", "--path", "0,1"],
             "c.csv: row 1: field 'x': not a number: ",
             _deep_file("c.csv", lambda d: f"0,{cell},0,0,A点,0\n")),
            ("--path (100 kB)", ["check", "dataset1", "--path", "," * 100_000], "--path: ",
             None),
        ]
    ]  # fmt: skip


LINE = 1100
"""The longest stderr line any case may print (:data:`uavplan.cli.failures.MAX_LINE`, and the
prefix)."""


CASES: list[Case] = [
    # input that crashed
    Case("an id of 1e30", ["check", "bad.csv", "--path", "0,326"], 2,
         "uavplan: error: bad.csv: row 17: field 'id': outside the accepted point numbers, "
         "-9007199254740991 to 9007199254740991: '1e30'", _row(5, 0, "1e30")),
    Case("an id of 99999999999999999999", ["check", "bad.csv", "--path", "0,326"], 2,
         "uavplan: error: bad.csv: row 17: field 'id': outside the accepted point numbers",
         _row(5, 0, "99999999999999999999")),
    Case("a coordinate of 1e200", ["solve", "bad.csv", "--quiet"], 2,
         "uavplan: error: bad.csv: row 17: field 'x': outside the accepted coordinates, -1e+09 "
         "to 1e+09 m: '1e200'", _row(5, 1, "1e200")),
    Case("--heading-at-a=1e-320,0,0 (a direction: solved)",
         ["solve", "dataset2", "--problem", "2", "--heading-at-a=1e-320,0,0", "--quiet"], 0, ""),
    Case("solve --method ga --seed -1", ["solve", "dataset2", "--method", "ga", "--seed", "-1"],
         2, "uavplan: error: --seed: must be an integer >= 0, got -1"),
    Case("check --simulate --seed -1", ["check", "dataset1", "--problem", "3", "--path", PATH1,
         "--simulate", "10", "--seed", "-1"], 2,
         "uavplan: error: --seed: must be an integer >= 0, got -1"),
    Case("generate --area-km 1e5", ["generate", "--area-km", "1e5", "-o", "g.csv"], 2,
         "uavplan: error: --area-km: 0.0611 points per km² over 100000 km x 100000 km make "
         "611000002 points with A and B, more than the 500000 an instance may have"),
    Case("bench with area_km = 1e6", ["bench", "grid.toml", "--quiet"], 2,
         "uavplan: error: grid.toml: instances[1].generate.area_km: ",
         _grid("methods = [\"label\"]\n\n[[instances]]\ngenerate = { area_km = 1e6 }\n")),
    Case("check --simulate 1e12", ["check", "dataset1", "--problem", "3", "--path", PATH1,
         "--simulate", "1000000000000"], 2,
         "uavplan: error: --simulate: must be between 1 and 100000000 flights"),
    Case("--budget 1e20 (all 325 corrections allowed; stopped by --time-limit 5)",
         ["solve", "dataset2", "--problem", "3", "--objective", "max-probability", "--budget",
          "100000000000000000000", "--time-limit", "5", "--quiet"], 0, ""),
    # output that crashed
    *_output_cases(),
    Case("solve > /dev/full", ["solve", "dataset2", "--quiet"], 2,
         "uavplan: error: standard output: could not be written (No space left on device)",
         stdout="/dev/full"),
    Case("solve | (reader gone)", ["solve", "dataset1", "--quiet"], 0, "", close_stdout=True),
    Case("convert -o onto a read-only file", ["convert", "dataset2", "-o", "ro.csv"], 2,
         "uavplan: error: ro.csv: is read-only", _read_only_file, untouched=["ro.csv"]),
    Case("convert -o /dev/full", ["convert", "dataset2", "-o", "/dev/full"], 2,
         "uavplan: error: /dev/full: the file name must end in .csv"),
    Case("convert -o onto a FIFO", ["convert", "dataset2", "-o", "fifo.csv"], 2,
         "uavplan: error: fifo.csv: is not a regular file", _fifo),
    # an output that is an input
    Case("export-model i.lp -o i.lp", ["export-model", "i.lp", "-o", "i.lp"], 2,
         "uavplan: error: i.lp: -o/--output is the instance file i.lp: an output never "
         "replaces an input", _file("i.lp"), untouched=["i.lp"]),
    Case("report i.html -o i.html", ["report", "i.html", "-o", "i.html"], 2,
         "uavplan: error: i.html: -o/--output is the instance file i.html", _file("i.html"),
         untouched=["i.html"]),
    Case("solve i.json --certificate i.json", ["solve", "i.json", "--certificate", "i.json"], 2,
         "uavplan: error: i.json: --certificate is the instance file i.json", _file("i.json"),
         untouched=["i.json"]),
    Case("solve i.png --plot i.png", ["solve", "i.png", "--plot", "i.png"], 2,
         "uavplan: error: i.png: --plot is the instance file i.png", _file("i.png"),
         untouched=["i.png"]),
    Case("library score --runs r.csv -o r.csv", ["library", "score", "--runs", "r.csv", "-o",
         "r.csv"], 2, "uavplan: error: r.csv: -o/--output is the run file r.csv",
         _file("r.csv"), untouched=["r.csv"]),
    Case("bench grid.toml -o grid.toml", ["bench", "grid.toml", "-o", "grid.toml"], 2,
         "uavplan: error: grid.toml: -o/--output is the grid grid.toml", _grid(ONE_RUN),
         untouched=["grid.toml"]),
    Case("bench -o onto an instance the grid names", ["bench", "grid.toml", "-o", "i.csv"], 2,
         "uavplan: error: i.csv: -o/--output is the instance file i.csv", _grid_instance,
         untouched=["i.csv", "grid.toml"]),
    # check --path
    Case("check --path ''", ["check", "dataset2", "--path", ""], 2,
         "uavplan: error: --path: expected comma-separated point numbers, got ''"),
    Case("check --path ,,,", ["check", "dataset2", "--path", ",,,"], 2,
         "uavplan: error: --path: expected comma-separated point numbers, got ',,,'"),
    Case("check --path with an unknown id", ["check", "dataset2", "--path", "0,99999,326"], 2,
         "uavplan: error: --path: dataset2 has no point 99999"),
    Case("check --path with a repeated id", ["check", "dataset2", "--path", "0,163,163,326"], 2,
         "uavplan: error: --path: point 163 appears more than once"),
    Case("check --path not starting at A", ["check", "dataset2", "--path", "163,326"], 2,
         "uavplan: error: --path: must start at A (point 0), starts at 163"),
    Case("check --path -41,781 (no '=')", ["check", "dataset2", "--path", "-41,781"], 2,
         "uavplan: error: --path: dataset2 has no point -41"),
    # campaigns
    Case("bench resuming onto an empty file", ["bench", "grid.toml", "-o", "out.csv"], 2,
         "uavplan: error: out.csv: not a results table of uavplan bench: the file is empty",
         _grid(ONE_RUN, b""), untouched=["out.csv"]),
    Case("bench resuming onto garbage", ["bench", "grid.toml", "-o", "out.csv"], 2,
         "uavplan: error: out.csv: not a results table of uavplan bench",
         _grid(ONE_RUN, b"\x00\xff\xfe garbage"), untouched=["out.csv"]),
    Case("bench resuming onto another program's CSV", ["bench", "grid.toml", "-o", "out.csv"],
         2, "uavplan: error: out.csv: not a results table of uavplan bench: missing columns",
         _grid(ONE_RUN, b"a,b\n1,2\n"), untouched=["out.csv"]),
    Case("bench resuming onto a bad Parquet file", ["bench", "grid.toml", "-o", "out.parquet"],
         2, "uavplan: error: out.parquet: not a results table of uavplan bench: not a readable "
         "Parquet file", _bad_parquet, untouched=["out.parquet"]),
    Case("bench with area_km = \"20\"", ["bench", "grid.toml"], 2,
         "uavplan: error: grid.toml: instances[1].generate.area_km: expected a positive number",
         _grid("methods = [\"label\"]\n\n[[instances]]\ngenerate = { area_km = \"20\" }\n")),
    # interrupts
    # arc-flow: its fewest-corrections solve runs long enough to be interrupted (arc-pair's
    # whole front takes about 2 s and may end first)
    Case("Ctrl-C during solve --method milp", ["solve", "dataset1", "--method", "milp",
         "--formulation", "arc-flow"], 130,
         "uavplan: interrupted by SIGINT", interrupt=(signal.SIGINT, "min corrections")),
    Case("SIGTERM during solve --method milp", ["solve", "dataset1", "--method", "milp",
         "--formulation", "arc-flow"], 143,
         "uavplan: interrupted by SIGTERM", interrupt=(signal.SIGTERM, "min corrections")),
    Case("Ctrl-C during bench", ["bench", "grid.toml", "-o", "out.csv", "--workers", "1"], 130,
         "uavplan: interrupted by SIGINT", _grid(SLOW_GRID),
         interrupt=(signal.SIGINT, "campaign:")),
    Case("Ctrl-C during compare --csv", ["compare", "dataset1", "--seeds", "30", "--csv",
         "c.csv"], 130, "uavplan: interrupted by SIGINT", interrupt=(signal.SIGINT, "seed")),
    Case("SIGTERM during compare --csv", ["compare", "dataset1", "--seeds", "30", "--csv",
         "c.csv"], 143, "uavplan: interrupted by SIGTERM", interrupt=(signal.SIGTERM, "seed")),
    # a valid instance without a path
    Case("solve, no chain of legs from A to B", ["solve", "bad.csv", "--quiet"], 1, "",
         _no_chain),
    Case("bench, no chain of legs from A to B", ["bench", "grid.toml", "-o", "out.csv",
         "--quiet"], 0, "", _no_chain_grid),
    # misleading words
    Case("a directory as the instance", ["solve", "d.csv"], 2,
         "uavplan: error: d.csv: is a directory, not an instance file",
         _directory("d.csv")),
    Case("a FIFO as the instance", ["solve", "fifo.csv"], 2,
         "uavplan: error: fifo.csv: is not a regular file (a FIFO, socket or device)",
         _fifo),
    *_fifo_cases(),
    *_deep_cases(),
    *_big_cases(),
    Case("a duplicate header key", ["solve", "bad.csv"], 2,
         "uavplan: error: bad.csv: row 8: field 'theta': duplicate header key 'theta'",
         _header("", "", extra="# theta = 20.0")),
    Case("name = {a=1}", ["solve", "bad.csv"], 2,
         "uavplan: error: bad.csv: row 2: field 'name': expected a string, got {'a': 1}",
         _header('# name = "dataset2"', "# name = {a=1}")),
    Case("an instance name with a newline", ["generate", "--area-km", "10", "--name", "a\nb",
         "-o", "g.csv"], 2,
         "uavplan: error: --name: must not contain control, format, line-break or unassigned "
         "characters, got '\\n'"),
    Case("--radius 1e308", ["solve", "dataset2", "--problem", "2", "--radius", "1e308"], 2,
         "uavplan: error: --radius: must be a positive number of metres at most "
         "1e+09, got 1e+308"),
    # certificates
    Case("verify a certificate", ["verify", "c.json", "--quiet"], 0, "", _certificate()),
    Case("verify a certificate whose length was shortened", ["verify", "c.json", "--quiet"], 1,
         "", _certificate(_shorter)),
    Case("verify a file that is not JSON", ["verify", "c.json"], 2,
         "uavplan: error: c.json: not a JSON document", _not_json),
    Case("verify a certificate whose objective is unknown", ["verify", "c.json", "--resolve"],
         2, "uavplan: error: c.json: field solve.objective: 'bogus' is not one of",
         _certificate(_bogus_objective)),
    Case("verify a certificate with a reliability cap of 1e999", ["verify", "c.json"], 2,
         "uavplan: error: c.json: field instance.reliability.cap: a number beyond the range",
         _certificate_text('"reliability": null', '"reliability": {"success": 0.8, '
                           '"cap": 1e999}')),
    Case("solve --require-optimal with a heuristic", ["solve", "dataset2", "--method", "ga",
         "--quiet", "--require-optimal"], 4, "uavplan: not proved optimal (--require-optimal)"),
    Case("generate --delta 100", ["generate", "--area-km", "10", "--delta", "100", "-o",
         "g.csv"], 0, ""),
]  # fmt: skip
"""Every case, in the order of the list of failures they came from."""
