/* liggghts-mcg: void-fraction model 'centre'. GPL-2.0-or-later. */
#include "centreVoidFraction.H"
#include "addToRunTimeSelectionTable.H"
#include "voidfraction.h"

namespace Foam
{
namespace mcg
{

defineTypeNameAndDebug(centreVoidFraction, 0);
addToRunTimeSelectionTable(voidFractionModel, centreVoidFraction, dictionary);


void centreVoidFraction::share
(
    const point&, scalar d, label centreCell,
    DynamicList<label>& cells, DynamicList<scalar>& vols
) const
{
    if (centreCell < 0) return;
    cells.append(centreCell);
    vols.append(::mcg::voidfraction::sphere_volume(d));
}


} // namespace mcg
} // namespace Foam
