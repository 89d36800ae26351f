/* liggghts-mcg: void-fraction models. GPL-2.0-or-later. */
#include "voidFractionModel.H"
#include "addToRunTimeSelectionTable.H"
#include "surfaceFields.H"
#include "voidfraction.h"

namespace Foam
{
namespace mcg
{

defineTypeNameAndDebug(voidFractionModel, 0);
defineRunTimeSelectionTable(voidFractionModel, dictionary);
defineTypeNameAndDebug(centreVoidFraction, 0);
addToRunTimeSelectionTable(voidFractionModel, centreVoidFraction, dictionary);
defineTypeNameAndDebug(dividedVoidFraction, 0);
addToRunTimeSelectionTable(voidFractionModel, dividedVoidFraction, dictionary);
defineTypeNameAndDebug(porousCubeVoidFraction, 0);
addToRunTimeSelectionTable(voidFractionModel, porousCubeVoidFraction, dictionary);


autoPtr<voidFractionModel> voidFractionModel::New
(
    const dictionary& dict, const fvMesh& mesh, const meshSearch& search
)
{
    const word modelType(dict.get<word>("voidFractionModel"));
    Info<< "mcg coupling: void fraction model " << modelType << endl;
    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);
    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict, "voidFractionModel", modelType, *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }
    return autoPtr<voidFractionModel>(cstrIter()(dict, mesh, search));
}


label voidFractionModel::locate(const point& p, label seed) const
{
    if (seed >= 0 && mesh_.pointInCell(p, seed, polyMesh::FACE_PLANES)) return seed;
    if (!localBounds_.contains(p)) return -1;
    const label c = seed >= 0 ? search_.findCell(p, seed, true) : -1;
    // a walk from the particle's cell stops short at a baffle (a part of a particle on the
    // Wurster tube's other side) or a concave boundary: a tree search then
    return c >= 0 ? c : search_.findCell(p, -1, true);
}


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


bool axisAlignedHex(const fvMesh& mesh, label celli, boundBox& bb)
{
    bb = boundBox(mesh.points(), mesh.cellPoints()[celli], false);
    const vector s = bb.span();
    return mesh.cells()[celli].size() == 6
        && mag(s.x()*s.y()*s.z() - mesh.V()[celli]) <= 1e-9*mesh.V()[celli];
}


List<FixedList<label, 6>> axisNeighbours(const fvMesh& mesh)
{
    List<FixedList<label, 6>> nb(mesh.nCells());
    forAll(nb, c) nb[c] = -1;
    const labelUList& own = mesh.owner();
    const labelUList& nei = mesh.neighbour();
    const vectorField& Sf = mesh.Sf();
    forAll(nei, f)
    {
        const vector& s = Sf[f];
        const direction d = mag(s.x()) >= max(mag(s.y()), mag(s.z())) ? 0 : (mag(s.y()) >= mag(s.z()) ? 1 : 2);
        const bool up = s[d] > 0;   // the neighbour lies on the +d side of the owner
        nb[own[f]][2*d + (up ? 1 : 0)] = nei[f];
        nb[nei[f]][2*d + (up ? 0 : 1)] = own[f];
    }
    return nb;
}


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
