/* liggghts-mcg: force model 'buoyancy'. GPL-2.0-or-later. */
#include "buoyancyForce.H"
#include "addToRunTimeSelectionTable.H"
#include "gravityMeshObject.H"

namespace Foam
{
namespace mcg
{

defineTypeNameAndDebug(buoyancyForce, 0);
addToRunTimeSelectionTable(forceModel, buoyancyForce, dictionary);

buoyancyForce::buoyancyForce(const dictionary& dict, const fvMesh& mesh, const word& name)
:
    forceModel(dict, mesh, name),
    g_(Zero)
{
    const wordList forces(dict.get<wordList>("forceModels"));
    if (forces.found("pressureGradient"))
    {
        FatalIOErrorInFunction(dict)
            << "forceModels has both buoyancy and pressureGradient: the pressure gradient"
            << " holds the buoyancy already (the pressure carries the hydrostatic part);"
            << " use one of them" << exit(FatalIOError);
    }
    // constant/g, as the solver reads it (one object on the run's Time)
    g_ = meshObjects::gravity::New(mesh.time()).value();
}

vector buoyancyForce::force(const particleSample& s, scalar& K) const
{
    K = 0;
    return -s.rho*s.vol*g_;
}

} // namespace mcg
} // namespace Foam
