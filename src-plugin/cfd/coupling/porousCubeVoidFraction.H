/*---------------------------------------------------------------------------*\
  liggghts-mcg: void-fraction model 'porousCube' (the paper's): the volume-equivalent cube's overlap with
  each cell. Needs an axis-aligned hexahedral mesh (checked); a cube larger than a cell (a coarse
  grain on a mesh not coarsened with it) spreads over every cell it covers.
  GPL-2.0-or-later.
\*---------------------------------------------------------------------------*/
#ifndef mcgPorousCubeVoidFraction_H
#define mcgPorousCubeVoidFraction_H

#include "voidFractionModel.H"

namespace Foam
{
namespace mcg
{

class porousCubeVoidFraction : public voidFractionModel
{
    scalar minCellEdge_;
    List<boundBox> cellBb_;
    List<FixedList<label, 6>> nb_;  // per cell: its neighbour in -x +x -y +y -z +z (-1: none)

    //- the cell holding q by a walk from box to box (at most maxSteps cells; -1: stopped at a
    //  cell without a neighbour on that side)
    label walk(const point& q, label seed, label maxSteps) const;
public:
    TypeName("porousCube");
    porousCubeVoidFraction(const dictionary& dict, const fvMesh& mesh, const meshSearch& search);
    void share(const point&, scalar, label, DynamicList<label>&, DynamicList<scalar>&) const;
};

} // namespace mcg
} // namespace Foam

#endif
