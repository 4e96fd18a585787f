"""Tests of verify: a certificate holds, and every kind of tampering is caught and named."""

import copy
import re

import pytest
from tampered import CLAIMS, malformed

import uavplan
from uavplan.model import Turning, write_instance
from uavplan.solvers.certificates.certificate import CertificateError, read_certificate
from uavplan.solvers.certificates.verify import verify

from unreliable import case


@pytest.fixture(scope="module")
def doc(tmp_path_factory, dataset2):
    """A certificate of data set 2's front (label-setting)."""
    path = tmp_path_factory.mktemp("cert") / "c.json"
    uavplan.solve(dataset2, certificate=path, source="dataset2")
    return read_certificate(path)


def test_an_honest_certificate_holds_and_so_does_its_resolve(doc):
    """Every claim of a fresh certificate holds; MILP re-solves it to the same front."""
    verdict = verify(doc, resolve=True)
    assert verdict.holds, verdict.failures
    assert verdict.complete and verdict.unchecked == []
    assert verdict.checked[-1] == (
        "optimality (the answer is complete and every point optimal): re-proved by milp, the "
        "same answer"
    )
    assert verdict.summary().endswith("\ncertificate: every claim holds")


@pytest.mark.parametrize(
    ("tamper", "failure"),
    [
        (lambda d: d["front"][0]["path"].__setitem__(3, 212),
         "front point 1 (12 corrections): "),
        (lambda d: d["instance"]["parameters"].__setitem__("theta", 25.0),
         "instance: the SHA-256 of dataset2 under the certificate's parameters is "),
        (lambda d: d["front"][0].__setitem__("length", d["front"][0]["length"] - 1.0),
         "front point 1 (12 corrections): length is "),
        (lambda d: d["front"][0]["waypoints"][2].__setitem__("h_arrival", 0.0),
         "front point 1 (12 corrections): waypoint "),
        (lambda d: d["front"][0].__setitem__("corrections", 11),
         "front point 1 (11 corrections): corrections is 11, the checker's 12"),
        (lambda d: d["front"][0].__setitem__("bound", d["front"][0]["length"] + 10.0),
         "front point 1 (12 corrections): gap is "),
        (lambda d: d["front"][0].__setitem__("proved_by", []),
         "front point 1 (12 corrections): optimal, yet no method"),
        (lambda d: d.__setitem__("status", "infeasible"),
         "status: infeasible, yet the front holds a path"),
        (lambda d: d.__setitem__("status", "not_found"),
         "status: not_found, yet the front holds a path"),
        (lambda d: d.__setitem__("front", []), "status: optimal, yet the front holds no path"),
    ],
)  # fmt: skip
def test_each_tampered_claim_is_a_named_failure(doc, tamper, failure):
    """A changed path, parameter, length, waypoint, count, bound, prover or status, or a
    status its front does not allow, fails."""
    bad = copy.deepcopy(doc)
    tamper(bad)
    verdict = verify(bad)
    assert not verdict.holds
    assert verdict.failures[0].startswith(failure), verdict.failures


def test_a_resolve_that_disagrees_is_a_failure(tmp_path, dataset1):
    """A front short of a point passes the checker but not the re-solve: data set 1's front
    (8 and 9 corrections) without its 9-correction point, claimed by the MILP, is refuted by
    label-setting."""
    cert = tmp_path / "c.json"
    uavplan.solve(dataset1, certificate=cert, source="dataset1")
    bad = read_certificate(cert)
    assert [p["corrections"] for p in bad["front"]] == [8, 9]
    bad["front"].pop()
    bad["solve"]["method"] = "milp"
    bad["front"][0]["proved_by"] = ["milp"]
    verdict = verify(bad, resolve=True)
    assert len(verdict.failures) == 1
    assert verdict.failures[0] == (
        "re-solve by label: the front is [(8, 104861.0650 m), (9, 103516.8862 m)], the "
        "certificate's [(8, 104861.0650 m)]"
    )


def test_a_file_with_the_same_content_is_noted_not_refused(tmp_path, dataset2):
    """Verifying against a converted copy: the bytes differ, the content is the same."""
    path = tmp_path / "d2.csv"
    write_instance(dataset2, path)
    cert = tmp_path / "c.json"
    uavplan.solve(uavplan.load(path), certificate=cert, source=path)
    doc = read_certificate(cert)
    path.write_text(path.read_text().replace("# uavplan instance", "# a copy of the instance"))
    verdict = verify(doc)
    assert verdict.holds and verdict.notes[0].startswith(f"the bytes of {path} differ")


