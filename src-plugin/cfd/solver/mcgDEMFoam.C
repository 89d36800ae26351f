/*---------------------------------------------------------------------------*\
  liggghts-mcg: mcgDEMFoam, a transient incompressible solver for unresolved
  (volume-averaged) DEM-CFD with LIGGGHTS in the same process. GPL-2.0-or-later.

  The fluid (Brandt et al. 2024, eq. 10-11; CFDEM's "set I" form):
    d(eps)/dt + div(eps U) = 0
    d(eps U)/dt + div(eps U U) = -eps grad(p) + div(eps tau) + eps g + S_p/rho_f
  with p kinematic (p/rho_f), the fluid-fraction weighted turbulence model of OpenFOAM
  (PhaseIncompressibleTurbulenceModel: laminar, kEpsilon, ...) and the momentum exchange S_p
  of the particles (src-plugin/cfd/coupling/particleCoupling). PIMPLE (PISO with one outer
  corrector); the CFD step is a fixed multiple of the DEM step, checked at the start.
\*---------------------------------------------------------------------------*/

#include <mpi.h>
#include "fvCFD.H"
#include "singlePhaseTransportModel.H"
#include "PhaseIncompressibleTurbulenceModel.H"
#include "pimpleControl.H"
#include "wallFvPatch.H"
#include "fixedValueFvPatchFields.H"
#include "particleCoupling.H"

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Unresolved DEM-CFD with LIGGGHTS (liggghts-mcg) in the same process:"
        " volume-averaged incompressible flow, Gidaspow drag with volume-based"
        " coarse-graining scaling, run-time selectable void-fraction models."
    );

    // in serial OpenFOAM leaves MPI alone, but LIGGGHTS needs it
    bool parallel = false;
    for (int k = 1; k < argc; ++k) parallel = parallel || std::string(argv[k]) == "-parallel";
    bool ownMpi = false;
    if (!parallel)
    {
        int flag = 0;
        MPI_Initialized(&flag);
        if (!flag) { MPI_Init(&argc, &argv); ownMpi = true; }
    }

    #include "setRootCase.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createControl.H"
    #include "createFields.H"

    int result = 0;
    {
        Foam::mcg::particleCoupling coupling(mesh);

        // the state at the start: void fraction and forces from the initial particles
        coupling.evolve(alpha, Ksl, Us, fExpl, U, alphaPhi, p, rhoValue, nuValue);
        alphaf = fvc::interpolate(alpha);
        alphaPhi = alphaf*phi;

        Info<< "\nStarting time loop\n" << endl;
        while (runTime.run())
        {
            ++runTime;
            Info<< "Time = " << runTime.timeName() << nl << endl;

            coupling.evolve(alpha, Ksl, Us, fExpl, U, alphaPhi, p, rhoValue, nuValue);

            const double t0 = MPI_Wtime();
            alphaf = fvc::interpolate(alpha);
            alphaPhi = alphaf*phi;
            laminarTransport.correct();

            while (pimple.loop())
            {
                #include "UEqn.H"
                while (pimple.correct())
                {
                    #include "pEqn.H"
                }
                if (pimple.turbCorr())
                {
                    turbulence->correct();
                }
            }
            coupling.addCfdTime(MPI_Wtime() - t0);

            if (runTime.writeTime()) coupling.report(false);
            runTime.write();
            runTime.printExecutionTime(Info);
        }
        coupling.report(true);
    }

    Info<< "End\n" << endl;
    if (ownMpi) MPI_Finalize();
    return result;
}
