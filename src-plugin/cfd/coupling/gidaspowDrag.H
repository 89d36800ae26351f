/*---------------------------------------------------------------------------*\
  liggghts-mcg: drag law 'gidaspow' of the DEM-CFD coupling.  GPL-2.0-or-later.

  Gidaspow: Ergun for eps <= 0.8, Wen-Yu above (physics/drag.h), with volume-based CG scaling: a grain
  of regular volume V_g gets V_g / V_p primary particles' drag at the primary diameter d_p.
\*---------------------------------------------------------------------------*/
#ifndef mcggidaspowDrag_H
#define mcggidaspowDrag_H

#include "dragModel.H"

namespace Foam
{
namespace mcg
{

class gidaspowDrag : public dragModel
{
public:
    TypeName("gidaspow");
    gidaspowDrag(const dictionary& dict) : dragModel(dict) {}
    scalar K(const particleSample& s) const;
};

} // namespace mcg
} // namespace Foam

#endif
