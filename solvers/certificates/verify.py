"""Re-check a certificate (:mod:`uavplan.solvers.certificates.certificate`) with the independent
checker.

:func:`verify` takes a certificate and the instance it claims to answer (by default, loaded
from the certificate's ``source`` with the certificate's parameters) and checks every claim:

1. the instance: its canonical SHA-256 must be the certificate's, so the points, every
   parameter and the no-fly zones are those certified (a file whose bytes differ but whose
   content is the same, a converted copy for example, is noted, not refused), and the zones
   the certificate lists must be the instance's, zone by zone;
2. every front point, through :func:`uavplan.check` under the certificate's problem, turning
   and correction model: the path is feasible; the corrections, the length, the probability
   and its exact fraction, and every waypoint are the checker's own, to the last bit; the gap
   is ``(length - bound) / length``; an optimal point's bound does not exceed its length;
3. the front itself, as the objective's answer is
(:data:`~uavplan.solvers.pipeline.registry.ANSWERS`):
   for a Pareto front (:data:`FRONTS`), corrections strictly increasing and each length
   shorter than the one before by more than the package's length tolerance
   (:mod:`uavplan.solvers.front_order`); in a trade-off, no point dominating another under
   the same order; one point at most otherwise; a status that says optimal only if every
   point is, and provers that are methods the solve ran;
4. with ``resolve``, the same question solved again by another exact method (the certifier of
   the objective that did not make the certificate, or label-setting's partner), whose front
   must be the same front as ``certify`` compares them (the same corrections and
   probabilities, lengths to the package's tolerance: :func:`.front_order.same_front`).

Steps 1 to 3 prove what the certificate shows: its paths, their values and their order. What
it claims beyond them -- that no path is missing or shorter (optimal), that none exists
(infeasible) -- only a second search can prove, so without ``resolve`` the verdict lists those
claims as not checked (:attr:`~uavplan.solvers.certificates.verdict.Verdict.unchecked`), and its
last line never says "every claim holds" while one is. Each failed claim is one sentence naming the
point and the field.
"""

from __future__ import annotations

import math
from fractions import Fraction
from pathlib import Path
from typing import Any

from ...model import Instance, InstanceError, Reliability, Turning, check, load
from ...model.quoting import quote
from ...model.zones import as_zones, zone_to_dict
from ..pipeline.registry import CERTIFIERS, OBJECTIVES, options_of
from ..status import Status
from ..tolerance import same_length, strictly_shorter
from .certificate import CertificateError, check_document, file_digest, instance_digest
from .certify import same_values, values
from .claims import (
    answer_failures,
    form,
    fraction,
    open_claims,
    prover_failures,
    status_failures,
)
from .verdict import RESOLVE_HINT, Verdict

FRONTS = tuple(o.name for o in OBJECTIVES.values() if o.answer == "front")
"""The objectives whose answer is a (corrections, length) Pareto front."""


