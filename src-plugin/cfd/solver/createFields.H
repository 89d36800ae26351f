Info<< "Reading field p (kinematic)\n" << endl;
volScalarField p
(
    IOobject("p", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

Info<< "Reading field U\n" << endl;
volVectorField U
(
    IOobject("U", runTime.timeName(), mesh, IOobject::MUST_READ, IOobject::AUTO_WRITE),
    mesh
);

#include "createPhi.H"

label pRefCell = 0;
scalar pRefValue = 0.0;
setRefCell(p, pimple.dict(), pRefCell, pRefValue);
mesh.setFluxRequired(p.name());

#include "readGravitationalAcceleration.H"

singlePhaseTransportModel laminarTransport(U, phi);
const scalar rhoValue
(
    dimensionedScalar("rho", dimDensity, laminarTransport).value()
);
const scalar nuValue(laminarTransport.nu()().primitiveField()[0]);

Info<< "Creating the void fraction field (fluid fraction)\n" << endl;
// without a 0/voidfraction file: 1 on the patches where U is given (inlets: the velocity set
// there is superficial, so the volume flux through them is U A), zero gradient elsewhere
wordList alphaPatchTypes(mesh.boundary().size(), zeroGradientFvPatchScalarField::typeName);
forAll(mesh.boundary(), patchi)
{
    if (U.boundaryField()[patchi].fixesValue() && !isA<wallFvPatch>(mesh.boundary()[patchi]))
    {
        alphaPatchTypes[patchi] = fixedValueFvPatchScalarField::typeName;
    }
}
IOobject alphaIO("voidfraction", runTime.timeName(), mesh, IOobject::READ_IF_PRESENT, IOobject::AUTO_WRITE);
volScalarField alpha
(
    alphaIO.typeHeaderOk<volScalarField>(true)
  ? volScalarField(alphaIO, mesh)
  : volScalarField(alphaIO, mesh, dimensionedScalar("one", dimless, 1.0), alphaPatchTypes)
);
surfaceScalarField alphaf("alphaf", fvc::interpolate(alpha));
surfaceScalarField alphaPhi("alphaPhi", alphaf*phi);

// momentum exchange with the particles (kinematic): semi-implicit -Ksl (U - Us), or explicit fExpl
volScalarField Ksl
(
    IOobject("Ksl", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::AUTO_WRITE),
    mesh,
    dimensionedScalar(dimless/dimTime, Zero),
    zeroGradientFvPatchScalarField::typeName
);
volVectorField Us
(
    IOobject("Us", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::AUTO_WRITE),
    mesh,
    dimensionedVector(dimVelocity, Zero),
    zeroGradientFvPatchVectorField::typeName
);
volVectorField fExpl
(
    IOobject("fExpl", runTime.timeName(), mesh, IOobject::NO_READ, IOobject::NO_WRITE),
    mesh,
    dimensionedVector(dimVelocity/dimTime, Zero),
    zeroGradientFvPatchVectorField::typeName
);

Info<< "Creating the turbulence model\n" << endl;
autoPtr<PhaseIncompressibleTurbulenceModel<singlePhaseTransportModel>> turbulence
(
    PhaseIncompressibleTurbulenceModel<singlePhaseTransportModel>::New
    (
        alpha, U, alphaPhi, phi, laminarTransport
    )
);

// fvc::reconstruct with the mesh's geometric factor built once (coupling/faceReconstruct.H)
const Foam::mcg::faceReconstruct reconstruct(mesh);
