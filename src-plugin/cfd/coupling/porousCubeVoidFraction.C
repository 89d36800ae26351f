/* liggghts-mcg: void-fraction model 'porousCube'. GPL-2.0-or-later. */
#include "porousCubeVoidFraction.H"
#include "addToRunTimeSelectionTable.H"
#include "voidfraction.h"

namespace Foam
{
namespace mcg
{

defineTypeNameAndDebug(porousCubeVoidFraction, 0);
addToRunTimeSelectionTable(voidFractionModel, porousCubeVoidFraction, dictionary);


porousCubeVoidFraction::porousCubeVoidFraction
(
    const dictionary& dict, const fvMesh& mesh, const meshSearch& search
)
: voidFractionModel(dict, mesh, search),
  minCellEdge_(GREAT),
  cellBb_(mesh.nCells())
{
    forAll(mesh.cells(), celli)
    {
        boundBox& bb = cellBb_[celli];
        if (!axisAlignedHex(mesh, celli, bb))
        {
            FatalErrorInFunction
                << "voidFractionModel porousCube needs an axis-aligned hexahedral mesh; cell "
                << celli << " at " << mesh.C()[celli] << " is not one (use 'divided')"
                << exit(FatalError);
        }
        const vector s = bb.span();
        minCellEdge_ = min(minCellEdge_, cmptMin(s));
    }
    reduce(minCellEdge_, minOp<scalar>());
    nb_ = axisNeighbours(mesh);
}


label porousCubeVoidFraction::walk(const point& q, label seed, label maxSteps) const
{
    label cur = seed;
    for (label n = 0; n <= maxSteps && cur >= 0; ++n)
    {
        // the cell is its bounding box: q is in it, or the walk steps across the face on the
        // side where q lies farthest out
        const boundBox& bb = cellBb_[cur];
        label side = -1;
        scalar worst = 0;
        for (direction dir = 0; dir < 3; ++dir)
        {
            const scalar below = bb.min()[dir] - q[dir], above = q[dir] - bb.max()[dir];
            if (below > worst) { worst = below; side = 2*dir; }
            if (above > worst) { worst = above; side = 2*dir + 1; }
        }
        if (side < 0) return cur;
        cur = nb_[cur][side];
    }
    return -1;
}


void porousCubeVoidFraction::share
(
    const point& c, scalar d, label centreCell,
    DynamicList<label>& cells, DynamicList<scalar>& vols
) const
{
    const scalar a = ::mcg::voidfraction::cube_edge(d);
    if (centreCell < 0 && !localBounds_.overlaps(c, sqr(a)))
    {
        return;
    }
    // the cells the cube touches hold the points of a lattice over it, m + 1 points per edge
    // at a spacing no larger than the smallest cell edge (m = 1: its eight corners): a cell
    // that overlaps the cube overlaps it over at least one spacing or holds a cube corner.
    // Grains larger than a cell (coarse grains on a fine mesh) spread over all of them.
    const label m = max(label(1), label(std::ceil(a/minCellEdge_ - 1e-9)));
    const double cc[3] = {c.x(), c.y(), c.z()};
    const scalar lo0 = -0.5*a;
    const scalar step = a/m;
    DynamicList<label> found;
    // from the particle's cell, a lattice point lies at most m/2 + 1 cells away along each axis:
    // a walk from box to box, and the general lookup where it stops (a boundary, a baffle)
    const label maxSteps = 3*(m/2 + 2);
    for (label i = 0; i <= m; ++i)
    for (label j = 0; j <= m; ++j)
    for (label k = 0; k <= m; ++k)
    {
        const point q(c.x() + lo0 + i*step, c.y() + lo0 + j*step, c.z() + lo0 + k*step);
        label celli = centreCell >= 0 ? walk(q, centreCell, maxSteps) : -1;
        if (celli < 0) celli = locate(q, centreCell);
        if (celli < 0 || found.found(celli)) continue;
        found.append(celli);
        const boundBox& bb = cellBb_[celli];
        const double lo[3] = {bb.min().x(), bb.min().y(), bb.min().z()};
        const double hi[3] = {bb.max().x(), bb.max().y(), bb.max().z()};
        cells.append(celli);
        vols.append(::mcg::voidfraction::cube_in_box(cc, a, lo, hi));
    }
}


} // namespace mcg
} // namespace Foam
