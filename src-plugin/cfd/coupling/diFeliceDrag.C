/* liggghts-mcg: drag law 'diFelice'. GPL-2.0-or-later. */
#include "diFeliceDrag.H"
#include "addToRunTimeSelectionTable.H"
#include "drag.h"

namespace Foam
{
namespace mcg
{

defineTypeNameAndDebug(diFeliceDrag, 0);
addToRunTimeSelectionTable(dragModel, diFeliceDrag, dictionary);

scalar diFeliceDrag::K(const particleSample& s) const
{
    return ::mcg::drag::difelice_grain_K(s.vol, s.eps, s.rho, s.mu, s.dp, mag(s.slip));
}

} // namespace mcg
} // namespace Foam
