/*---------------------------------------------------------------------------*\
  liggghts-mcg: force model 'pressureGradient'.  GPL-2.0-or-later.

  F = -V_g grad(p) (p the solver's pressure, which holds the hydrostatic part: this is
  buoyancy too), grad(p) in the particle's cell, computed once per coupling. V_g is the
  regular volume (volume-based CG scaling). Not coupled: the fluid equation carries
  -eps grad(p) itself.
\*---------------------------------------------------------------------------*/
#ifndef mcgPressureGradientForce_H
#define mcgPressureGradientForce_H

#include "forceModel.H"

namespace Foam
{
namespace mcg
{

class pressureGradientForce : public forceModel
{
    tmp<volVectorField> gradp_;   // kinematic [m/s^2]

public:
    TypeName("pressureGradient");
    pressureGradientForce(const dictionary& dict, const fvMesh& mesh, const word& name);
    bool coupled() const { return false; }
    void prepare(const fluidState& f);
    vector force(const particleSample& s, scalar& K) const;
};

} // namespace mcg
} // namespace Foam

#endif
