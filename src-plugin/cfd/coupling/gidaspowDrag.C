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

scalar gidaspowDrag::K(const particleSample& s) const
{
    return ::mcg::drag::grain_drag_coefficient(s.vol, s.eps, s.rho, s.mu, s.dp, mag(s.slip));
}

} // namespace mcg
} // namespace Foam
