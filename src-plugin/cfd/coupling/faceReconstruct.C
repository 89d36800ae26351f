/* liggghts-mcg: fvc::reconstruct on a fixed mesh, its geometric factor held. GPL-2.0-or-later. */
#include "faceReconstruct.H"
#include "extrapolatedCalculatedFvPatchField.H"

namespace Foam
{
namespace mcg
{

faceReconstruct::faceReconstruct(const fvMesh& mesh)
:
    mesh_(mesh),
    SfHat_(mesh.Sf()/mesh.magSf()),
    invT_
    (
        // not registered: the solver and the coupling each hold one
        IOobject
        (
            "mcgReconstructFactor", mesh.time().timeName(), mesh,
            IOobject::NO_READ, IOobject::NO_WRITE, false
        ),
        inv(fvc::surfaceSum(SfHat_*mesh.Sf()))
    )
{}


tmp<volVectorField> faceReconstruct::operator()(const surfaceScalarField& ssf) const
{
    if (mesh_.moving() || mesh_.topoChanging())
    {
        FatalErrorInFunction
            << "the held reconstruction factor needs a fixed mesh; this one moves or changes"
            << exit(FatalError);
    }
    tmp<volVectorField> tr
    (
        new volVectorField
        (
            IOobject
            (
                "volIntegrate(" + ssf.name() + ')', ssf.instance(), mesh_,
                IOobject::NO_READ, IOobject::NO_WRITE
            ),
            invT_ & fvc::surfaceSum(SfHat_*ssf),
            extrapolatedCalculatedFvPatchField<vector>::typeName
        )
    );
    tr.ref().correctBoundaryConditions();
    return tr;
}


tmp<volVectorField> faceReconstruct::operator()(const tmp<surfaceScalarField>& tssf) const
{
    tmp<volVectorField> tr(operator()(tssf()));
    tssf.clear();
    return tr;
}

} // namespace mcg
} // namespace Foam
