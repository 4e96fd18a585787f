"""Tests of verify: a certificate holds, and every kind of tampering is caught and named."""

import copy

import pytest

import uavplan
from uavplan.model import Turning, write_instance
from uavplan.solvers.certificate import CertificateError, read_certificate
from uavplan.solvers.verify import verify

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
    ],
)  # fmt: skip
def test_each_tampered_claim_is_a_named_failure(doc, tamper, failure):
    """A changed path, parameter, length, waypoint, count, bound, prover or status fails."""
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
