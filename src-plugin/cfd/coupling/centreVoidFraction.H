/*---------------------------------------------------------------------------*\
  liggghts-mcg: void-fraction model 'centre': the whole volume in the cell holding the centre.
  GPL-2.0-or-later.
\*---------------------------------------------------------------------------*/
#ifndef mcgCentreVoidFraction_H
#define mcgCentreVoidFraction_H

#include "voidFractionModel.H"

namespace Foam
{
namespace mcg
{

class centreVoidFraction : public voidFractionModel
{
public:
    TypeName("centre");
    centreVoidFraction(const dictionary& dict, const fvMesh& mesh, const meshSearch& search)
    : voidFractionModel(dict, mesh, search) {}
    void share(const point&, scalar, label, DynamicList<label>&, DynamicList<scalar>&) const;
};

} // namespace mcg
} // namespace Foam

#endif
