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
import functools
import importlib
import inspect
import os
import time
from collections.abc import Callable, Sequence
from typing import ParamSpec, TypeVar

from ...heuristics.ga import Generation
from ...model import Instance, Reliability, Turning, check, reachability_issue
from ...model.files import check_target
from ...model.option_error import OptionError
from ..certificates.certificate import certificate_of, now, write_certificate
from ..certificates.certify import certify
from ..milp.backends import backend_class
from ..result import Result
from ..status import Status
from ..step import Step
from ..turning.zones import relaxation_of
from .accepts import did_you_mean
from .options import HEURISTIC_STARTS, OPTIONS
from .registry import CERTIFY, find
from .task import Task, make_task

_P = ParamSpec("_P")
_R = TypeVar("_R")


def keywords_checked(function: Callable[_P, _R]) -> Callable[_P, _R]:
    """``function``, whose call with an unknown keyword is refused by a :class:`TypeError` that
    names the closest keyword it takes (``solve(inst, methd="label")``: did you mean
    ``method``?), as Python's own refusal does only from 3.13 on."""
    kinds = (inspect.Parameter.POSITIONAL_OR_KEYWORD, inspect.Parameter.KEYWORD_ONLY)
    names = [p.name for p in inspect.signature(function).parameters.values() if p.kind in kinds]

    @functools.wraps(function)
    def checked(*args: _P.args, **kwargs: _P.kwargs) -> _R:
        for key in kwargs:
            if key not in names:
                raise TypeError(
                    f"{function.__name__}() got an unexpected keyword argument {key!r}"
                    + did_you_mean(key, names)
                )
        return function(*args, **kwargs)

    return checked


