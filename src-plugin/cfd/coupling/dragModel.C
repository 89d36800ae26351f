/* liggghts-mcg: drag models. GPL-2.0-or-later. */
#include "dragModel.H"
#include "addToRunTimeSelectionTable.H"
#include "drag.h"

namespace Foam
{
namespace mcg
{

defineTypeNameAndDebug(dragModel, 0);
defineRunTimeSelectionTable(dragModel, dictionary);
defineTypeNameAndDebug(gidaspowDrag, 0);
addToRunTimeSelectionTable(dragModel, gidaspowDrag, dictionary);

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

scalar gidaspowDrag::K
(
    scalar Vg, scalar dp, scalar eps, scalar rho, scalar mu, scalar urel
) const
{
    return ::mcg::drag::grain_drag_coefficient(Vg, eps, rho, mu, dp, urel);
}

} // namespace mcg
} // namespace Foam
