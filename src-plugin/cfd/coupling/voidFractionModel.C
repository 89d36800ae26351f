/* liggghts-mcg: void-fraction models: the run-time selection and the mesh helpers they share.
   GPL-2.0-or-later. */
#include "voidFractionModel.H"
#include "surfaceFields.H"

namespace Foam
{
namespace mcg
{

defineTypeNameAndDebug(voidFractionModel, 0);
defineRunTimeSelectionTable(voidFractionModel, dictionary);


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

} // namespace mcg
} // namespace Foam
