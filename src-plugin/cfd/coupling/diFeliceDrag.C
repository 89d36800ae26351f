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

scalar diFeliceDrag::K(scalar Vg, scalar dp, scalar eps, scalar rho, scalar mu, scalar urel) const
{
    return ::mcg::drag::difelice_grain_K(Vg, eps, rho, mu, dp, urel);
}

} // namespace mcg
} // namespace Foam
