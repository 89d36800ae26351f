/* liggghts-mcg: fluid force models. GPL-2.0-or-later. */
#include "forceModel.H"

namespace Foam
{
namespace mcg
{

defineTypeNameAndDebug(forceModel, 0);
defineRunTimeSelectionTable(forceModel, dictionary);

autoPtr<forceModel> forceModel::New(const word& name, const dictionary& dict, const fvMesh& mesh)
{
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(name);
    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict, "forceModels", name, *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }
    Info<< "mcg coupling: force model " << name << endl;
    return autoPtr<forceModel>(cstrIter()(dict, mesh, name));
}

} // namespace mcg
} // namespace Foam