def test_problem_2_and_3_certificates_hold(tmp_path, dataset2):
    """Turning (with a given heading) and unreliable corrections re-check bit for bit."""
    cert = tmp_path / "p2.json"
    uavplan.solve(dataset2, problem=2, turning=Turning(heading=(0.3, 1, 0.2)), certificate=cert)
    assert verify(read_certificate(cert), dataset2, resolve=True).holds
    inst, rel = case("tight", 3)
    cert = tmp_path / "p3.json"
    uavplan.solve(inst, problem=3, objective="tradeoff", reliability=rel, certificate=cert)
    verdict = verify(read_certificate(cert), inst, resolve=True)
    assert verdict.holds, verdict.failures
    bad = read_certificate(cert)
    true = bad["front"][-1]["probability_fraction"]
    bad["front"][-1]["probability_fraction"] = "1/2"
    failure = verify(bad, inst).failures[0]
    assert failure.endswith(f"probability_fraction is '1/2', the checker's '{true}'")


def test_a_certificate_of_an_instance_in_memory_needs_the_instance(tmp_path, dataset2):
    """No source recorded: verify asks for the instance rather than guessing it."""
    cert = tmp_path / "c.json"
    uavplan.solve(dataset2, certificate=cert)
    with pytest.raises(CertificateError, match="names no source"):
        verify(read_certificate(cert))
    assert verify(read_certificate(cert), "dataset2").holds


@pytest.fixture(scope="module")
def milp_front(tmp_path_factory):
    """A 40-point instance whose front has two points, certified by the MILP (so that
    ``resolve`` re-solves it by label-setting, in milliseconds), and the instance."""
    from helpers import random_instance

    inst = random_instance(5, n=40)
    path = tmp_path_factory.mktemp("milp") / "c.json"
    uavplan.solve(inst, method="milp", certificate=path)
    doc = read_certificate(path)
    assert [p["corrections"] for p in doc["front"]] == [2, 3]
    return doc, inst


@pytest.mark.parametrize("resolve", [False, True], ids=["plain", "resolve"])
@pytest.mark.parametrize("claim", CLAIMS, ids=lambda c: c.what)
def test_each_false_claim_is_refuted_or_named_as_not_checked(milp_front, claim, resolve):
    """Every class of false claim whose paths stay feasible (a reversed front, a removed or a
    dominated point, a longer path claimed optimal, infeasibility, a prover that did not
    run): refuted, or listed as not checked, and never "every claim holds"."""
    doc, inst = milp_front
    verdict = verify(claim.apply(doc, inst), inst, resolve=resolve)
    expected = claim.resolved if resolve else claim.plain
    text = verdict.summary()
    assert (0 if verdict.holds else 1) == expected.code, text
    assert all(words in text for words in expected.words), text
    assert "every claim holds" not in text and not verdict.complete


@pytest.mark.parametrize("resolve", [False, True], ids=["plain", "resolve"])
def test_the_honest_certificate_says_what_it_checked(milp_front, resolve):
    """Unchanged, the certificate holds; without resolve its optimality is named as not
    checked, with it as re-proved by label-setting, and only then is every claim said to
    hold."""
    doc, inst = milp_front
    verdict = verify(doc, inst, resolve=resolve)
    assert verdict.holds, verdict.failures
    assert "feasibility of every path: 2 paths, each as the checker flies it" in verdict.checked
    if resolve:
        assert verdict.complete and verdict.summary().endswith("certificate: every claim holds")
        assert verdict.checked[-1].endswith("re-proved by label, the same answer")
    else:
        assert verdict.unchecked == [
            "optimality (the answer is complete and every point optimal): not re-proved (run "
            "with --resolve)"
        ]
        assert verdict.summary().endswith(
            "certificate: every checked claim holds; not checked: optimality (run with --resolve)"
        )


@pytest.mark.parametrize("resolve", [False, True], ids=["plain", "resolve"])
def test_a_malformed_document_is_refused_before_any_claim_is_checked(milp_front, resolve):
    """Each unknown enum value and each unknown key of the schema's walk, and the reported
    case (an unknown objective over a reversed front): a CertificateError naming the field,
    with or without resolve."""
    doc, inst = milp_front
    cases = malformed(doc)
    assert len(cases) >= 15
    for bad in cases:
        with pytest.raises(
            CertificateError, match=f"^the certificate: field {re.escape(bad.field)}: "
        ):
            verify(bad.apply(doc), inst, resolve=resolve)
    bogus = copy.deepcopy(doc)
    bogus["solve"]["objective"] = "bogus"
    bogus["front"].reverse()
    with pytest.raises(CertificateError, match="field solve.objective: 'bogus' is not one of"):
        verify(bogus, inst, resolve=resolve)


def test_a_heuristic_claiming_optimal_fails_and_a_heuristic_answer_claims_nothing(tmp_path):
    """A heuristic's certificate checks every claim it makes (feasibility); one that claims
    a proof names a prover that did not run."""
    from helpers import random_instance

    inst = random_instance(5, n=40)
    path = tmp_path / "c.json"
    uavplan.solve(inst, method="astar", certificate=path)
    doc = read_certificate(path)
    verdict = verify(doc, inst)
    assert verdict.complete, verdict.summary()
    assert "optimality: none claimed (status feasible, no point proved)" in verdict.checked
    for p in doc["front"]:
        p.update(status="optimal", proved_by=["label"], bound=p["length"], gap=0.0)
    doc["status"] = "optimal"
    verdict = verify(doc, inst)
    k = doc["front"][0]["corrections"]
    assert verdict.failures == [
        f"front point 1 ({k} corrections): proved by label, which the solve did not run (astar "
        "is a heuristic)"
    ]


