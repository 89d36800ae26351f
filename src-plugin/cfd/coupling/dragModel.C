/* liggghts-mcg: drag models. GPL-2.0-or-later. */
#include "dragModel.H"

namespace Foam
{
namespace mcg
{

defineTypeNameAndDebug(dragModel, 0);
defineRunTimeSelectionTable(dragModel, dictionary);

autoPtr<dragModel> dragModel::New(const dictionary& dict)
{
    const word modelType(dict.get<word>("dragModel"));
    Info<< "mcg coupling: drag model " << modelType << endl;
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);
    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict, "dragModel", modelType, *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }
    return autoPtr<dragModel>(cstrIter()(dict));
}

} // namespace mcg
} // namespace Foam
