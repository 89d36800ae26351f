/* liggghts-mcg: void-fraction model 'divided'. GPL-2.0-or-later. */
#include "dividedVoidFraction.H"
#include "addToRunTimeSelectionTable.H"
#include "voidfraction.h"

namespace Foam
{
namespace mcg
{

defineTypeNameAndDebug(dividedVoidFraction, 0);
addToRunTimeSelectionTable(voidFractionModel, dividedVoidFraction, dictionary);


dividedVoidFraction::dividedVoidFraction
(
    const dictionary& dict, const fvMesh& mesh, const meshSearch& search
)
: voidFractionModel(dict, mesh, search)
{
    const std::vector<std::array<double, 3>> o = ::mcg::voidfraction::divided_offsets(14);
    offsets_.setSize(o.size());
    forAll(offsets_, k) offsets_[k] = vector(o[k][0], o[k][1], o[k][2]);
}


void dividedVoidFraction::share
(
    const point& c, scalar d, label centreCell,
    DynamicList<label>& cells, DynamicList<scalar>& vols
) const
{
    const scalar part = ::mcg::voidfraction::sphere_volume(d)/offsets_.size();
    const scalar r = 0.5*d;
    // a particle whose centre is on another rank may still reach into this one
    if (centreCell < 0 && !localBounds_.overlaps(c, sqr(r))) return;
    forAll(offsets_, k)
    {
        const label celli = locate(c + r*offsets_[k], centreCell);
        if (celli >= 0)
        {
            cells.append(celli);
            vols.append(part);
        }
    }
}


} // namespace mcg
} // namespace Foam
