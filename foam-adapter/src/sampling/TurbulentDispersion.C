/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "TurbulentDispersion.H"
#include "DictionaryReading.H"
#include "fvcGrad.H"
#include "IFstream.H"
#include "OSspecific.H"
#include "zeroGradientFvPatchFields.H"
#include "mathematicalConstants.H"

#include <cstdint>

// * * * * * * * * * * * * * * * Static Data * * * * * * * * * * * * * * * * //

const Foam::Enum<Foam::fiberFoam::TurbulentDispersion::Model>
Foam::fiberFoam::TurbulentDispersion::modelNames
({
    {Model::none, "none"},
    {Model::stochastic, "stochastic"},
    {Model::gradient, "gradient"},
});


namespace
{

//- OpenFOAM's constant of the eddy crossing time
const Foam::scalar cps = 0.16432;

//- Cmu of k-omega: epsilon = Cmu k omega
const Foam::scalar betaStar = 0.09;

//- SplitMix64's finaliser: a well-mixed 64-bit word from any other
std::uint64_t mix(std::uint64_t z)
{
    z += 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30))*0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27))*0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fiberFoam::TurbulentDispersion::TurbulentDispersion
(
    const fvMesh& mesh,
    const dictionary& dict
)
:
    mesh_(mesh),
    model_
    (
        getKeywordOr
        (
            dict, "dispersion", modelNames, Model::none,
            "none, stochastic (OpenFOAM's StochasticDispersionRAS) or gradient"
            " (GradientDispersionRAS)"
        )
    ),
    seed_(getLabelOr(dict, "dispersionSeed", 1, 0, labelMax)),
    images_(mesh),
    cells_(mesh),
    startTime_(mesh.time().timeName()),
    kRead_(),
    epsilonRead_(),
    omegaRead_(),
    checked_(false),
    age_(),
    uTurb_(),
    draws_()
{
    if (active())
    {
        Info<< "    dispersion " << modelNames[model_] << " (seed " << seed_
            << "): the discrete random walk from k and epsilon, the same"
            << " fluctuation on every segment of a fibre" << nl;
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

const Foam::volScalarField* Foam::fiberFoam::TurbulentDispersion::field
(
    const word& name,
    std::unique_ptr<volScalarField>& read
)
{
    if (mesh_.foundObject<volScalarField>(name))
    {
        return &mesh_.lookupObject<volScalarField>(name);
    }
    if (!read)
    {
        // Only the cell values: the file's boundary conditions may be wall
        // functions of a turbulence library this run has not loaded
        const IOobject io
        (
            name, startTime_, mesh_, IOobject::NO_READ, IOobject::NO_WRITE, false
        );
        if (isFile(io.objectPath()))
        {
            IFstream is(io.objectPath());
            const dictionary d(is);
            read.reset
            (
                new volScalarField
                (
                    io,
                    mesh_,
                    dimensionedScalar
                    (
                        name, dimensionSet(d.lookup("dimensions")), scalar(0)
                    ),
                    zeroGradientFvPatchScalarField::typeName
                )
            );
            read->primitiveFieldRef() =
                scalarField("internalField", d, mesh_.nCells());
            read->correctBoundaryConditions();
        }
    }
    return read.get();
}


Foam::scalar Foam::fiberFoam::TurbulentDispersion::uniform
(
    const label fiber,
    const label draw,
    const label k
) const
{
    std::uint64_t z = mix(std::uint64_t(seed_));
    z = mix(z ^ std::uint64_t(fiber));
    z = mix(z ^ std::uint64_t(draw));
    z = mix(z ^ std::uint64_t(k));
    // The top 53 bits: a double in [0, 1)
    return scalar(z >> 11)*(1.0/9007199254740992.0);
}


void Foam::fiberFoam::TurbulentDispersion::resize(const label nFibers)
{
    if (age_.size() < nFibers)
    {
        const label old = age_.size();
        age_.setSize(nFibers);
        uTurb_.setSize(nFibers);
        draws_.setSize(nFibers);
        for (label i = old; i < nFibers; ++i)
        {
            // Expired: the first step draws an eddy
            age_[i] = GREAT;
            uTurb_[i] = Zero;
            draws_[i] = 0;
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fiberFoam::TurbulentDispersion::update
(
    const scalar dt,
    const label nFibers,
    const UList<FiberSample>& fibres,
    List<vector>& fluctuation
)
{
    fluctuation.setSize(fibres.size());
    fluctuation = Zero;
    if (!active())
    {
        return;
    }
    resize(nFibers);

    const volScalarField* k = field("k", kRead_);
    const volScalarField* epsilon = field("epsilon", epsilonRead_);
    const volScalarField* omega = epsilon ? nullptr : field("omega", omegaRead_);
    if (!checked_)
    {
        checked_ = true;
        if (!k || (!epsilon && !omega))
        {
            FatalErrorInFunction
                << "dispersion " << modelNames[model_] << " needs the fields k"
                << " and epsilon (or omega) of a RAS model: "
                << (k ? "" : "k ") << (epsilon || omega ? "" : "epsilon/omega ")
                << "neither registered by the solver's turbulence model nor"
                << " in the start time folder " << startTime_
                << ". Run a RAS model (constant/turbulenceProperties), or use"
                << " dispersion none" << exit(FatalError);
        }
    }
    tmp<volVectorField> tgradk;
    if (model_ == Model::gradient)
    {
        tgradk = fvc::grad(*k);
    }
    const bool twoD = mesh_.nSolutionD() == 2;
    const Vector<label>& solved = mesh_.solutionD();

    // This processor's fibres: new state; the others' entries zero, so that
    // a sum over the processors gives every fibre's once
    scalarList age(nFibers, scalar(0));
    List<vector> uTurb(nFibers, Zero);
    labelList draws(nFibers, label(0));
    labelList mine(nFibers, label(0));
    forAll(fibres, i)
    {
        const FiberSample& f = fibres[i];
        const label fi = f.fiber;
        scalar a = age_[fi];
        vector u = uTurb_[fi];
        label n = draws_[fi];
        const label celli =
            f.cell >= 0 ? f.cell : cells_.findCell(images_.image(f.centre));
        if (celli >= 0)
        {
            const scalar kc = max(k->primitiveField()[celli], 0);
            const scalar eps =
                (epsilon
                    ? epsilon->primitiveField()[celli]
                    : betaStar*kc*omega->primitiveField()[celli])
              + ROOTVSMALL;
            const scalar urel = mag(f.velocity - f.flow - u);
            const scalar life =
                min(kc/eps, cps*pow(kc, 1.5)/eps/(urel + SMALL));
            if (dt < life)
            {
                a += dt;
                if (a > life)
                {
                    a = 0;
                    const scalar sigma = sqrt(2*kc/3);
                    // Box-Muller: a standard normal from two uniforms
                    const scalar g =
                        sqrt(-2*log(1 - uniform(fi, n, 0)))
                       *cos(constant::mathematical::twoPi*uniform(fi, n, 1));
                    vector dir;
                    scalar fac = mag(g);
                    if (model_ == Model::stochastic)
                    {
                        const scalar theta =
                            constant::mathematical::twoPi*uniform(fi, n, 2);
                        const scalar z = 2*uniform(fi, n, 3) - 1;
                        const scalar r = sqrt(max(1 - z*z, 0));
                        dir = vector(r*cos(theta), r*sin(theta), z);
                    }
                    else
                    {
                        const vector& gk = tgradk().primitiveField()[celli];
                        // A gradient below round-off of k over the cell
                        // (a uniform k's is ~1e-16 k/dx, not zero) has no
                        // direction: none is picked from it
                        const scalar dx = cbrt(mesh_.V()[celli]);
                        dir =
                            mag(gk) > 1e-9*kc/dx
                          ? vector(-gk/mag(gk))
                          : vector(Zero);
                        if (twoD)
                        {
                            fac = g;
                        }
                    }
                    u = sigma*fac*dir;
                    // On a two-dimensional mesh the component across the
                    // layer is dropped (each in-plane component keeps the
                    // statistics it has in three dimensions): it would take
                    // the fibre out of the one cell layer
                    for (direction d = 0; d < vector::nComponents; ++d)
                    {
                        if (solved[d] < 0)
                        {
                            u[d] = 0;
                        }
                    }
                    ++n;
                }
            }
            else
            {
                a = GREAT;
                u = Zero;
            }
        }
        fluctuation[i] = u;
        age[fi] = a;
        uTurb[fi] = u;
        draws[fi] = n;
        mine[fi] = 1;
    }
    if (Pstream::parRun())
    {
        Pstream::listCombineGather(age, plusEqOp<scalar>());
        Pstream::listCombineScatter(age);
        Pstream::listCombineGather(uTurb, plusEqOp<vector>());
        Pstream::listCombineScatter(uTurb);
        Pstream::listCombineGather(draws, plusEqOp<label>());
        Pstream::listCombineScatter(draws);
        Pstream::listCombineGather(mine, plusEqOp<label>());
        Pstream::listCombineScatter(mine);
    }
    // Fibres stepped nowhere (removed) keep their last state
    forAll(mine, fi)
    {
        if (mine[fi] > 0)
        {
            age_[fi] = age[fi];
            uTurb_[fi] = uTurb[fi];
            draws_[fi] = draws[fi];
        }
    }
}


Foam::scalarList Foam::fiberFoam::TurbulentDispersion::state() const
{
    scalarList s(5*age_.size());
    forAll(age_, fi)
    {
        s[5*fi] = age_[fi];
        s[5*fi + 1] = uTurb_[fi].x();
        s[5*fi + 2] = uTurb_[fi].y();
        s[5*fi + 3] = uTurb_[fi].z();
        s[5*fi + 4] = draws_[fi];
    }
    return s;
}


void Foam::fiberFoam::TurbulentDispersion::restore(const scalarList& state)
{
    const label n = state.size()/5;
    resize(n);
    for (label fi = 0; fi < n; ++fi)
    {
        age_[fi] = state[5*fi];
        uTurb_[fi] = vector(state[5*fi + 1], state[5*fi + 2], state[5*fi + 3]);
        draws_[fi] = label(state[5*fi + 4]);
    }
}


// ************************************************************************* //
