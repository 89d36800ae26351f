"""Helpers shared by the project's scripts, validation drivers, benchmarks and tests (stdlib only;
the hopper ladder's figures use matplotlib).

    from mcgtools import mpi_launcher       # the MPI launcher (MCG_MPIRUN)
    from mcgtools import foam               # OpenFOAM dictionaries through foamDictionary, FoamFile headers
    from mcgtools import tables             # LIGGGHTS text tables and dump custom files
    from mcgtools import stats              # rates with block standard errors
    from mcgtools import stl                # ASCII STL surfaces
    from mcgtools import revision           # the git revision of a result
    from mcgtools import liggghts, cfdcase  # run LIGGGHTS on an input text, mcgDEMFoam on a case
    from mcgtools import progress           # progress of a long run, its output streamed to a file
    from mcgtools import hopper_ladder      # the hopper validation ladders' driver
    from mcgtools import wurster            # reading back a Wurster coater run

scripts/setup makes the project's .venv find this package (a .pth file naming scripts/); the
tests get it through PYTHONPATH (CTest sets it); the tools in scripts/ find it beside them.
"""
from .mpi import mpi_launcher  # noqa: F401
from . import foam  # noqa: F401
