"""Tests of certificates: what they hold, the schema, the digests, and writing them from solve."""

import copy
import hashlib
import json
import math
import re

import numpy as np
import pytest

import uavplan
from uavplan.model import Turning, write_instance
from uavplan.model.files import OutputError
from uavplan.model.option_error import OptionError
from uavplan.solvers.certificates.certificate import (
    SCHEMA_PATH,
    CertificateError,
    instance_digest,
    read_certificate,
    validate,
)

from unreliable import case


def certified(tmp_path, inst, source=None, name="c.json", **options):
    """Solve with a certificate and return the result and the document read back."""
    path = tmp_path / name
    result = uavplan.solve(inst, certificate=path, source=source, **options)
    return result, read_certificate(path)


def test_a_certificate_holds_the_instance_the_software_and_the_solve(tmp_path, dataset2):
    """The instance's digest and parameters, the versions and the call are all recorded."""
    result, doc = certified(tmp_path, dataset2, source="dataset2", method="milp")
    block = doc["instance"]
    assert block["sha256"] == instance_digest(dataset2) and block["file_sha256"] is None
    assert block["parameters"] == dataset2.params.as_dict()
    assert (block["source"], block["points"], block["turning"]) == ("dataset2", 327, None)
    assert {"uavplan", "python", "highspy"} <= set(doc["software"])
    assert doc["software"]["uavplan"] == uavplan.__version__
    solve = doc["solve"]
    assert (solve["problem"], solve["method"], solve["objective"]) == (1, "milp", "pareto")
    assert (solve["backend"], solve["formulation"]) == ("highs", "arc-pair")
    assert solve["started"] <= solve["finished"] and solve["runtime_s"] == result.runtime
    assert doc["status"] == result.status.value


def test_each_point_carries_the_checkers_waypoints(tmp_path, dataset2):
    """Every waypoint is the checker's: the path's points, errors and cumulative length."""
    result, doc = certified(tmp_path, dataset2)
    point, ours = doc["front"][0], result.front[0]
    assert point["path"] == list(ours.path) and point["length"] == ours.length
    rows = point["waypoints"]
    assert [r["id"] for r in rows] == point["path"]
    assert rows[-1]["length"] == ours.length and rows[-1]["kind"] == "end"
    legs = ours.report.legs
    assert [r["v_arrival"] for r in rows[1:]] == [leg.v for leg in legs]
    for row in rows[1:]:
        zeroed = {"vertical": "v_after", "horizontal": "h_after"}.get(row["kind"])
        if zeroed:
            assert row[zeroed] == 0.0
    xyz = dataset2.coords[dataset2.row_of(rows[3]["id"])]
    assert [rows[3]["x"], rows[3]["y"], rows[3]["z"]] == [float(c) for c in xyz]


def test_problem_2_and_3_points_carry_the_flown_leg_and_the_exact_probability(tmp_path, dataset2):
    """Turning adds each leg's arc and chord; Problem 3 the probability and its fraction."""
    _, doc = certified(tmp_path, dataset2, problem=2, turning=Turning(heading=(1, 0, 0)))
    point = doc["front"][0]
    assert doc["instance"]["turning"]["heading_at_a"] == [1.0, 0.0, 0.0]
    assert sum(r["leg_length"] for r in point["waypoints"]) == pytest.approx(point["length"])
    assert any(r["arc"] > 0 for r in point["waypoints"]) and "chord_length" in point
    inst, rel = case("tight", 2)
    result, doc = certified(
        tmp_path, inst, problem=3, objective="tradeoff", reliability=rel, name="p3.json"
    )
    assert doc["instance"]["reliability"] == {"success": 0.8, "cap": 8.0}
    assert [p["probability_fraction"] for p in doc["front"]] == ["4/5", "16/25"]
    point = doc["front"][1]
    assert point["probability"] == 0.64 and point["waypoints"][-1]["arriving"] >= 0.64
    failed = [r for r in point["waypoints"] if r["unreliable"] and r["kind"] == "vertical"]
    assert failed and all(r["v_failed"] == min(r["v_arrival"], 8.0) for r in failed)


def test_the_input_files_bytes_are_hashed_too(tmp_path, dataset2):
    """A certificate of a file records the SHA-256 of its bytes beside the canonical one."""
    path = tmp_path / "d2.csv"
    write_instance(dataset2, path)
    inst = uavplan.load(path)
    _, doc = certified(tmp_path, inst, source=path)
    assert doc["instance"]["file_sha256"] == hashlib.sha256(path.read_bytes()).hexdigest()
    assert doc["instance"]["sha256"] == instance_digest(dataset2)


