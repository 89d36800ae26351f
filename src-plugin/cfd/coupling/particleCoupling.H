/*---------------------------------------------------------------------------*\
  liggghts-mcg: the CFD side of the in-process DEM-CFD coupling. GPL-2.0-or-later.

  Reads constant/couplingProperties:
      liggghtsScript      in.liggghts;       // the DEM input (relative to the case)
      liggghtsArguments   ("-var" "size" "small"); // optional command-line arguments (strings)
      forceModels         (drag pressureGradient);  // forceModel.H: drag, pressureGradient, buoyancy
      dragProps           { dragModel gidaspow; } // the law of 'drag': gidaspow | diFelice
      voidFractionModel   porousCube;        // centre | divided | porousCube
      momentumCoupling    semiImplicit;      // or explicit
      alphaMin            0.3;               // floor of the void fraction

  Each CFD step: the DEM runs deltaT / dt_DEM steps (an integer, checked) with the fluid
  forces of the last coupling held; then the coupling, in three parts:
    locate        the particles are gathered and located (each walk starts from the
                  particle's previous cell; one rank owns each particle);
    voidFraction  the void fraction from their actual diameters;
    forces        each force model on each particle (drag with volume-based CG scaling,
                  pressure gradient, ...), and the momentum source of the fluid from the
                  coupled ones, all from the current fluid state.
\*---------------------------------------------------------------------------*/
#ifndef mcgParticleCoupling_H
#define mcgParticleCoupling_H

#include "fvCFD.H"
#include "meshSearch.H"
#include "forceModel.H"
#include "voidFractionModel.H"
#include "faceReconstruct.H"
#include "liggghts_bridge.h"

#include <memory>
#include <unordered_map>

namespace Foam
{
namespace mcg
{

class particleCoupling
{
    const fvMesh& mesh_;
    IOdictionary dict_;
    meshSearch search_;
    boundBox localBounds_;          // this rank's part of the mesh (mesh_.bounds(): the whole)
    faceReconstruct reconstruct_;   // fvc::reconstruct, its geometric factor held
    autoPtr<voidFractionModel> voidFraction_;
    PtrList<forceModel> forces_;    // in the order of forceModels
    bool usesSlip_;                 // a model reads the slip velocity (drag)
    bool implicit_;
    bool superficialSlip_;  // slip from the superficial face fluxes (see forces)
    bool trilinear_;        // eps and fluid velocity interpolated to the particle (see forces)
    List<FixedList<label, 6>> nb_;  // trilinear: neighbour cell in -x +x -y +y -z +z (-1: none)
    scalar alphaMin_;
    label nDem_;
    std::unique_ptr<::mcg::cfd::LiggghtsBridge> dem_;
    ::mcg::cfd::ParticleSet P_;
    std::unordered_map<long, label> seed_;
    std::vector<double> force_;
    labelList cell_;                // per gathered particle: its cell on this rank (-1: not here)
    std::vector<int> ownerAll_;     // per gathered particle: the rank that owns it (nproc: none)
    label nOutside_;
    label nClipped_;
    vector particleDrag_;   // total drag on the particles at the last coupling [N]
    vector fluidSource_;    // total momentum source of the fluid at the last coupling [N]
    scalar solidVolume_;    // sum over cells of (1 - eps) V at the last coupling
    scalar particleVolume_; // sum of the located particles' actual volumes
    scalar tDem_, tCfd_, tCouple_;
    scalar tParts_[4];      // of tCouple_: gather, locate, void fraction, forces
    label nCouplings_;

    //- a two-valued keyword of couplingProperties: true for 'first' (the default), false for
    //  'second'; any other value is a fatal error naming the keyword and both choices
    bool choice(const word& key, const word& first, const word& second) const;

    //- trilinear interpolation between cell centres of an axis-aligned hexahedral mesh; a
    //  missing neighbour (boundary, processor boundary) repeats the cell's own value
    template<class Type>
    Type interpolate(const UList<Type>& f, label c, const point& x) const;

    //- the three parts of a coupling (see the top of this file)
    void locate(bool first);
    void voidFraction(volScalarField& alpha);
    void forces
    (
        volScalarField& Ksl, volVectorField& Us, volVectorField& fExpl, const volVectorField& U,
        const surfaceScalarField& alphaPhi, const volScalarField& alpha, const volScalarField& p,
        scalar rho, scalar nu
    );

public:
    explicit particleCoupling(const fvMesh& mesh);
    ~particleCoupling();

    label demStepsPerCfdStep() const { return nDem_; }
    bool implicit() const { return implicit_; }

    //- DEM steps, then the coupling: sets alpha (void fraction), Ksl and Us (implicit part of
    //  the exchange: source -Ksl (U - Us), kinematic) or fExpl (explicit source, kinematic)
    void evolve
    (
        volScalarField& alpha, volScalarField& Ksl, volVectorField& Us, volVectorField& fExpl,
        const volVectorField& U, const surfaceScalarField& alphaPhi, const volScalarField& p,
        scalar rho, scalar nu
    );

    void addCfdTime(scalar t) { tCfd_ += t; }
    void report(bool final) const;
    const vector& particleDrag() const { return particleDrag_; }
    const vector& fluidSource() const { return fluidSource_; }
    scalar solidVolume() const { return solidVolume_; }
    scalar particleVolume() const { return particleVolume_; }
};

} // namespace mcg
} // namespace Foam

#endif