def verify(
    document: dict[str, Any],
    instance: Instance | str | None = None,
    *,
    resolve: bool = False,
    time_limit: float | None = None,
) -> Verdict:
    """Check every claim of ``document`` (a certificate read by
    :func:`~uavplan.solvers.certificates.certificate.read_certificate`).

    Parameters
    ----------
    document
        The certificate.
    instance
        The instance it answers: an :class:`~uavplan.model.Instance`, or a bundled name or
        file path, loaded with the certificate's parameters. Default: the certificate's
        ``source``.
    resolve
        Also solve the question again by another exact method and compare the fronts.
    time_limit
        Seconds for the re-solve (default: none); a re-solve stopped by it is a failure to
        confirm, not a refutation, and is reported as a note.

    Returns
    -------
    Verdict
        The failed claims (none when every checked claim holds), what was checked, and what
        was not (without ``resolve``: optimality and infeasibility; with it, a re-solve that
        stopped before its proof).

    Raises
    ------
    CertificateError
        If a field of ``document`` is refused
        (:func:`~uavplan.solvers.certificates.certificate.check_document`), or the instance cannot
        be found (no ``source`` and none given).
    InstanceError
        If the instance's file cannot be read.
    """
    check_document(document, "the certificate")
    verdict = Verdict()
    inst = _instance(document, instance, verdict)
    if inst is None:
        return verdict
    solved = document["solve"]
    problem = solved["problem"]
    turning, reliability = _settings(document["instance"])
    failed = len(verdict.failures)
    for i, point in enumerate(document["front"], start=1):
        _point(inst, point, i, problem, turning, reliability, verdict)
    if len(verdict.failures) == failed:
        count = len(document["front"])
        flown = f"{count} paths, each" if count > 1 else "1 path,"
        flown += " as the checker flies it"
        verdict.checked.append(f"feasibility of every path: {flown if count else 'no path'}")
    failed = len(verdict.failures)
    _front(document, verdict)
    verdict.failures += answer_failures(document) + status_failures(document)
    verdict.failures += prover_failures(document)
    if len(verdict.failures) == failed:
        verdict.checked.append(f"the answer's form: {form(document)}")
    claims = open_claims(document)
    if not claims:
        verdict.checked.append(
            f"optimality: none claimed (status {document['status']}, no point proved)"
        )
    if resolve:
        _resolve(inst, document, turning, reliability, verdict, time_limit, claims)
    else:
        verdict.unchecked += [f"{c} ({what}): not re-proved ({RESOLVE_HINT})" for c, what in claims]
    return verdict


def _instance(
    document: dict[str, Any], given: Instance | str | None, verdict: Verdict
) -> Instance | None:
    block = document["instance"]
    params = block["parameters"]
    if isinstance(given, Instance):
        inst, where = given, "the given instance"
    else:
        source = given if given is not None else block["source"]
        if source is None:
            raise CertificateError(
                "the certificate names no source (its instance was built in memory): give the "
                "instance to verify it against"
            )
        inst, where = load(source, **params), str(source)
        if block["file_sha256"] is not None and _is_file(source):
            if file_digest(source) != block["file_sha256"]:
                verdict.notes.append(
                    f"the bytes of {source} differ from the certified file's; its content is "
                    "compared below"
                )
    if instance_digest(inst) != block["sha256"]:
        why = "the points, the parameters or the no-fly zones are not those certified"
        changed = _changed_parameters(given, block)
        if changed:
            why += f" ({where} has {changed})"
        elif _zones_differ(inst, block):
            why = f"its no-fly zones are not those certified{_zones_differ(inst, block)}"
        verdict.failures.append(
            f"instance: the SHA-256 of {where} under the certificate's parameters is "
            f"{instance_digest(inst)[:16]}..., the certificate's {block['sha256'][:16]}...: {why}"
        )
        return None
    if inst.n != block["points"]:
        verdict.failures.append(
            f"instance: {inst.n} points, the certificate says {block['points']}"
        )
    listed = _zones_differ(inst, block)
    if listed:
        verdict.failures.append(
            f"instance: the certificate's no-fly zones are not the instance's{listed}"
        )
        return None
    verdict.checked.append(f"instance {where}: SHA-256 {block['sha256'][:16]}... matches")
    return inst


def _changed_parameters(given: Instance | str | None, block: dict[str, Any]) -> str:
    """Which recorded parameters differ from the source's own (for a source that has its
    own: a bundled instance or an own-format file), as ``"alpha1 = 25.0, not 26.0"``."""
    try:
        if isinstance(given, Instance):
            own = given.params.as_dict()
        else:
            own = load(given if given is not None else block["source"]).params.as_dict()
    except (InstanceError, ValueError):  # a contest file carries no parameters
        return ""
    return ", ".join(
        f"{k} = {quote(own[k])}, not {quote(v)}"
        for k, v in block["parameters"].items()
        if own.get(k) != v
    )


