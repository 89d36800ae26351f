{
    volVectorField HbyA(constrainHbyA(rAU*UEqn.H(), U, p));
    surfaceScalarField phiHbyA
    (
        "phiHbyA",
        fvc::flux(HbyA) + alphaf*rAUf*fvc::ddtCorr(U, phi)
    );
    if (p.needReference())
    {
        adjustPhi(phiHbyA, U, p);
    }
    phiHbyA += phiForces;

    // -eps grad p: the flux of eps U carries eps_f^2 rAU_f grad p; a fixedFluxPressure
    // boundary sets the gradient that makes phi = phiHbyA - eps_f rAU_f snGrad(p) |Sf|
    surfaceScalarField Dp("Dp", alphaf*alphaf*rAUf);
    constrainPressure(p, U, phiHbyA, surfaceScalarField(alphaf*rAUf));

    while (pimple.correctNonOrthogonal())
    {
        fvScalarMatrix pEqn
        (
            fvm::laplacian(Dp, p) == fvc::ddt(alpha) + fvc::div(alphaf*phiHbyA)
        );
        pEqn.setReference(pRefCell, pRefValue);
        pEqn.solve(mesh.solver(p.select(pimple.finalInnerIter())));

        if (pimple.finalNonOrthogonalIter())
        {
            phi = phiHbyA - pEqn.flux()/alphaf;
            p.relax();
            U = HbyA + rAU*reconstruct((phiForces - pEqn.flux()/alphaf)/rAUf);
            U.correctBoundaryConditions();
        }
    }
    alphaPhi = alphaf*phi;
}
