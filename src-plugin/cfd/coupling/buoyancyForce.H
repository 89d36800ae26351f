/*---------------------------------------------------------------------------*\
  liggghts-mcg: force model 'buoyancy'.  GPL-2.0-or-later.

  F = -rho_f V_g g (Archimedes, g from constant/g), for a scene that wants the buoyancy of
  the fluid at rest without the rest of the pressure gradient. pressureGradient holds it
  already (the solver's p carries the hydrostatic part): the two together are refused.
  Not coupled (the fluid's own weight is in its equation).
\*---------------------------------------------------------------------------*/
#ifndef mcgBuoyancyForce_H
#define mcgBuoyancyForce_H

#include "forceModel.H"

namespace Foam
{
namespace mcg
{

class buoyancyForce : public forceModel
{
    vector g_;

public:
    TypeName("buoyancy");
    buoyancyForce(const dictionary& dict, const fvMesh& mesh, const word& name);
    bool coupled() const { return false; }
    vector force(const particleSample& s, scalar& K) const;
};

} // namespace mcg
} // namespace Foam

#endif
