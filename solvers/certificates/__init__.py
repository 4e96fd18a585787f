"""Certificates: two exact methods that must agree, the document that records them, its check.

* :mod:`.certify`: ``certify``, the objective's two independent exact methods run and compared
  (:func:`~uavplan.solvers.front_order.same_front`); a real disagreement is a bug.
* :mod:`.certificate` with ``certificate.schema.json`` and :mod:`.fields`: the document, its
  schema and what the schema cannot say, checked as it is written and as it is read.
* :mod:`.verify` with :mod:`.claims` and :mod:`.verdict`: every claim of a certificate checked
  again through the one checker, a verdict that names what was checked and what was not.

Imports: the model, the top of :mod:`uavplan.solvers` and :mod:`uavplan.solvers.pipeline`
(``verify --resolve`` solves again through :func:`~uavplan.solvers.pipeline.solve.solve`).
"""
