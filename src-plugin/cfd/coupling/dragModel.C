/* liggghts-mcg: drag models. GPL-2.0-or-later. */
#include "dragModel.H"

namespace Foam
{
namespace mcg
{

defineTypeNameAndDebug(dragModel, 0);
defineRunTimeSelectionTable(dragModel, dictionary);

autoPtr<dragModel> dragModel::New(const dictionary& props, const dictionary& coupling)
{
    if (coupling.found("dragModel"))
    {
        FatalIOErrorInFunction(coupling)
            << "couplingProperties: 'dragModel' belongs inside dragProps: write"
            << " dragProps { dragModel " << coupling.get<word>("dragModel") << "; }"
            << exit(FatalIOError);
    }
    if (!props.found("dragModel"))
    {
        FatalIOErrorInFunction(coupling)
            << "couplingProperties: the force model 'drag' needs its law: dragProps { dragModel "
            << "gidaspow; } (or diFelice)" << exit(FatalIOError);
    }
    const word modelType(props.get<word>("dragModel"));
    Info<< "mcg coupling: drag model " << modelType << endl;
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);
    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            props, "dragModel", modelType, *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }
    return autoPtr<dragModel>(cstrIter()(props));
}

} // namespace mcg
} // namespace Foam
