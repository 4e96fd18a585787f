"""The question and the pipeline that answers it.

* The table every method reads: :mod:`.registry` (problems, methods, objectives, their options
  and the two certifiers of each objective), :mod:`.options` (every option: its summary,
  default and accepted values, declared by :mod:`.accepts`), :mod:`.task` (a validated call,
  :class:`~.task.Task`, which each runner receives) and :mod:`.objectives` (what each
  objective minimises).
* :mod:`.solve`: :func:`~.solve.solve`, the one entry point, which validates the call against
  the table, rules out the unreachable, and runs the method's runner or ``certify``; its
  Parameters section is written from the table by :mod:`.docstring`.

Imports: the model and the top of :mod:`uavplan.solvers` (status, result, tolerance, gate). A
method may import the table (``registry``, ``options``, ``task``, ``objectives``), never
:mod:`.solve`, which imports the methods' packages.
"""