def _zones_differ(inst: Instance, block: dict[str, Any]) -> str:
    """Where the zones the certificate lists differ from the instance's (``": zone 3 is ..."``),
    ``""`` if they are the same or the certificate lists none (one written before zones)."""
    listed = block.get("zones")
    if listed is None:
        return ""
    try:
        zones = as_zones(listed)
    except ValueError as exc:
        return f": {exc}"
    if zones == inst.zones:
        return ""
    if len(zones) != len(inst.zones):
        return f": {len(zones)} zones listed, the instance has {len(inst.zones)}"
    k = next(k for k, (a, b) in enumerate(zip(zones, inst.zones)) if a != b)
    ours, theirs = zone_to_dict(zones[k]), zone_to_dict(inst.zones[k])
    return f": zone {k} is listed as {ours}, the instance's is {theirs}"


def _is_file(source: str) -> bool:
    return Path(source).is_file()


def _settings(block: dict[str, Any]) -> tuple[Turning | None, Reliability | None]:
    turning = block["turning"]
    reliability = block["reliability"]
    t = None if turning is None else Turning.from_dict(turning)
    r = None if reliability is None else Reliability(reliability["success"], reliability["cap"])
    return t, r


def _point(
    inst: Instance,
    point: dict[str, Any],
    i: int,
    problem: int,
    turning: Turning | None,
    reliability: Reliability | None,
    verdict: Verdict,
) -> None:
    where = f"front point {i} ({point['corrections']} corrections)"
    if (problem == 2 and turning is None) or (problem == 3 and reliability is None):
        verdict.failures.append(f"{where}: the certificate lacks Problem {problem}'s settings")
        return
    report = check(inst, point["path"], problem, turning, reliability)
    if not report.feasible:
        verdict.failures.append(f"{where}: the path is infeasible: {report.first_violation}")
        return
    fails = []
    claims: dict[str, Any] = {"corrections": report.corrections, "length": report.length}
    if reliability is not None:
        claims["probability"] = report.probability
        claims["probability_fraction"] = str(report.exact_probability)
    if turning is not None:
        claims["chord_length"] = report.chord_length
    for key, ours in claims.items():
        if point.get(key) != ours:
            fails.append(f"{key} is {quote(point.get(key))}, the checker's {quote(ours)}")
    expected_rows = report.waypoint_records()
    rows = point["waypoints"]
    if len(rows) != len(expected_rows):
        fails.append(f"{len(rows)} waypoints, the path has {len(expected_rows)}")
    else:
        for row, ours in zip(rows, expected_rows):
            wrong = [k for k in ours if row.get(k) != ours[k]]
            extra = [k for k in row if k not in ours]
            if wrong or extra:
                k = (wrong or extra)[0]
                fails.append(
                    f"waypoint {row.get('id')}: {k} is {quote(row.get(k))}, the checker's "
                    f"{quote(ours.get(k))}"
                )
                break
    fails += _bound(point)
    verdict.failures.extend(f"{where}: {f}" for f in fails)
    if not fails:
        verdict.checked.append(
            f"{where}: feasible, {report.length!r} m and every waypoint as the checker flies it"
        )


def _bound(point: dict[str, Any]) -> list[str]:
    length, bound, gap = point["length"], point["bound"], point["gap"]
    fails = []
    if bound is not None and gap is not None:
        ours = (length - bound) / length if length else 0.0
        if gap != ours:
            fails.append(f"gap is {quote(gap)}, (length - bound) / length is {quote(ours)}")
    if point["status"] == Status.OPTIMAL.value:
        if bound is None or not (bound <= length or same_length(bound, length)):
            fails.append(
                f"optimal, yet its bound {quote(bound)} exceeds its length {quote(length)}"
            )
        if not point["proved_by"]:
            fails.append("optimal, yet no method is named as its prover")
    return fails


