/* liggghts-mcg: drag law 'gidaspow'. GPL-2.0-or-later. */
#include "gidaspowDrag.H"
#include "addToRunTimeSelectionTable.H"
#include "drag.h"

namespace Foam
{
namespace mcg
{

defineTypeNameAndDebug(gidaspowDrag, 0);
addToRunTimeSelectionTable(dragModel, gidaspowDrag, dictionary);

scalar gidaspowDrag::K(scalar Vg, scalar dp, scalar eps, scalar rho, scalar mu, scalar urel) const
{
    return ::mcg::drag::grain_drag_coefficient(Vg, eps, rho, mu, dp, urel);
}

} // namespace mcg
} // namespace Foam
