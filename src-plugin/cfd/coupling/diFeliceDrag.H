/*---------------------------------------------------------------------------*\
  liggghts-mcg: drag law 'diFelice' of the DEM-CFD coupling.  GPL-2.0-or-later.

  Di Felice (1994), the CFDEM form: Cd = (0.63 + 4.8 / sqrt(Re))^2, the voidage
  function eps^(2 - chi) (physics/drag.h), with volume-based CG scaling: a grain
  of regular volume V_g gets V_g / V_p primary particles' drag at the primary diameter d_p.
\*---------------------------------------------------------------------------*/
#ifndef mcgdiFeliceDrag_H
#define mcgdiFeliceDrag_H

#include "dragModel.H"

namespace Foam
{
namespace mcg
{

class diFeliceDrag : public dragModel
{
public:
    TypeName("diFelice");
    diFeliceDrag(const dictionary& dict) : dragModel(dict) {}
    scalar K(const particleSample& s) const;
};

} // namespace mcg
} // namespace Foam

#endif
