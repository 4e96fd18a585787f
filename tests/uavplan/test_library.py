"""Tests of the benchmark library: definitions and names, the stored fronts proved again by
two exact methods, the comparison of tables, and scores against the stored fronts."""

import dataclasses
import json

import pytest

import uavplan
from uavplan import library
from uavplan.library import LibraryError, StoredFront, StoredPoint, front, names
from uavplan.library.catalogue import definition_from, definitions
from uavplan.library.fronts import (
    PROBLEMS,
    differences,
    parse_table,
    prove,
    stored,
    table_text,
)
from uavplan.solvers import CertificationError
from uavplan.solvers.certificates.certificate import instance_digest
from uavplan.solvers.front_order import is_front

SMALL = [
    "p2-0025km-d061-v50-u25-z000-s1",
    "p2-0025km-d120-v50-u25-z002-s2",
    "p1-0050km-d061-v50-u25-z003-s1",
    "p2-0050km-d030-v70-u10-z000-s4",
]
"""Small instances, two with zones, proved again in the fast tests."""

MEDIUM = [
    "p1-0100km-d061-v50-u25-z000-s1",
    "p2-0100km-d120-v70-u25-z015-s5",
    "p2-0050km-d120-v50-u50-z005-s5",
]
"""Larger ones, proved again in the slow tests."""

D100 = "p1-0100km-d061-v50-u25-z000-s1"


def test_the_library_spans_sizes_parameters_and_zones():
    """About thirty instances from 25 km to 1000 km, both parameter sets, with and without zones."""
    ds = list(definitions().values())
    assert 25 <= len(ds) <= 35
    sides = {d.area_km[0] for d in ds}
    assert min(sides) == 25 and max(sides) == 1000
    assert {d.params for d in ds} == {"dataset1", "dataset2"}
    assert any(d.zones for d in ds) and any(not d.zones for d in ds)
    assert len({d.density for d in ds}) >= 3 and len({d.unreliable_share for d in ds}) >= 3


def test_every_instance_has_its_three_stored_fronts_and_nothing_else():
    """The table holds Problems 1, 2 and 3 of every instance, each proved, with the version."""
    assert set(stored()) == {(n, p) for n in names() for p in PROBLEMS}
    for f in stored().values():
        assert f.points and f.version and f.proved_by[0] == "label"
        assert [p.corrections for p in f.points] == sorted({p.corrections for p in f.points})


def test_every_stored_front_is_a_front_by_the_one_definition():
    """Each stored point is shorter than the one before by more than the length tolerance:
    the table holds no point that rounding alone puts on a front."""
    for key, f in stored().items():
        values = [(p.corrections, p.length, None) for p in f.points]
        assert is_front(values), key


def test_the_provers_follow_the_size_rule():
    """Two exact methods wherever they finish: the MILP up to 2500 points, the outcome label
    setting up to 16000, and label-setting alone above."""
    for name, d in definitions().items():
        for problem in PROBLEMS:
            assert front(name, problem).proved_by == library.provers(d, problem)
    by = {library.provers(d, 1) for d in definitions().values()}
    assert by == {("label", "milp"), ("label",)}


def test_the_generator_draws_every_stored_instance_again():
    """Each instance's digest (points, parameters, zones) is the stored one: a changed
    generator or definition fails here."""
    for name in names():
        inst = library.load(name)
        assert inst.name == name and inst.n == library.definition(name).points
        assert instance_digest(inst) == front(name, 1).sha256, name


@pytest.mark.parametrize("name", SMALL)
def test_small_fronts_are_proved_again_by_two_exact_methods(name):
    """Label-setting and a second exact method prove each stored front again, to the table."""
    d = library.definition(name)
    inst = d.generate()
    fresh = [prove(d, p, inst) for p in PROBLEMS]
    assert all(len(f.proved_by) == 2 for f in fresh)
    assert differences([front(name, p) for p in PROBLEMS], fresh) == []


@pytest.mark.slow
@pytest.mark.parametrize("name", MEDIUM)
def test_larger_fronts_are_proved_again_by_two_exact_methods(name):
    """The same for instances of 100 km and for zones, where the MILP takes seconds."""
    d = library.definition(name)
    fresh = [prove(d, p) for p in PROBLEMS]
    assert differences([front(name, p) for p in PROBLEMS], fresh) == []


def test_the_comparison_sees_every_change():
    """A changed length, correction count, digest, prover or missing front is a difference;
    the version and a tie's path are not."""
    f = front(D100, 1)
    same = dataclasses.replace(f, version="9.9", points=f.points)
    assert differences([f], [same]) == []
    first = dataclasses.replace(f.points[0], length=f.points[0].length + 1e-3)
    longer = dataclasses.replace(f, points=(first, *f.points[1:]))
    assert len(differences([f], [longer])) == 1
    fewer = dataclasses.replace(f, points=f.points[:1])
    assert len(differences([f], [fewer])) == 1
    assert len(differences([f], [dataclasses.replace(f, sha256="0" * 64)])) == 1
    assert len(differences([f], [dataclasses.replace(f, proved_by=("label",))])) == 1
    assert len(differences([f], [])) == 1


