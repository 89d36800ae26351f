"""Helpers shared by the project's scripts (stdlib only).

    from mcgtools import mpi_launcher
"""
from .mpi import mpi_launcher  # noqa: F401
