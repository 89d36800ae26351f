/*---------------------------------------------------------------------------*\
  liggghts-mcg: fvc::reconstruct on a fixed mesh, its geometric factor held.
  GPL-2.0-or-later (as OpenFOAM and LIGGGHTS).

  fvc::reconstruct(ssf) = inv(surfaceSum(SfHat Sf)) & surfaceSum(SfHat ssf), SfHat = Sf/|Sf|,
  builds the first factor (an outer product per face, a sum and an inverse per cell) at every
  call, though it depends on the mesh alone. Here it is built once: a reconstruction is one
  face sum and one product per cell, with the same numbers as fvc::reconstruct's (the same
  operations on the same values). The solver reconstructs three times a CFD step (momentum
  predictor, two pressure correctors) and the coupling once (the superficial velocity); the
  factor was about 8 % of a coarse Wurster run. A mesh that moves or changes is refused.
\*---------------------------------------------------------------------------*/
#ifndef mcgFaceReconstruct_H
#define mcgFaceReconstruct_H

#include "fvCFD.H"

namespace Foam
{
namespace mcg
{

class faceReconstruct
{
    const fvMesh& mesh_;
    surfaceVectorField SfHat_;   // Sf/|Sf|
    volTensorField invT_;        // inv(surfaceSum(SfHat Sf))

public:
    explicit faceReconstruct(const fvMesh& mesh);

    //- as fvc::reconstruct(ssf)
    tmp<volVectorField> operator()(const surfaceScalarField& ssf) const;
    tmp<volVectorField> operator()(const tmp<surfaceScalarField>& tssf) const;
};

} // namespace mcg
} // namespace Foam

#endif