def test_the_digest_covers_every_bit_of_points_and_parameters_but_not_the_name(dataset2):
    """One ulp of one coordinate, or one parameter, changes the digest; the name does not."""
    base = instance_digest(dataset2)
    assert instance_digest(uavplan.load("dataset2")) == base
    coords = dataset2.coords.copy()
    coords[5, 0] = np.nextafter(coords[5, 0], math.inf)
    moved = uavplan.Instance(
        dataset2.ids, coords, dataset2.kinds, dataset2.unreliable, dataset2.params, "x"
    )
    assert instance_digest(moved) != base
    assert instance_digest(dataset2.with_params(dataset2.params)) == base
    looser = uavplan.load("dataset2", theta=20.5)
    assert instance_digest(looser) != base
    renamed = uavplan.Instance(
        dataset2.ids, dataset2.coords, dataset2.kinds, dataset2.unreliable, dataset2.params, "y"
    )
    assert instance_digest(renamed) == base


def test_an_infeasible_answer_is_certified_with_its_reason(tmp_path, dataset2):
    """An instance cut off by its limits is certified infeasible with an empty front."""
    inst = uavplan.load("dataset2", delta=1.0)
    result, doc = certified(tmp_path, inst)
    assert (doc["status"], doc["front"]) == ("infeasible", [])
    assert doc["reason"] == result.reason


def test_the_target_is_checked_before_the_solve_and_source_needs_a_certificate(tmp_path, dataset2):
    """A certificate that cannot be written is refused before any work; source alone is
    refused."""
    with pytest.raises(OutputError, match="must end in .json"):
        uavplan.solve(dataset2, certificate=tmp_path / "c.txt")
    (tmp_path / "d.json").mkdir()
    with pytest.raises(OutputError, match="is a directory"):
        uavplan.solve(dataset2, certificate=tmp_path / "d.json")
    with pytest.raises(OptionError, match="source"):
        uavplan.solve(dataset2, source="dataset2")


def test_the_schema_is_valid_and_refuses_what_it_must(tmp_path, dataset2):
    """The schema is a valid draft 2020-12 schema; a missing field, a NaN, a wrong type and
    bytes that are not JSON are CertificateErrors naming the field."""
    import jsonschema

    jsonschema.Draft202012Validator.check_schema(json.loads(SCHEMA_PATH.read_text()))
    _, doc = certified(tmp_path, dataset2)
    del doc["instance"]["sha256"]
    with pytest.raises(CertificateError, match=r"field instance: 'sha256' is a required"):
        validate(doc, "c.json")
    text = (tmp_path / "c.json").read_text()
    bad = tmp_path / "bad.json"
    bad.write_text(text.replace('"gap": 0.0', '"gap": NaN', 1))
    with pytest.raises(CertificateError, match="not a JSON document"):
        read_certificate(bad)
    bad.write_text(text.replace('"problem": 1', '"problem": 4', 1))
    with pytest.raises(CertificateError, match=r"field solve\.problem: 4 is not one of"):
        read_certificate(bad)
    bad.write_bytes(b"\xff\xfe")
    with pytest.raises(CertificateError, match="cannot be read"):
        read_certificate(bad)


@pytest.mark.parametrize("where", ["objective", "method"])
def test_a_schema_refusal_quotes_a_huge_value_in_a_short_line(tmp_path, dataset2, where):
    """A 2 MB value the schema refuses is quoted cut to a few dozen characters, not whole."""
    _, doc = certified(tmp_path, dataset2)
    doc["solve"][where] = "x" * 2_000_000
    with pytest.raises(CertificateError, match=rf"field solve\.{where}: 'x+\.\.\.") as caught:
        validate(doc, "c.json")
    assert len(str(caught.value)) < 1000


def test_turning_from_dict_keeps_a_recorded_heading_bit_for_bit():
    """A unit heading read back is kept as written; anything else is refused."""
    t = Turning(heading=(3.0, 1.0, 0.1))
    back = Turning.from_dict(t.as_dict())
    assert back == t and back.heading == t.heading
    with pytest.raises(OptionError, match="unit vector"):
        Turning.from_dict({"radius": 200.0, "heading_at_a": [2.0, 0.0, 0.0], "model": "paper"})


def test_the_schemas_names_are_the_registrys():
    """Every enum of the schema lists the registry's names (methods, objectives, backends,
    formulations, statuses, provers, turning models), and its options and software the
    registry's and the version report's, so that neither can change without the other."""
    from tampered import enums, schema

    from uavplan.solvers.certificates.fields import schema_enums

    ours, expected = enums(), schema_enums()
    options, software = expected.pop("solve.options"), expected.pop("software")
    for field, values in expected.items():
        assert ours[field] == values, field
    listed = schema()["properties"]["solve"]["properties"]["options"]["properties"]
    assert set(listed) == set(options)
    assert list(schema()["properties"]["software"]["properties"]) == software


