/*---------------------------------------------------------------------------*\
  liggghts-mcg: void-fraction models of the DEM-CFD coupling (run-time selectable).
  GPL-2.0-or-later (as OpenFOAM and LIGGGHTS).

  couplingProperties:
      voidFractionModel  porousCube;   // centre | divided | porousCube

  Each model shares a particle's volume, computed from its actual (possibly shrunk)
  diameter, among cells: weights that sum to one (physics/voidfraction.h). Each model is one
  file pair (<name>VoidFraction.H/.C) that registers itself in the run-time selection table.
\*---------------------------------------------------------------------------*/
#ifndef mcgVoidFractionModel_H
#define mcgVoidFractionModel_H

#include "fvMesh.H"
#include "volFields.H"
#include "meshSearch.H"
#include "DynamicList.H"
#include "runTimeSelectionTables.H"

namespace Foam
{
namespace mcg
{

//- the bounding box of cell celli; true when the cell is an axis-aligned hexahedron (6 faces,
//  and a volume equal to its bounding box's), as porousCube and the trilinear interpolation
//  of the coupling need
bool axisAlignedHex(const fvMesh& mesh, label celli, boundBox& bb);

//- per cell of an axis-aligned hexahedral mesh (one face a side), its face neighbour in -x +x
//  -y +y -z +z (-1: a boundary, a baffle or a processor face): porousCube's walk and the
//  coupling's trilinear interpolation
List<FixedList<label, 6>> axisNeighbours(const fvMesh& mesh);


class voidFractionModel
{
protected:
    const fvMesh& mesh_;
    const meshSearch& search_;
    //- the bounding box of this rank's part of the mesh (mesh.bounds() is the whole mesh's in
    //  a parallel run): points outside it are not looked up here
    const boundBox localBounds_;

    //- cell holding p, walking from seed (-1, or a walk that stops short: tree search); -1
    //  outside this rank's mesh
    label locate(const point& p, label seed) const;

public:
    TypeName("voidFractionModel");

    declareRunTimeSelectionTable
    (
        autoPtr, voidFractionModel, dictionary,
        (const dictionary& dict, const fvMesh& mesh, const meshSearch& search),
        (dict, mesh, search)
    );

    voidFractionModel(const dictionary&, const fvMesh& mesh, const meshSearch& search)
    : mesh_(mesh), search_(search), localBounds_(mesh.points(), false)
    {}

    static autoPtr<voidFractionModel> New
    (
        const dictionary& dict, const fvMesh& mesh, const meshSearch& search
    );

    virtual ~voidFractionModel() = default;

    //- append (cell, volume) pairs of the particle at c with diameter d whose centre lies in
    //  cell 'centreCell' of this rank (-1: not on this rank). Volumes of parts outside this
    //  rank's cells are left to the rank that holds them (they look the particle up too).
    virtual void share
    (
        const point& c, scalar d, label centreCell,
        DynamicList<label>& cells, DynamicList<scalar>& vols
    ) const = 0;
};


} // namespace mcg
} // namespace Foam

#endif
