"""How the project's scripts start MPI ranks: one place, set by the environment.

MCG_MPIRUN, when set, is the launcher as a shell would split it (e.g. "mpiexec",
"srun --mpi=pmix", "mpirun --hostfile hosts"); '-np N' is appended. Otherwise 'mpirun',
with Open MPI's --allow-run-as-root when the scripts run as root (Open MPI refuses root
without it; other MPIs do not know the flag, so set MCG_MPIRUN for them).
"""
import os
import shlex


def mpi_launcher(np_, oversubscribe=False):
    """the command prefix that starts np_ ranks ([] for one rank)"""
    if np_ <= 1:
        return []
    env = os.environ.get("MCG_MPIRUN", "").strip()
    if env:
        return shlex.split(env) + ["-np", str(np_)]
    cmd = ["mpirun"]
    if hasattr(os, "geteuid") and os.geteuid() == 0:
        cmd.append("--allow-run-as-root")
    if oversubscribe:
        cmd.append("--oversubscribe")
    return cmd + ["-np", str(np_)]


def shared_machine_env(env=None):
    """the environment for ranks that share their cores with other jobs (the test suite runs
    several tests at once): Open MPI may oversubscribe, binds no rank to a core, and yields
    the core while it waits for a message instead of spinning on it. A spinning rank that
    waits for a partner which is not scheduled holds the core it waits for: two 2-rank runs
    on 2 cores, each sure it has both, then run many times slower than one after the other.
    The variables are Open MPI's; other MPIs ignore them."""
    e = dict(os.environ if env is None else env)
    e["OMPI_MCA_rmaps_base_oversubscribe"] = "1"
    e["OMPI_MCA_mpi_yield_when_idle"] = "1"
    e["OMPI_MCA_hwloc_base_binding_policy"] = "none"
    return e


if __name__ == "__main__":
    print(" ".join(mpi_launcher(2)))
