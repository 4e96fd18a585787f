"""The one solve pipeline: validate the call, rule out the unreachable, run the method or certify.

:func:`solve` is the package's entry point for every problem and method, exact or heuristic:

1. the call is validated against the registry (:func:`~uavplan.solvers.pipeline.task.make_task`): an
   option that does not apply, or a value out of range, is an
   :class:`~uavplan.model.option_error.OptionError` (a ``ValueError``) naming it;
2. an instance whose leg-length limits cut A from B is answered ``infeasible`` at once, with
   the reason (:func:`~uavplan.model.arcs.reachability_issue`), by every method alike; in
   Problem 2 the legs are those of its relaxation
   (:func:`~uavplan.solvers.turning.zones.relaxation_of`), so that a chord through a no-fly
   zone, which a turning flight may curve around, cuts nothing unless it enters the zone's
   core, which every flight of it enters;
3. given ``incumbents`` must name existing points and pass the checker (else an
   ``incumbents`` :class:`~uavplan.model.option_error.OptionError`: bad input, not a bug); a
   ``start`` of ``astar`` or ``ga`` runs that heuristic for incumbents
   (:func:`~uavplan.heuristics.warm.warm_paths`), which become ``incumbents``;
4. the method's runner (``run(instance, task)``, named in the registry) solves, or ``certify``
   runs the two certifying methods and compares them (:mod:`uavplan.solvers.certificates.certify`).

Every path any runner returns has gone through the checker
(:func:`~uavplan.solvers.gate.certified_point`) before it is reported.
"""

from __future__ import annotations

import dataclasses
import importlib
import os
import time
from collections.abc import Callable, Sequence
from typing import Any

from ...model import Instance, Reliability, Turning, check, reachability_issue
from ...model.files import check_target
from ...model.option_error import OptionError
from ..certificates.certificate import certificate_of, now, write_certificate
from ..certificates.certify import certify
from ..milp.backends import backend_class
from ..result import Result
from ..status import Status
from ..step import OnStep
from ..turning.zones import relaxation_of
from .options import HEURISTIC_STARTS, OPTIONS
from .registry import CERTIFY, find
from .task import Task, make_task


def solve(
    instance: Instance,
    method: str | None = None,
    objective: str | None = None,
    time_limit: float | None = None,
    progress: Callable[[str], None] | None = None,
    *,
    on_step: OnStep | None = None,
    problem: int = 1,
    backend: str | None = None,
    formulation: str | None = None,
    start: str | None = None,
    warm: str | None = None,
    preference: float | None = None,
    incumbents: Sequence[Sequence[int]] | None = None,
    turning: Turning | None = None,
    reliability: Reliability | None = None,
    budget: int | None = None,
    seed: int | None = None,
    generations: int | None = None,
    population: int | None = None,
    on_generation: Callable[[Any], None] | None = None,
    weights: tuple[float, float, float] | None = None,
    max_labels: int | None = None,
    max_sequences: int | None = None,
    max_nodes: int | None = None,
    certificate: str | os.PathLike[str] | None = None,
    source: str | os.PathLike[str] | None = None,
) -> Result:
    """Solve ``instance`` by ``method`` for ``objective`` and return the (checked) answer.

    Parameters
    ----------
    instance
        The instance.
    method
        A method of ``problem`` (:func:`uavplan.solvers.pipeline.registry.methods`): ``label``,
        ``milp``, ``certify`` (two exact methods that must agree), Problem 3's ``bnb`` and
        ``enumerate``, or a heuristic (``ga``, ``ga-traditional``, ``astar``,
        ``astar-basic``). Default: the objective's first exact method.
    objective
        ``pareto`` (default), ``min-corrections``, ``min-length`` or ``weighted`` (Problems 1
        and 2); ``prob1`` (default), ``max-probability`` or ``tradeoff`` (Problem 3). A
        heuristic has its own cost and takes none.
    time_limit, progress, problem, backend, ...
        The options of :data:`uavplan.solvers.pipeline.options.OPTIONS` (``problem``: 1, 2 or 3);
        each applies to the methods the registry says and any other is refused. ``None`` means
        not given.
    certificate
        A ``.json`` file to write the answer's certificate to
        (:mod:`uavplan.solvers.certificates.certificate`; re-checked by :func:`uavplan.verify`). The
        target is checked before the solve starts; the file is written whole or not at all.
    source
        Where ``instance`` was read from (a bundled name or a file path), recorded in the
        certificate with the SHA-256 of the file's bytes; only with ``certificate``.

    Returns
    -------
    Result
        The front (or a heuristic's one path), its status and how it was obtained.

    Raises
    ------
    OptionError
        (a ``ValueError``) for an option that does not apply, or a value out of range.
    CertificationError
        If ``certify``'s two methods disagree.
    CheckerRejected
        If a method returns a path the checker rejects (a bug in that method).
    OutputError
        If ``certificate`` cannot be written (a ``ValueError``), before anything is solved.

    Notes
    -----
    The function is long only by its signature and this docstring: every option is a keyword
    of its own, so that a misspelt one is refused by Python and each is documented here; the
    body is the steps of the module docstring, each a function of its own.

    Examples
    --------
    >>> import uavplan
    >>> inst = uavplan.load("dataset2")
    >>> result = uavplan.solve(inst)
    >>> result.status.value, [(p.corrections, round(p.length, 4)) for p in result.front]
    ('optimal', [(12, 109342.2806)])
    >>> uavplan.solve(inst, problem=3, objective="max-probability").front[0].probability
    0.1073741824
    """
    given = {k: v for k, v in locals().items() if k in OPTIONS}
    job = make_task(problem, method, objective, **given)
    if certificate is None:
        if source is not None:
            raise OptionError("source", "only recorded in a certificate: give certificate too")
        return run(instance, job)
    check_target(certificate, ".json")
    started = now()
    result = run(instance, job)
    document = certificate_of(instance, result, job, started=started, finished=now(), source=source)
    write_certificate(document, certificate)
    return result


