// momentum: the fluid-fraction weighted equation; the implicit part of the exchange in the
// matrix, gravity and the explicit part in the face forces (as DPMFoam, balanced with -eps grad p)
fvVectorMatrix UEqn
(
    fvm::ddt(alpha, U) + fvm::div(alphaPhi, U)
  - fvm::Sp(fvc::ddt(alpha) + fvc::div(alphaPhi), U)
  + turbulence->divDevRhoReff(U)
  + fvm::Sp(Ksl, U)
);
UEqn.relax();

volScalarField rAU(1.0/UEqn.A());
surfaceScalarField rAUf("Dp", fvc::interpolate(rAU));

surfaceScalarField phiForces
(
    fvc::flux(rAU*(Ksl*Us + fExpl)) + alphaf*rAUf*(g & mesh.Sf())
);

if (pimple.momentumPredictor())
{
    solve
    (
        UEqn == reconstruct(phiForces/rAUf - alphaf*fvc::snGrad(p)*mesh.magSf())
    );
}
