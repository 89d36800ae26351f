/* liggghts-mcg: the CFD side of the in-process DEM-CFD coupling. GPL-2.0-or-later. */
#include "particleCoupling.H"
#include "voidfraction.h"

#include <mpi.h>

namespace Foam
{
namespace mcg
{

namespace
{
double wallTime() { return MPI_Wtime(); }
}


bool particleCoupling::choice(const word& key, const word& first, const word& second) const
{
    const word value(dict_.getOrDefault<word>(key, first));
    if (value != first && value != second)
    {
        FatalIOErrorInFunction(dict_)
            << key << " '" << value << "' unknown (known: " << first << " " << second << ")"
            << exit(FatalIOError);
    }
    return value == first;
}


particleCoupling::particleCoupling(const fvMesh& mesh)
:
    mesh_(mesh),
    dict_
    (
        IOobject
        (
            "couplingProperties", mesh.time().constant(), mesh,
            IOobject::MUST_READ_IF_MODIFIED, IOobject::NO_WRITE
        )
    ),
    search_(mesh, polyMesh::FACE_PLANES),
    localBounds_(mesh.points(), false),
    reconstruct_(mesh),
    voidFraction_(voidFractionModel::New(dict_, mesh, search_)),
    usesSlip_(false),
    implicit_(true),
    superficialSlip_(true),
    trilinear_(false),
    alphaMin_(dict_.getOrDefault<scalar>("alphaMin", 0.3)),
    nDem_(0),
    nOutside_(0),
    nClipped_(0),
    particleDrag_(Zero),
    fluidSource_(Zero),
    solidVolume_(0),
    particleVolume_(0),
    tDem_(0), tCfd_(0), tCouple_(0),
    tParts_{0, 0, 0, 0},
    nCouplings_(0)
{
    const wordList forces(dict_.get<wordList>("forceModels"));
    forces_.setSize(forces.size());
    forAll(forces, k)
    {
        for (label j = 0; j < k; ++j)
        {
            if (forces[j] == forces[k])
            {
                FatalIOErrorInFunction(dict_)
                    << "force model '" << forces[k] << "' is listed twice in forceModels"
                    << exit(FatalIOError);
            }
        }
        forces_.set(k, forceModel::New(forces[k], dict_, mesh));
        usesSlip_ = usesSlip_ || forces_[k].usesSlip();
    }
    implicit_ = choice("momentumCoupling", "semiImplicit", "explicit");
    superficialSlip_ = choice("slipVelocity", "superficial", "cell");
    trilinear_ = !choice("interpolation", "cell", "trilinear");
    if (trilinear_)
    {
        // neighbours by direction; the mesh must be made of axis-aligned hexahedra
        forAll(mesh_.cells(), celli)
        {
            boundBox bb;
            if (!axisAlignedHex(mesh_, celli, bb))
            {
                FatalIOErrorInFunction(dict_)
                    << "interpolation trilinear needs an axis-aligned hexahedral mesh; cell "
                    << celli << " at " << mesh_.C()[celli] << " is not one (use 'cell')"
                    << exit(FatalIOError);
            }
        }
        nb_ = axisNeighbours(mesh_);
    }
    if (alphaMin_ <= 0 || alphaMin_ >= 1)
    {
        FatalIOErrorInFunction(dict_)
            << "alphaMin must lie in (0, 1), got " << alphaMin_ << exit(FatalIOError);
    }

    const fileName script(dict_.get<fileName>("liggghtsScript"));
    const fileName casePath(mesh.time().rootPath()/mesh.time().globalCaseName()/script);
    if (!isFile(casePath))
    {
        FatalIOErrorInFunction(dict_)
            << "liggghtsScript " << casePath << " not found" << exit(FatalIOError);
    }
    std::vector<std::string> args;
    const List<string> extra(dict_.getOrDefault<List<string>>("liggghtsArguments", List<string>()));
    forAll(extra, k) args.push_back(extra[k]);
    bool haveLog = false;
    for (const std::string& a : args) haveLog = haveLog || a == "-log";
    if (!haveLog)
    {
        args.push_back("-log");
        args.push_back(mesh.time().rootPath()/mesh.time().globalCaseName()/"log.liggghts");
    }
    Info<< "mcg coupling: starting LIGGGHTS with " << casePath << endl;
    const double t0 = wallTime();
    dem_.reset(new ::mcg::cfd::LiggghtsBridge(MPI_COMM_WORLD, casePath, args));
    tDem_ += wallTime() - t0;

    // the CFD step must be a whole number of DEM steps
    const scalar dtDem = dem_->timestep();
    const scalar ratio = mesh.time().deltaTValue()/dtDem;
    nDem_ = label(std::round(ratio));
    if (nDem_ < 1 || mag(ratio - nDem_) > 1e-6*ratio)
    {
        FatalErrorInFunction
            << "the CFD time step " << mesh.time().deltaTValue()
            << " (controlDict deltaT) is not a multiple of the DEM time step " << dtDem
            << " (ratio " << ratio << ")" << exit(FatalError);
    }
    Info<< "mcg coupling: " << nDem_ << " DEM steps of " << dtDem << " s per CFD step; "
        << dem_->natoms() << " particles" << endl;
}


particleCoupling::~particleCoupling()
{
    dem_.reset();
}


template<class Type>
Type particleCoupling::interpolate(const UList<Type>& f, label c, const point& x) const
{
    const vectorField& C = mesh_.C();
    int side[3];
    scalar t[3];
    for (direction d = 0; d < 3; ++d)
    {
        side[d] = x[d] >= C[c][d] ? 1 : 0;
        const label q = nb_[c][2*d + side[d]];
        t[d] = q < 0 ? 0 : min(scalar(1), mag(x[d] - C[c][d])/max(mag(C[q][d] - C[c][d]), VSMALL));
    }
    auto step = [&](label q, direction d) { const label r = nb_[q][2*d + side[d]]; return r < 0 ? q : r; };
    Type sum(Zero);
    for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
    for (int e = 0; e < 2; ++e)
    {
        label q = c;
        if (a) q = step(q, 0);
        if (b) q = step(q, 1);
        if (e) q = step(q, 2);
        const scalar w = (a ? t[0] : 1 - t[0])*(b ? t[1] : 1 - t[1])*(e ? t[2] : 1 - t[2]);
        sum += w*f[q];
    }
    return sum;
}


void particleCoupling::evolve
(
    volScalarField& alpha, volScalarField& Ksl, volVectorField& Us, volVectorField& fExpl,
    const volVectorField& U, const surfaceScalarField& alphaPhi, const volScalarField& p,
    scalar rho, scalar nu
)
{
    const bool first = nCouplings_ == 0;
    if (!first)
    {
        const double t0 = wallTime();
        dem_->run(nDem_);
        // the ranks' DEM parts end at different times: the wait is the DEM's, not the coupling's
        if (Pstream::parRun()) MPI_Barrier(MPI_COMM_WORLD);
        tDem_ += wallTime() - t0;
    }
    const double t0 = wallTime();
    ++nCouplings_;

    dem_->gather(P_);
    const double t1 = wallTime();
    locate(first);
    const double t2 = wallTime();
    voidFraction(alpha);
    const double t3 = wallTime();
    forces(Ksl, Us, fExpl, U, alphaPhi, alpha, p, rho, nu);
    const double t4 = wallTime();
    tParts_[0] += t1 - t0;
    tParts_[1] += t2 - t1;
    tParts_[2] += t3 - t2;
    tParts_[3] += t4 - t3;
    tCouple_ += t4 - t0;
}


void particleCoupling::locate(bool first)
{
    const label n = P_.size();
    const int nproc = Pstream::nProcs(), me = Pstream::myProcNo();

    // only the particles within this rank's part of the mesh are looked up here; each walk
    // starts from the particle's previous cell on this rank, and a walk that stops short (at a
    // baffle such as the Wurster tube, a concave boundary, or with no previous cell here) is
    // followed by a tree search
    cell_.setSize(n);
    cell_ = -1;
    std::vector<int> owner(n, nproc);
    ownerAll_.assign(n, nproc);
    for (label k = 0; k < n; ++k)
    {
        const point x(P_.x[3*k], P_.x[3*k + 1], P_.x[3*k + 2]);
        if (!localBounds_.contains(x)) continue;
        auto it = seed_.find(P_.tag[k]);
        const label seed = it == seed_.end() ? -1 : it->second;
        label c = -1;
        if (seed >= 0 && seed < mesh_.nCells()) c = search_.findCell(x, seed, true);
        if (c < 0) c = search_.findCell(x, -1, true);
        if (c >= 0)
        {
            cell_[k] = c;
            owner[k] = me;
            seed_[P_.tag[k]] = c;
        }
    }
    MPI_Allreduce(owner.data(), ownerAll_.data(), n, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
    label outside = 0;
    label firstOut = -1;
    for (label k = 0; k < n; ++k)
    {
        if (ownerAll_[k] == nproc)
        {
            if (firstOut < 0) firstOut = k;
            ++outside;
        }
        if (ownerAll_[k] != me) cell_[k] = -1;   // one rank owns a particle on a processor face
    }
    if (first && outside > 0)
    {
        FatalErrorInFunction
            << outside << " of " << n << " particles lie outside the CFD mesh at the start"
            << " (first: tag " << P_.tag[firstOut] << " at (" << P_.x[3*firstOut] << " "
            << P_.x[3*firstOut + 1] << " " << P_.x[3*firstOut + 2] << ")): the DEM and CFD"
            << " domains must agree" << exit(FatalError);
    }
    if (outside != nOutside_)
    {
        Info<< "mcg coupling: " << outside << " particle(s) outside the CFD mesh: no fluid"
            << " force on them and no share in the void fraction" << endl;
        nOutside_ = outside;
    }
}


void particleCoupling::voidFraction(volScalarField& alpha)
{
    const label n = P_.size();
    const int nproc = Pstream::nProcs(), me = Pstream::myProcNo();

    // from the actual diameters
    scalarField Vs(mesh_.nCells(), 0.0);
    DynamicList<label> cs;
    DynamicList<scalar> vs;
    scalar pv = 0;
    for (label k = 0; k < n; ++k)
    {
        if (ownerAll_[k] == nproc) continue;
        if (ownerAll_[k] == me) pv += ::mcg::voidfraction::sphere_volume(P_.d[k]);
        cs.clear();
        vs.clear();
        const point x(P_.x[3*k], P_.x[3*k + 1], P_.x[3*k + 2]);
        voidFraction_->share(x, P_.d[k], cell_[k], cs, vs);
        forAll(cs, q) Vs[cs[q]] += vs[q];
    }
    const scalarField& V = mesh_.V();
    label clipped = 0;
    scalar sv = 0;
    forAll(Vs, c)
    {
        sv += Vs[c];
        scalar a = 1.0 - Vs[c]/V[c];
        if (a < alphaMin_)
        {
            a = alphaMin_;
            ++clipped;
        }
        alpha[c] = a;
    }
    alpha.correctBoundaryConditions();
    reduce(clipped, sumOp<label>());
    solidVolume_ = returnReduce(sv, sumOp<scalar>());
    particleVolume_ = returnReduce(pv, sumOp<scalar>());
    if (clipped != nClipped_)
    {
        Info<< "mcg coupling: void fraction clipped to alphaMin " << alphaMin_ << " in "
            << clipped << " cell(s)" << endl;
        nClipped_ = clipped;
    }
}


void particleCoupling::forces
(
    volScalarField& Ksl, volVectorField& Us, volVectorField& fExpl, const volVectorField& U,
    const surfaceScalarField& alphaPhi, const volScalarField& alpha, const volScalarField& p,
    scalar rho, scalar nu
)
{
    const label n = P_.size();
    const scalarField& V = mesh_.V();
    const fluidState fluid{U, alpha, p, rho, nu};
    forAll(forces_, m) forces_[m].prepare(fluid);

    // the fluid velocity the drag sees. 'cell': the solver's cell value, reconstructed from the
    // interstitial face fluxes alphaPhi/alpha_f; where the void fraction jumps between the two
    // faces of a cell (a bed on the inlet, the bed surface) that value is biased (a bed cell of
    // eps 0.45 on an inlet face of eps 1 gets 2/3 of its interstitial velocity). 'superficial':
    // the superficial velocity reconstructed from alphaPhi (continuous across such jumps)
    // divided by the cell's eps. The fluid's implicit source is shifted by the same difference,
    // so that in a steady state it is exactly minus the drag on the particles.
    tmp<volVectorField> tUf;
    if (superficialSlip_ && usesSlip_) tUf = reconstruct_(alphaPhi)/alpha;
    const volVectorField& Uf = tUf.valid() ? tUf() : U;
    force_.assign(3*size_t(n), 0.0);
    Ksl.primitiveFieldRef() = 0;
    Us.primitiveFieldRef() = Zero;
    fExpl.primitiveFieldRef() = Zero;
    vector sumCoupled(Zero);
    particleSample s;
    s.rho = rho;
    s.mu = rho*nu;
    for (label k = 0; k < n; ++k)
    {
        const label c = cell_[k];
        if (c < 0) continue;
        s.cell = c;
        s.x = point(P_.x[3*k], P_.x[3*k + 1], P_.x[3*k + 2]);
        s.v = vector(P_.v[3*k], P_.v[3*k + 1], P_.v[3*k + 2]);
        s.d = P_.d[k];
        s.dp = P_.dp[k];
        s.l = P_.l[k];
        s.vol = P_.vol[k];
        // 'trilinear': eps and the fluid velocity at the particle's position, between the cell
        // centres (the bed surface: a particle low in a half-filled cell sees the denser cell
        // below it)
        vector Up(Zero);
        if (usesSlip_)
        {
            Up = trilinear_ ? interpolate(Uf.primitiveField(), c, s.x) : Uf[c];
            s.eps = trilinear_ ? max(alphaMin_, min(scalar(1), interpolate(alpha.primitiveField(), c, s.x))) : alpha[c];
            s.slip = Up - s.v;
        }
        else
        {
            s.eps = alpha[c];
            s.slip = Zero;
        }
        vector F(Zero);
        forAll(forces_, m)
        {
            scalar K = 0;
            const vector Fm(forces_[m].force(s, K));
            F += Fm;
            if (!forces_[m].coupled()) continue;
            sumCoupled += Fm;
            if (implicit_ && K > 0)
            {
                Ksl[c] += K/(rho*V[c]);
                // the shift U - Up makes the fluid's implicit source, -Ksl (U - Us), equal to
                // minus this force in a steady state
                Us[c] += K*(s.v + U[c] - Up)/(rho*V[c]);
            }
            else
            {
                fExpl[c] -= Fm/(rho*V[c]);
            }
        }
        for (int d = 0; d < 3; ++d) force_[3*k + d] = F[d];
    }
    forAll(Ksl, c)
    {
        if (Ksl[c] > 0) Us[c] /= Ksl[c];
    }
    Ksl.correctBoundaryConditions();
    Us.correctBoundaryConditions();
    fExpl.correctBoundaryConditions();
    MPI_Allreduce(MPI_IN_PLACE, force_.data(), 3*n, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
    dem_->set_forces(force_);

    particleDrag_ = returnReduce(sumCoupled, sumOp<vector>());
    vector src(Zero);
    forAll(V, c)
    {
        src += implicit_ ? vector(-Ksl[c]*(U[c] - Us[c])*rho*V[c]) : vector(fExpl[c]*rho*V[c]);
    }
    fluidSource_ = returnReduce(src, sumOp<vector>());
}


void particleCoupling::report(bool final) const
{
    const scalar total = tDem_ + tCfd_ + tCouple_;
    if (total <= 0) return;
    Info<< "mcg coupling" << (final ? " (run)" : "") << ": time shares DEM "
        << 100*tDem_/total << "%, CFD " << 100*tCfd_/total << "%, coupling "
        << 100*tCouple_/total << "% of " << total << " s; " << nCouplings_
        << " couplings; particle drag " << particleDrag_ << " N, fluid source "
        << fluidSource_ << " N; solid volume " << solidVolume_ << " of "
        << particleVolume_ << " m^3" << endl;
    if (final)
    {
        Info<< "mcg coupling (run): the coupling's parts (first rank): gather " << tParts_[0]
            << " s, locate " << tParts_[1] << " s, void fraction " << tParts_[2]
            << " s, forces " << tParts_[3] << " s" << endl;
    }
}

} // namespace mcg
} // namespace Foam