@keywords_checked
def solve(
    instance: Instance,
    method: str | None = None,
    objective: str | None = None,
    time_limit: float | None = None,
    progress: Callable[[str], None] | None = None,
    *,
    on_step: Callable[[Step], None] | None = None,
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
    on_generation: Callable[[Generation], None] | None = None,
    weights: tuple[float, float, float] | None = None,
    max_labels: int | None = None,
    max_sequences: int | None = None,
    max_nodes: int | None = None,
    certificate: str | os.PathLike[str] | None = None,
    source: str | os.PathLike[str] | None = None,
) -> Result:
    """Solve ``instance`` by ``method`` for ``objective`` and return the (checked) answer.

    Each option applies to the methods its entry names, and any other is refused; ``None``, the
    default of each optional keyword, means not given (the method's own default applies). The
    entries are written from the registry (:mod:`uavplan.solvers.pipeline.options`, the
    methods page :doc:`/methods`), which also checks every call.

    Parameters
    ----------
    instance : Instance
        The instance (:func:`uavplan.load`, :func:`uavplan.generate`).
    method : str, optional
        A method of ``problem`` (Problem 1: ``label``, ``milp``, ``certify``, ``ga``,
        ``ga-traditional``, ``astar``, ``astar-basic``; Problem 2: ``label``, ``milp``, ``certify``,
        ``ga``, ``ga-traditional``, ``astar``, ``astar-basic``; Problem 3: ``label``,
        ``outcome-label``, ``bnb``, ``milp``, ``enumerate``, ``certify``). ``certify`` runs two
        independent exact methods, which must agree, and takes the options of both; a heuristic
        minimises its own cost. Default: the objective's first exact method (``label`` for the
        default objective).
    objective : str, optional
        ``pareto`` (default), ``min-corrections``, ``min-length``, ``weighted`` (Problems 1 and 2);
        ``prob1`` (default), ``max-probability``, ``tradeoff`` (Problem 3): ``pareto``, the whole
        (corrections, length) Pareto front (ε-constraint); ``min-corrections``, fewest corrections,
        then shortest (one point); ``min-length``, shortest, then fewest corrections (one point);
        ``weighted``, the minimiser of Eq. 14 with preference α (one supported point); ``prob1``,
        Problem 3: the front of the paths certain to reach B; ``max-probability``, Problem 3: the
        likeliest path within the budget, then fewest corrections, then shortest; ``tradeoff``,
        Problem 3: every non-dominated (probability, corrections, length) within the budget. The
        methods' default is their first objective; a heuristic takes none.
    time_limit : float, optional
        Wall-clock seconds for the whole call. Accepted: x > 0. Every method takes it.
    progress : Callable[[str], None], optional
        Called with one-line progress messages. Accepted: a function f(message: str). Every method
        takes it.
    on_step : Callable[[Step], None], optional
        Called with each step of an ε-constraint sweep (k of n, incumbent, bound, gap, the points
        proved so far). Accepted: a function f(step: Step). Every method takes it.
    problem : {1, 2, 3}, default 1
        The problem: 1: straight legs; 2: a minimum turning radius; 3: unreliable corrections.
    backend : {'highs', 'ortools-scip', 'ortools-cpsat', 'cvxpy'}, default 'highs'
        MILP solver. Taken by ``milp`` (Problems 1, 2 and 3).
    formulation : {'big-m', 'arc-flow', 'arc-pair'}, default 'arc-pair'
        MILP formulation: big-m (the paper's), arc-flow (strengthened) or arc-pair (arc-flow with
        the arc-pair relaxation's bounds). Taken by ``milp`` (Problems 1 and 2).
    start : {'none', 'greedy', 'label', 'astar', 'ga'}, default 'greedy'
        First incumbents: none, greedy (the method's own beam search), label (label-setting's
        front), astar or ga (a heuristic's paths). Taken by ``label`` (Problem 1; ``greedy``,
        ``none``, ``astar``, ``ga`` only), ``milp`` (Problem 1; ``greedy``, ``none``, ``label``,
        ``astar``, ``ga`` only), ``label``, ``milp`` (Problem 2; ``greedy``, ``astar``, ``ga``
        only).
    warm : {'cutoff', 'hint', 'off'}, default 'cutoff'
        How a MILP uses incumbents: cutoff, hint (MIP start) or off. Taken by ``milp`` (Problem 1).
    preference : float, optional
        Preference α in (0, 1) of Eq. 14, the weight of the length. Accepted: 0 < x < 1. Taken by
        ``ga``, ``ga-traditional`` (Problems 1 and 2). Needed by the ``weighted`` objective (every
        exact method). Default for ``ga``, ``ga-traditional``: 0.5.
    incumbents : Sequence[Sequence[int]], default ()
        Feasible paths (point numbers, A to B) known in advance. Accepted: a list of paths, each a
        list of point numbers (integers) from A to B. Taken by ``label``, ``milp`` (Problems 1 and
        2).
    turning : Turning, optional
        Problem 2's turning radius, heading at A and model (default: the instance's radius, free
        heading, geometric). Accepted: a Turning object. Taken by ``label``, ``milp``, ``ga``,
        ``ga-traditional``, ``astar``, ``astar-basic`` (Problem 2).
    reliability : Reliability, optional
        Problem 3's success probability and failure cap (default: the instance's). Accepted: a
        Reliability object. Taken by ``label``, ``outcome-label``, ``bnb``, ``milp``, ``enumerate``
        (Problem 3).
    budget : int, optional
        At most K corrections (default: the fewest possible for max-probability, the cheapest
        probability-1 budget for tradeoff, none for prob1). Accepted: x ≥ 0. Taken by ``label``,
        ``outcome-label``, ``bnb``, ``milp``, ``enumerate`` (Problem 3).
    seed : int, default 0
        Random seed of a GA. Accepted: x ≥ 0. Taken by ``ga``, ``ga-traditional`` (Problems 1 and
        2).
    generations : int, default 200
        GA generations. Accepted: 1 ≤ x ≤ 1000000000. Taken by ``ga``, ``ga-traditional`` (Problems
        1 and 2).
    population : int, default 60
        GA population size. Accepted: 3 ≤ x ≤ 1000000. Taken by ``ga``, ``ga-traditional`` (Problems
        1 and 2).
    on_generation : Callable[[Generation], None], optional
        GA: called with each generation's statistics. Accepted: a function f(generation:
        Generation). Taken by ``ga``, ``ga-traditional`` (Problems 1 and 2).
    weights : tuple[float, float, float], default (0.5, 1.0, 1.0)
        (q1, q2, q3) of the improved sparse A*'s cost q1·R + q2·S + q3·h. Accepted: (q1, q2, q3),
        each x ≥ 0. Taken by ``astar`` (Problems 1 and 2).
    max_labels : int, default 2000000
        Labels the Problem 2 label enumeration may create. Accepted: x ≥ 1. Taken by ``label``
        (Problem 2).
    max_sequences : int, default 2000
        Sequences the Problem 2 MILP enumeration may examine. Accepted: x ≥ 1. Taken by ``milp``
        (Problem 2).
    max_nodes : int, default 5000000
        Nodes the Problem 3 branch and bound may expand. Accepted: x ≥ 1. Taken by ``bnb`` (Problem
        3).
    certificate : str or os.PathLike, optional
        A ``.json`` file to write the answer's certificate to
        (:mod:`uavplan.solvers.certificates.certificate`; re-checked by :func:`uavplan.verify`). The
        target is checked before the solve starts; the file is written whole or not at all.
    source : str or os.PathLike, optional
        Where ``instance`` was read from (a bundled name or a file path), recorded in the
        certificate with the SHA-256 of the file's bytes; only with ``certificate``.
    Returns
    -------
    Result
        The front (or a heuristic's one path), its status and how it was obtained.

    Raises
    ------
    TypeError
        For a keyword ``solve`` does not take, naming the closest one it does.
    OptionError
        (a ``ValueError``) for an option that does not apply, or a value out of range; a
        misspelt name (of a method, an objective, a backend, ...) with the closest one.
    CertificationError
        If ``certify``'s two methods disagree.
    CheckerRejected
        If a method returns a path the checker rejects (a bug in that method).
    OutputError
        If ``certificate`` cannot be written (a ``ValueError``), before anything is solved.

    Notes
    -----
    The function is long only by its signature and this docstring: every option is a keyword
    of its own, so that a type checker refuses a misspelt one and each is documented here; the
    body is the steps of the module docstring, each a function of its own. The Parameters
    section is generated (``scripts/methods_table.py``, which the suite runs with
    ``--check``).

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
