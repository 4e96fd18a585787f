"""Bundled instances in the project's own CSV format (read with :func:`uavplan.load`)."""