def test_a_trade_off_with_a_dominated_point_and_two_points_of_one_point_objectives_fail(
    tmp_path,
):
    """Problem 3's trade-off: a point repeated is dominated; a one-point objective (here
    max-probability) answered with two points fails, naming the objective."""
    inst, rel = case("tight", 2)
    for objective, failure in (
        ("tradeoff", "front: the point with "),
        ("max-probability", "front: 2 points, yet max-probability answers with one"),
    ):
        path = tmp_path / f"{objective}.json"
        uavplan.solve(inst, problem=3, objective=objective, reliability=rel, certificate=path)
        doc = read_certificate(path)
        assert verify(doc, inst).holds
        doc["front"].append(copy.deepcopy(doc["front"][-1]))
        assert verify(doc, inst).failures[0].startswith(failure), verify(doc, inst).failures


def test_a_resolve_stopped_before_its_proof_leaves_the_claim_not_checked(milp_front, monkeypatch):
    """A re-solve that a limit stopped proves nothing either way: the optimality claim is
    listed as not re-proved, with the reason, and the verdict does not say every claim holds."""
    import dataclasses

    from uavplan.solvers.pipeline import solve as pipeline
    from uavplan.solvers.status import Status

    real = pipeline.solve

    def stopped(*args, **kwargs):
        return dataclasses.replace(real(*args, **kwargs), status=Status.TIME_LIMIT)

    monkeypatch.setattr(pipeline, "solve", stopped)
    doc, inst = milp_front
    verdict = verify(doc, inst, resolve=True, time_limit=5.0)
    assert verdict.holds and not verdict.complete
    assert verdict.unchecked == [
        "optimality (the answer is complete and every point optimal): not re-proved (the "
        "re-solve by label stopped before its proof: time_limit)"
    ]
    assert verdict.summary().endswith(
        "certificate: every checked claim holds; not checked: optimality"
    )


def test_points_proved_by_a_stopped_solve_are_re_proved_one_by_one(tmp_path):
    """A certify run that only label-setting finished is recorded as label's, with certify's
    options and status time_limit: it is read, its proved points are listed as not checked,
    and --resolve re-proves them, or refutes a longer path claimed optimal among them."""
    from tampered import longer, point_of

    from helpers import random_instance

    inst = random_instance(5, n=40)
    path = tmp_path / "c.json"
    uavplan.solve(inst, method="certify", certificate=path)
    doc = read_certificate(path)
    assert doc["solve"]["backend"] == "highs"
    doc["solve"]["method"], doc["status"] = "label", "time_limit"
    for p in doc["front"]:
        p["proved_by"] = ["label"]
    verdict = verify(doc, inst)
    assert verdict.holds and verdict.unchecked == [
        "optimality (of the points with 2, 3 corrections): not re-proved (run with --resolve)"
    ]
    verdict = verify(doc, inst, resolve=True)
    assert verdict.complete, verdict.summary()
    assert verdict.checked[-1] == (
        "optimality (of the points with 2, 3 corrections): re-proved by milp, the same answer"
    )
    before, last = doc["front"]
    doc["front"][-1] = point_of(inst, longer(inst, last["path"], before["length"]), "label")
    verdict = verify(doc, inst, resolve=True)
    assert len(verdict.failures) == 1 and "the points claimed optimal" in verdict.failures[0]


def _every_solve():
    from uavplan.solvers.pipeline import registry

    for problem in registry.PROBLEMS:
        for method in registry.methods(problem):
            for objective in registry.objectives_of(problem, method) or (None,):
                yield problem, method, objective


@pytest.mark.parametrize(("problem", "method", "objective"), list(_every_solve()))
def test_every_methods_certificate_is_read_back_and_every_claim_checked(
    tmp_path, problem, method, objective
):
    """Each (problem, method, objective) of the registry writes a certificate that the
    reader accepts, and that verify --resolve checks to the end: every claim checked, the
    optimality of an exact answer re-proved."""
    from uavplan.solvers.pipeline import registry

    from helpers import random_instance

    options = {"problem": problem, "method": method}
    if objective is not None:
        options["objective"] = objective
    if objective == "weighted" or method.startswith("ga"):
        options["preference"] = 0.5
    if method.startswith("ga"):
        options.update(generations=5, population=10)
    inst = random_instance(1, n=25)  # a two-point front in Problems 1 and 2
    if problem == 3:
        inst, options["reliability"] = case("tight", 3)
    uavplan.solve(inst, certificate=tmp_path / "c.json", **options)
    verdict = verify(read_certificate(tmp_path / "c.json"), inst, resolve=True)
    assert verdict.complete, verdict.summary()
    exact = method == registry.CERTIFY or registry.find(problem, method).exact
    proved = [c for c in verdict.checked if "re-proved by" in c]
    assert len(proved) == exact, verdict.checked
