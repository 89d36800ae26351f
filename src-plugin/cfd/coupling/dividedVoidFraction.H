/*---------------------------------------------------------------------------*\
  liggghts-mcg: void-fraction model 'divided': the volume in equal parts at 14 points of the sphere (CFDEM's divided).
  GPL-2.0-or-later.
\*---------------------------------------------------------------------------*/
#ifndef mcgDividedVoidFraction_H
#define mcgDividedVoidFraction_H

#include "voidFractionModel.H"

namespace Foam
{
namespace mcg
{

class dividedVoidFraction : public voidFractionModel
{
    List<vector> offsets_;
public:
    TypeName("divided");
    dividedVoidFraction(const dictionary& dict, const fvMesh& mesh, const meshSearch& search);
    void share(const point&, scalar, label, DynamicList<label>&, DynamicList<scalar>&) const;
};

} // namespace mcg
} // namespace Foam

#endif
