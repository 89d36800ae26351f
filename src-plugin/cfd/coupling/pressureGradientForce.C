/* liggghts-mcg: force model 'pressureGradient'. GPL-2.0-or-later. */
#include "pressureGradientForce.H"
#include "addToRunTimeSelectionTable.H"
#include "fvcGrad.H"

namespace Foam
{
namespace mcg
{

defineTypeNameAndDebug(pressureGradientForce, 0);
addToRunTimeSelectionTable(forceModel, pressureGradientForce, dictionary);

pressureGradientForce::pressureGradientForce(const dictionary& dict, const fvMesh& mesh, const word& name)
:
    forceModel(dict, mesh, name)
{}

void pressureGradientForce::prepare(const fluidState& f)
{
    gradp_ = fvc::grad(f.p);
}

vector pressureGradientForce::force(const particleSample& s, scalar& K) const
{
    K = 0;
    return -s.vol*s.rho*gradp_()[s.cell];
}

} // namespace mcg
} // namespace Foam
