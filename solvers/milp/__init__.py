"""The MILP of Eq. 13 on a backend: one solve, the drivers over it, and the model as a file.

* :mod:`.run`: one MILP solve with incumbents, cutoffs and the no-good cuts that keep every
  reported path the checker's; :mod:`.drivers`: the ε-constraint sweep, lexicographic and
  weighted objectives over it; :mod:`.eq14`: the paper's scalarisation (Eq. 14).
* :mod:`.export`: the same model written as an MPS or LP file for any other solver.
* :mod:`.backends`: one small interface and one file per solver (HiGHS, SCIP and CP-SAT through
  OR-Tools, cvxpy); the formulation itself is solver-neutral data in
  :mod:`uavplan.model.formulation`.

Imports: the model, the top of :mod:`uavplan.solvers`, the table of
:mod:`uavplan.solvers.pipeline` and :mod:`uavplan.solvers.labels` (its incumbents).
"""