def test_the_table_reads_back_bit_for_bit():
    """fronts.csv written from the stored fronts is the stored text, and reads back equal."""
    fronts = list(stored().values())
    text = table_text(fronts)
    assert parse_table(text) == fronts
    assert text == (library.fronts.resources.files("uavplan.library") / "fronts.csv").read_text()


def test_a_definition_whose_name_is_not_its_settings_is_refused():
    """The name says the settings: a name that does not is one error naming the entry."""
    table = {
        "name": "p1-0100km-d061-v50-u25-z000-s2",
        "params": "dataset1",
        "area_km": 100,
        "density": 0.0611,
        "vertical_share": 0.5,
        "unreliable_share": 0.25,
        "zones": 0,
        "seed": 1,
    }
    with pytest.raises(LibraryError, match=r"instance\[3\]\.name: .* is not 'p1-0100km"):
        definition_from(table, "instance[3]")
    with pytest.raises(LibraryError, match=r"instance\[3\]\.zone: unknown key"):
        definition_from({**table, "zone": 1}, "instance[3]")
    del table["seed"]
    with pytest.raises(LibraryError, match=r"instance\[3\]\.seed: missing"):
        definition_from(table, "instance[3]")


def test_unknown_names_and_problems_are_refused():
    """front() and load() name what they do not know."""
    with pytest.raises(LibraryError, match="'nope' is not a library instance"):
        library.load("nope")
    with pytest.raises(LibraryError, match="problem: expected 1, 2 or 3"):
        front(D100, 4)


def write_run(path, **fields):
    doc = {
        "format": "uavplan.library-run",
        "version": 1,
        "method": "mine",
        "instance": D100,
        "runtime_s": 0.5,
        "paths": [list(p.path) for p in front(D100, 1).points],
        **fields,
    }
    path.write_text(json.dumps(doc), encoding="utf-8")
    return path


def test_a_user_method_at_the_optimum_scores_zero(tmp_path):
    """A run file holding the certified paths: every path checked, gap 0, at the optimum."""
    runs = library.read_runs([write_run(tmp_path / "a.json")])
    rows, summary = library.score([], runs=runs)
    assert list(rows["status"]) == ["feasible", "feasible"]
    assert rows["gap"].abs().max() < 1e-12 and rows["at_optimum"].all()
    s = summary.iloc[0]
    assert (s["method"], s["runs"], s["found"], s["at_optimum"]) == ("mine", 1, 1, 1)
    assert s["runtime_s"] == 0.5


def test_a_user_method_is_measured_path_by_path(tmp_path):
    """A longer path has its gap to the certified length with at most as many corrections;
    an infeasible one is scored infeasible with the checker's reason; an empty run found none."""
    best = front(D100, 1).points[-1]
    skipped = [best.path[0], *best.path[2:]]  # the first correction left out: infeasible
    fewest = list(front(D100, 1).points[0].path)
    write_run(tmp_path / "a.json", paths=[fewest], method="one")
    write_run(tmp_path / "b.json", paths=[skipped], method="bad")
    write_run(tmp_path / "c.json", paths=[], method="none")
    rows, summary = library.score([], runs=library.read_runs([tmp_path]))
    by = summary.set_index("method")
    assert by.loc["one", "at_optimum"] == 1
    assert by.loc["bad", "infeasible"] == 1 and by.loc["bad", "found"] == 0
    bad = rows[rows["method"] == "bad"].iloc[0]
    assert bad["status"] == "infeasible" and bad["reason"] != ""
    assert by.loc["none", "found"] == 0
    one = rows[(rows["method"] == "one")].iloc[0]
    assert one["exact_length"] == front(D100, 1).points[0].length


def test_heuristics_are_scored_against_the_stored_front():
    """The four heuristics on a small instance: rows checked, gaps >= 0, a summary per method."""
    rows, summary = library.score(names=[SMALL[2]], seeds=2)
    assert set(summary["method"]) == set(uavplan.HEURISTICS)
    assert (rows["gap"].dropna() >= 0).all()
    ga = summary.set_index("method").loc["ga"]
    assert ga["runs"] == 2


def test_a_path_beating_the_stored_front_is_a_bug(tmp_path, monkeypatch):
    """A feasible path shorter than the certified length contradicts the proof."""
    f = front(D100, 1)
    worse = StoredFront(
        f.instance, 1, tuple(StoredPoint(p.corrections, p.length + 10.0, p.path) for p in f.points),
        f.proved_by, f.version, f.sha256,
    )  # fmt: skip
    monkeypatch.setitem(stored(), (D100, 1), worse)
    runs = library.read_runs([write_run(tmp_path / "a.json")])
    with pytest.raises(CertificationError, match="shorter than the certified"):
        library.score([], runs=runs)


