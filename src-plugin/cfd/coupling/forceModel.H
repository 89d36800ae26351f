/*---------------------------------------------------------------------------*\
  liggghts-mcg: the fluid forces on the particles, one run-time selectable model each.
  GPL-2.0-or-later (as OpenFOAM and LIGGGHTS).

  couplingProperties:
      forceModels  (drag pressureGradient);   // applied in this order; an unknown name
                                              // lists the valid ones
      dragProps    { ... }                    // each model's optional <name>Props
                                              // sub-dictionary

  A model is one file pair (<name>Force.H/.C) that registers itself in the run-time
  selection table. Each coupling, the coupling calls prepare() once with the fluid fields
  and then force() for every particle with a particleSample: what the particle is (its
  diameters, factor and regular volume) and what the fluid is where it sits (void fraction,
  the velocity the drag sees, density, viscosity).

  A model whose force the fluid must take back (coupled(): drag, lift) gives it to the
  fluid's momentum equation: the part K (u_f - v) implicitly (momentumCoupling
  semiImplicit, K > 0 returned by force()), anything else explicitly. A force that the fluid
  equations already balance (the pressure gradient: -eps grad p is in the fluid's equation)
  is not coupled. Lift and virtual mass fit the same interface: prepare() computes what they
  need of the fluid (curl U, dU/dt) once per coupling.
\*---------------------------------------------------------------------------*/
#ifndef mcgForceModel_H
#define mcgForceModel_H

#include "fvMesh.H"
#include "volFields.H"
#include "dictionary.H"
#include "runTimeSelectionTables.H"

namespace Foam
{
namespace mcg
{

//- one particle as a force model sees it at a coupling (SI units)
struct particleSample
{
    label cell;     // the cell holding its centre (on this rank)
    point x;        // position [m]
    vector v;       // velocity [m/s]
    vector slip;    // u_f - v: the fluid velocity the drag sees, less the particle's [m/s]
    scalar d;       // actual (contact) diameter, smaller than regular while growing [m]
    scalar dp;      // primary-particle diameter [m]
    scalar l;       // coarse-graining factor
    scalar vol;     // regular volume: l^3 primary volumes [m^3]
    scalar eps;     // void fraction (fluid fraction) at the particle
    scalar rho;     // fluid density [kg/m^3]
    scalar mu;      // fluid dynamic viscosity [Pa s]
};

//- the fluid fields of a coupling (kinematic pressure, as the solver's)
struct fluidState
{
    const volVectorField& U;       // interstitial velocity
    const volScalarField& alpha;   // void fraction
    const volScalarField& p;       // kinematic pressure [m^2/s^2]
    scalar rho;
    scalar nu;
};


class forceModel
{
protected:
    const fvMesh& mesh_;
    //- this model's <name>Props sub-dictionary of couplingProperties (empty if absent)
    const dictionary props_;

public:
    TypeName("forceModel");

    declareRunTimeSelectionTable
    (
        autoPtr, forceModel, dictionary,
        (const dictionary& dict, const fvMesh& mesh, const word& name),
        (dict, mesh, name)
    );

    forceModel(const dictionary& dict, const fvMesh& mesh, const word& name)
    : mesh_(mesh), props_(dict.subOrEmptyDict(name + "Props"))
    {}

    //- the model 'name' of couplingProperties' forceModels
    static autoPtr<forceModel> New(const word& name, const dictionary& dict, const fvMesh& mesh);

    virtual ~forceModel() = default;

    //- true when the fluid takes -F back as a momentum source (drag); false when its own
    //  equations already balance the force (pressure gradient, buoyancy)
    virtual bool coupled() const = 0;

    //- true when force() reads s.slip and s.eps (the coupling then interpolates them)
    virtual bool usesSlip() const { return false; }

    //- once per coupling, before the particles
    virtual void prepare(const fluidState&) {}

    //- the force on one particle [N]; K [kg/s] > 0 when the whole force is K slip, so that
    //  the fluid may take it back implicitly (left 0 otherwise)
    virtual vector force(const particleSample& s, scalar& K) const = 0;
};

} // namespace mcg
} // namespace Foam

#endif
