/*---------------------------------------------------------------------------*\
  liggghts-mcg: force model 'drag'.  GPL-2.0-or-later.

  F = K (u_f - v), K from the drag law that dragProps names (dragModel gidaspow or
  diFelice: dragModel.H), with volume-based CG scaling. Coupled: the fluid takes -F back,
  implicitly under momentumCoupling semiImplicit.
\*---------------------------------------------------------------------------*/
#ifndef mcgDragForce_H
#define mcgDragForce_H

#include "forceModel.H"
#include "dragModel.H"

namespace Foam
{
namespace mcg
{

class dragForce : public forceModel
{
    autoPtr<dragModel> law_;

public:
    TypeName("drag");
    dragForce(const dictionary& dict, const fvMesh& mesh, const word& name);
    bool coupled() const { return true; }
    bool usesSlip() const { return true; }
    vector force(const particleSample& s, scalar& K) const;
};

} // namespace mcg
} // namespace Foam

#endif