@pytest.mark.parametrize(
    ("fields", "message"),
    [
        ({"format": "x"}, "format: expected 'uavplan.library-run'"),
        ({"instance": "nope"}, "instance: 'nope' is not a library instance"),
        ({"paths": [[0, "x"]]}, r"paths\[0\]\[1\]: expected a point number"),
        ({"paths": [[0]]}, r"paths\[0\]: expected a list of at least two"),
        ({"problem": 3}, "problem: expected 1 or 2"),
        ({"runtime_s": -1}, "runtime_s: expected a number of seconds >= 0"),
        ({"extra": 1}, "extra: unknown key"),
    ],
)
def test_a_bad_run_file_is_refused_naming_the_field(tmp_path, fields, message):
    """Each wrong field is a LibraryError naming the file and the field."""
    path = write_run(tmp_path / "a.json", **fields)
    with pytest.raises(LibraryError, match=f"a.json: {message}"):
        library.read_run(path)


def test_write_run_writes_what_read_run_reads(tmp_path):
    """write_run's file reads back as the run it returned, and scores as the paths it holds."""
    paths = [p.path for p in front(D100, 1).points]
    run = library.write_run(
        tmp_path / "a.json", method="mine", instance=D100, paths=paths, runtime_s=0.5, seed=2
    )
    assert library.read_run(tmp_path / "a.json") == run
    assert (run.method, run.seed, run.problem, run.paths) == ("mine", 2, 1, tuple(paths))
    rows, _summary = library.score([], runs=[run])
    assert rows["at_optimum"].all() and len(rows) == len(paths)


@pytest.mark.parametrize(
    ("fields", "message"),
    [
        ({"instance": "nope"}, "instance: 'nope' is not a library instance"),
        ({"paths": [[0]]}, r"paths\[0\]: expected a list of at least two"),
        ({"problem": 3}, "problem: expected 1 or 2"),
        ({"runtime_s": float("nan")}, "not a run"),
        ({"method": " "}, "method: expected a non-empty name"),
    ],
)
def test_write_run_refuses_what_read_run_refuses_and_writes_nothing(tmp_path, fields, message):
    """A field read_run would refuse is refused before the file is touched: an existing file
    stays as it was, and no temporary file is left beside it."""
    target = tmp_path / "a.json"
    target.write_text("before", encoding="utf-8")
    good = {"method": "mine", "instance": D100, "paths": [[0, 612]], "runtime_s": 1.0}
    with pytest.raises(LibraryError, match=f"a.json: {message}"):
        library.write_run(target, **{**good, **fields})
    assert target.read_text(encoding="utf-8") == "before"
    assert [p.name for p in tmp_path.iterdir()] == ["a.json"]


def test_score_draws_a_bar_over_the_runs(capsys):
    """progress=True: tqdm's bar on standard error, counting every run to the total, and the
    results are those of a score without it; anything but a bool or a callable is refused."""
    rows, summary = library.score(["astar-basic"], SMALL[:2], progress=True)
    err = capsys.readouterr().err
    assert "library score" in err and "2/2" in err
    quiet_rows, _ = library.score(["astar-basic"], SMALL[:2])
    assert list(rows["length"]) == list(quiet_rows["length"])
    lines: list[str] = []
    library.score(["astar-basic"], SMALL[:1], progress=lines.append)
    assert len(lines) == 1 and lines[0].startswith(f"{SMALL[0]}: astar-basic: ")
    with pytest.raises(LibraryError, match="progress: expected True, False or a callable"):
        library.score(["astar-basic"], SMALL[:1], progress="yes")


def test_two_files_of_one_run_and_non_strict_json_are_refused(tmp_path):
    """The same run twice, and NaN, are refused."""
    write_run(tmp_path / "a.json")
    write_run(tmp_path / "b.json")
    with pytest.raises(LibraryError, match="the same run as"):
        library.read_runs([tmp_path])
    (tmp_path / "c.json").write_text('{"runtime_s": NaN}', encoding="utf-8")
    with pytest.raises(LibraryError, match="not strict JSON"):
        library.read_run(tmp_path / "c.json")


def test_the_examples_run():
    """The Examples of names() and front() give the output they show."""
    import doctest

    from uavplan.library import catalogue
    from uavplan.library import fronts as fronts_module

    for func in (catalogue.names, fronts_module.front):
        tests = doctest.DocTestFinder(recurse=False).find(func, func.__name__, globs={})
        assert [t for t in tests if t.examples]
        for test in tests:
            assert doctest.DocTestRunner().run(test).failed == 0
