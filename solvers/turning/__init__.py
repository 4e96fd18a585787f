"""Problem 2, a minimum turning radius: two exact routes over the Problem 1 relaxation.

* :mod:`.front`: what both routes share, the front of flown lengths and its stopping rule;
  :mod:`.zones`: the relaxation that no-fly zones leave (each zone shrunk to the core every
  flight of a chord through it enters).
* :mod:`.labels` over :mod:`.layers`: label enumeration of turning flights;
  :mod:`.milp`: MILP enumeration of sequences with no-good cuts.

Imports: the model, the top of :mod:`uavplan.solvers`, the table of
:mod:`uavplan.solvers.pipeline`, :mod:`uavplan.solvers.labels` and
:mod:`uavplan.solvers.milp`.
"""