@pytest.fixture(scope="module")
def documents(tmp_path_factory):
    """Certificates of Problems 1 (with a no-fly zone), 2 and 3 on a small instance."""
    from uavplan.model import Reliability
    from uavplan.model.zones import Sphere

    folder = tmp_path_factory.mktemp("docs")
    inst, rel = case("tight", 3)
    zoned = inst.with_zones([Sphere(1e6, 1e6, 1e6, 10.0, name="far")])
    out = {}
    for problem, options in (
        (1, {"instance": zoned}),
        (2, {"turning": Turning(heading=(1.0, 0.0, 0.0))}),
        (3, {"reliability": Reliability(0.8, 8.0), "objective": "tradeoff"}),
    ):
        options.setdefault("instance", inst)
        path = folder / f"p{problem}.json"
        uavplan.solve(options.pop("instance"), problem=problem, certificate=path, **options)
        out[problem] = read_certificate(path)
    return out


@pytest.mark.parametrize("problem", [1, 2, 3])
def test_every_enum_and_every_closed_object_refuses_what_it_does_not_list(documents, problem):
    """At every nesting level of each problem's certificate, an enum field set to an unknown
    name and an object given an unknown key are refused, naming the field."""
    from tampered import malformed

    from uavplan.solvers.certificates.certificate import check_document

    cases = malformed(documents[problem])
    fields = {c.field for c in cases}
    assert {"solve.objective", "solve.method", "solve.options", "front[0].waypoints[0]"} <= fields
    if problem == 1:
        assert {"instance.zones[0]", "instance.zones[0].shape"} <= fields
    else:
        setting = "instance.turning" if problem == 2 else "instance.reliability"
        assert setting in fields
    for bad in cases:
        with pytest.raises(CertificateError) as caught:
            check_document(bad.apply(documents[problem]), "c.json")
        assert str(caught.value).startswith(f"c.json: field {bad.field}: "), (bad.what, caught)


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (lambda d: d["solve"].__setitem__("objective", "prob1"),
         "field solve.objective: label of Problem 1 solves pareto, min-corrections, "
         "min-length, weighted, not 'prob1'"),
        (lambda d: d["solve"].__setitem__("method", "bnb"),
         "field solve.method: 'bnb' is no method of Problem 1"),
        (lambda d: d["solve"].update(method="astar", objective="astar", backend="highs"),
         "field solve.backend: astar of Problem 1 takes no backend"),
        (lambda d: d["solve"]["options"].__setitem__("max_nodes", 5),
         "field solve.options.max_nodes: not an option of label for pareto"),
        (lambda d: d["solve"]["options"].__setitem__("start", "label"),
         "field solve.options.start: label takes greedy, none, astar, ga, not 'label'"),
        (lambda d: d["solve"]["options"].__setitem__("start", "nonsense"),
         "field solve.options.start: expected one of none, greedy, label, astar, ga, got "),
        (lambda d: d["solve"].__setitem__("started", "yesterday"),
         "field solve.started: 'yesterday' is not an ISO 8601 time with its offset"),
        (lambda d: d["instance"].__setitem__("turning", {"radius": 200.0, "heading_at_a": None,
                                                        "model": "paper"}),
         "field instance.turning: Problem 1 takes no turning settings"),
        (lambda d: d["instance"].__setitem__("name", "report\u202egpj.exe"),
         "field instance.name: must not contain"),
    ],
)  # fmt: skip
def test_what_the_schema_cannot_say_is_refused_naming_the_field(documents, change, message):
    """A method, objective, backend or option the problem's method does not take, or settings
    of another problem: refused, naming the field."""
    from uavplan.solvers.certificates.certificate import check_document

    bad = copy.deepcopy(documents[1])
    change(bad)
    with pytest.raises(CertificateError, match=f"^c.json: {re.escape(message)}"):
        check_document(bad, "c.json")


def test_numbers_no_double_holds_and_fractions_that_are_none_are_exit_2_not_a_crash(
    tmp_path, documents
):
    """A cap of 1e999 (infinity once read), an integer of 400 digits and a fraction 1/0 are
    refused naming the field; so are turning settings the model refuses."""
    text = json.dumps(documents[3])
    bad = tmp_path / "bad.json"
    cases = [
        (text.replace('"cap": 8.0', '"cap": 1e999'),
         "field instance.reliability.cap: a number beyond the range of a double"),
        (text.replace('"cap": 8.0', '"cap": 1' + "0" * 400),
         "field instance.reliability.cap: an integer beyond the range of a double"),
        (re.sub('"probability_fraction": "[^"]*"', '"probability_fraction": "1/0"', text, count=1),
         r"field front\[0\]\.probability_fraction: '1/0' does not match"),
    ]  # fmt: skip
    for changed, message in cases:
        assert changed != text
        bad.write_text(changed)
        with pytest.raises(CertificateError, match=f"^{re.escape(str(bad))}: {message}"):
            read_certificate(bad)
    turned = copy.deepcopy(documents[2])
    turned["instance"]["turning"]["heading_at_a"] = [2.0, 0.0, 0.0]
    bad.write_text(json.dumps(turned))
    with pytest.raises(CertificateError, match="field instance.turning: .*unit vector"):
        read_certificate(bad)
