/* liggghts-mcg: force model 'drag'. GPL-2.0-or-later. */
#include "dragForce.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace mcg
{

defineTypeNameAndDebug(dragForce, 0);
addToRunTimeSelectionTable(forceModel, dragForce, dictionary);

dragForce::dragForce(const dictionary& dict, const fvMesh& mesh, const word& name)
:
    forceModel(dict, mesh, name),
    law_(dragModel::New(props_, dict))
{}

vector dragForce::force(const particleSample& s, scalar& K) const
{
    K = law_->K(s);
    return K*s.slip;
}

} // namespace mcg
} // namespace Foam