def run(instance: Instance, job: Task) -> Result:
    """Run a validated task (steps 2 to 4 of the module docstring)."""
    backend = job.options.get("backend")
    if backend is not None:  # its library may be a missing extra: said before any work
        backend_class(backend)
    began = time.perf_counter()
    given_incumbents(instance, job)
    legs = legs_of(instance, job)
    issue = reachability_issue(legs, cores=legs is not instance)
    if issue is not None:
        return unreachable(instance, job, issue, time.perf_counter() - began)
    job = heuristic_start(instance, job)
    if job.method == CERTIFY:
        return certify(instance, job, run_method)
    return run_method(instance, job)


def legs_of(instance: Instance, job: Task) -> Instance:
    """The instance whose candidate arcs are the legs ``job``'s problem may fly: Problem 2's
    relaxation, ``instance`` itself otherwise."""
    turning = job.turning_for(instance)
    return instance if turning is None else relaxation_of(instance, turning)


def run_method(instance: Instance, job: Task) -> Result:
    """Run one method (not ``certify``) through its registered runner."""
    module, function = find(job.problem, job.method).runner.split(":")
    runner = getattr(importlib.import_module(f"uavplan.{module}"), function)
    return runner(instance, job)  # type: ignore[no-any-return]


def unreachable(instance: Instance, job: Task, issue: str, runtime: float) -> Result:
    """The answer when no chain of legs joins A to B: infeasible, whatever the method."""
    return Result(
        instance.name,
        job.method,
        job.objective,
        [],
        Status.INFEASIBLE,
        runtime,
        reason=issue,
        problem=job.problem,
        turning=job.turning_for(instance),
        reliability=job.reliability_for(instance),
    )


def given_incumbents(instance: Instance, job: Task) -> None:
    """Refuse given incumbents that name no such point, or that the checker rejects: they
    are bad input (an ``incumbents`` :class:`OptionError`), not a method's bug."""
    for path in job["incumbents"] or ():
        missing = [p for p in path if not instance.has_id(p)]
        if missing:
            raise OptionError("incumbents", f"path {list(path)} names no such points {missing}")
        report = check(instance, list(path), job.problem, job.turning_for(instance))
        if not report.feasible:
            raise OptionError(
                "incumbents", f"path {list(path)} is infeasible: {report.first_violation}"
            )


def heuristic_start(instance: Instance, job: Task) -> Task:
    """A ``start`` of ``astar`` or ``ga``: run the heuristic, add its paths to ``incumbents``.

    The method then starts as with ``none`` (Problem 1) or its own ``greedy`` (Problem 2,
    whose label enumeration always runs its beam); the heuristic's time counts against the
    time limit.
    """
    source = job["start"]
    if source not in HEURISTIC_STARTS:
        return job
    from ...heuristics.warm import warm_paths

    began = time.perf_counter()
    job.say(f"{source} heuristic for the first incumbents ...")
    paths = warm_paths(instance, source, turning=job.turning_for(instance))
    spent = time.perf_counter() - began
    left = None if job.time_limit is None else max(job.time_limit - spent, 1e-9)
    own = "none" if job.problem == 1 else "greedy"
    job = job.with_options(start=own, incumbents=[*(job["incumbents"] or ()), *paths])
    return dataclasses.replace(job, time_limit=left)
