"""Helpers shared by the project's scripts (stdlib only).

    from mcgtools import mpi_launcher      # the MPI launcher (MCG_MPIRUN)
    from mcgtools import foam              # OpenFOAM dictionaries through foamDictionary
"""
from .mpi import mpi_launcher  # noqa: F401
from . import foam  # noqa: F401
