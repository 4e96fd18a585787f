"""Problem 3, unreliable corrections: exact probabilities of reaching B.

* :mod:`.certain_front`: the paths certain to arrive (the all-fail flight) by label-setting or
  the MILP; :mod:`.probability_front`: the maximum-probability and trade-off answers over
  :mod:`.outcome_search` (branch and bound over outcome distributions),
  :mod:`.outcome_labels` (labels dominated by transport of probability mass) and
  :mod:`.budget_listing` (enumeration within a correction budget).
* :mod:`.goal` (what a search is asked and what it found), :mod:`.result` (its answer as a
  :class:`~uavplan.solvers.result.Result`), :mod:`.problem1_baseline` (Problem 1's front as
  the first incumbents).

Probabilities are exact fractions throughout; no tolerance decides a probability.

Imports: the model, the top of :mod:`uavplan.solvers`, the table of
:mod:`uavplan.solvers.pipeline`, :mod:`uavplan.solvers.labels` and
:mod:`uavplan.solvers.milp`.
"""
