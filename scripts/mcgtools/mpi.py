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


if __name__ == "__main__":
    print(" ".join(mpi_launcher(2)))
