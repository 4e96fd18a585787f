"""Label-setting: Problem 1's exact front by Pareto labels, and the bounds other routes reuse.

* :mod:`.setting`: :func:`~.setting.label_front` (the front) and the beam of incumbents;
  :mod:`.layers`, one layer of labels per number of corrections; :mod:`.dominance`, labels
  compared exactly (integers of the error rule); :mod:`.known_paths`, the Pareto points of
  paths met.
* :mod:`.cost_to_go` and :mod:`.budget_cost_to_go`: backward bounds on what a suffix needs
  (length and error tolerance, with and without a correction budget), which the turning and
  reliability routes prune with too.
* :mod:`.path_listing`: every feasible path, shortest first (the enumerations' source).

Imports: the model, the top of :mod:`uavplan.solvers` and the table of
:mod:`uavplan.solvers.pipeline`; no other method.
"""