def _front(document: dict[str, Any], verdict: Verdict) -> None:
    front = document["front"]
    objective = document["solve"]["objective"]
    if objective in FRONTS:
        for a, b in zip(front, front[1:]):
            shorter = strictly_shorter(b["length"], a["length"])
            if not (a["corrections"] < b["corrections"] and shorter):
                verdict.failures.append(
                    f"front: the point with {b['corrections']} corrections and "
                    f"{b['length']!r} m does not improve on {a['corrections']}, {a['length']!r} m"
                )
    optimal = document["status"] == Status.OPTIMAL.value
    if optimal and any(p["status"] != Status.OPTIMAL.value for p in front):
        verdict.failures.append("status: optimal, yet a front point is not proved optimal")
    if document["status"] == Status.INFEASIBLE.value and front:
        verdict.failures.append("status: infeasible, yet the front holds a path")


def _resolve(
    inst: Instance,
    document: dict[str, Any],
    turning: Turning | None,
    reliability: Reliability | None,
    verdict: Verdict,
    time_limit: float | None,
    claims: list[tuple[str, str]],
) -> None:
    """Solve the question again by the objective's other exact method: each claim is
    re-proved, refuted, or listed as not re-proved with the reason (never passed over)."""
    from ..pipeline.solve import solve  # the pipeline imports the certificate module

    solved = document["solve"]
    problem, objective, method = solved["problem"], solved["objective"], solved["method"]
    pair = CERTIFIERS.get((problem, objective))
    if pair is None:
        why = f"no exact method solves {objective} of Problem {problem}"
        verdict.unchecked += [f"{c} ({what}): not re-proved ({why})" for c, what in claims]
        if not claims:
            verdict.notes.append(f"nothing re-solved: {why}")
        return
    other = pair[1] if method == pair[0] else pair[0]
    takes = options_of(problem, other, objective)
    recorded = solved["options"]
    kept = {"budget", "weights", "preference", "max_labels", "max_sequences", "max_nodes"}
    given = {k: recorded[k] for k in kept if k in takes and recorded.get(k) is not None}
    if "weights" in given:
        given["weights"] = tuple(given["weights"])
    if problem == 2:
        given["turning"] = turning
    if problem == 3:
        given["reliability"] = reliability
    if time_limit is not None:
        given["time_limit"] = time_limit
    again = solve(inst, other, objective, problem=problem, **given)
    if again.status not in (Status.OPTIMAL, Status.INFEASIBLE):
        why = f"the re-solve by {other} stopped before its proof: {again.status.value}"
        verdict.unchecked += [f"{c} ({what}): not re-proved ({why})" for c, what in claims]
        if not claims:
            verdict.notes.append(f"{why}; nothing confirmed or refuted")
        return
    claimed = [(p["corrections"], p["length"], fraction(p)) for p in document["front"]]
    ours = values(again.front)
    if not claims:
        verdict.notes.append(
            f"the certificate is {document['status']}; {other} finds the front {_shown(ours)}"
        )
        return
    if document["status"] not in (Status.OPTIMAL.value, Status.INFEASIBLE.value):
        proved = [p for p in document["front"] if p["status"] == Status.OPTIMAL.value]
        claimed = [(p["corrections"], p["length"], fraction(p)) for p in proved]
        missing = [c for c in claimed if not any(same_values([c], [o]) for o in ours)]
        if missing:
            verdict.failures.append(
                f"re-solve by {other}: the front is {_shown(ours)}; the points claimed "
                f"optimal {_shown(missing)} are not on it"
            )
            return
    elif not same_values(claimed, ours):
        verdict.failures.append(
            f"re-solve by {other}: the front is {_shown(ours)}, the certificate's {_shown(claimed)}"
        )
        return
    for claim, what in claims:
        verdict.checked.append(f"{claim} ({what}): re-proved by {other}, the same answer")


def _shown(front: list[tuple[int, float, Fraction | None]]) -> str:
    parts = []
    for k, length, p in front:
        prob = "" if p is None else f", p = {p}"
        parts.append(f"({k}, {length:.4f} m{prob})" if math.isfinite(length) else f"({k})")
    return "[" + ", ".join(parts) + "]" if parts else "empty"


__all__ = ["FRONTS", "RESOLVE_HINT", "Verdict", "verify"]
