/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "FiberInjection.H"
#include "FiberFit.H"
#include "DictionaryReading.H"
#include "FiberSchema.H"
#include "CoreCloud.H"
#include "PeriodicImages.H"
#include "FiberOwnership.H"
#include "token.H"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

// * * * * * * * * * * * * * * * Local helpers * * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

//- Draws of one fibre that may not fit before it is a FatalIOError
const label maxRedraws = 1000;

//- Points drawn in a cell zone's bounding box outside the zone before it is
//  a FatalIOError (a zone filling less than about 1e-4 of its box)
const label maxZoneDraws = 100000;

//- Most fibres one injector may inject
const label maxInjectorFibers = 10000000;

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Injector  * * * * * * * * * * * * * * * * //

Foam::label Foam::fiberFoam::FiberInjection::Injector::dueBy
(
    const scalar t
) const
{
    scalar expected = 0;
    if (byRate)
    {
        expected = rate*std::min(std::max(t - start, scalar(0)), duration);
    }
    else
    {
        expected =
            number*std::min(std::max((t - start)/duration, scalar(0)), scalar(1));
    }
    // A time summed from steps may fall a rounding short of the exact
    // multiple of the fibres' interval: a relative 1e-9 covers it
    return label(std::floor(expected + 1e-9*std::max(scalar(1), expected)));
}


Foam::fiberFoam::FiberInjection::InjectedFile::InjectedFile
(
    const objectRegistry& obr,
    const word& prefix
)
:
    functionObjects::writeFile(obr, prefix, "injected", true)
{}


// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * * //

bool Foam::fiberFoam::FiberInjection::configured(const dictionary& dict)
{
    return dict.found("injection", keyType::LITERAL);
}


Foam::fiberFoam::FiberInjection::FiberInjection
(
    const fvMesh& mesh,
    const word& name,
    const dictionary& dict,
    FiberDictionary& config
)
:
    mesh_(mesh),
    name_(name),
    config_(config),
    dict_
    (
        dict.isDict("injection") ? dict.subDict("injection") : dictionary::null
    ),
    injectors_(),
    twoDimensional_(mesh.nSolutionD() < vector::nComponents),
    cells_(mesh),
    escaped_(),
    removed_(0),
    injectedGone_(),
    files_(mesh, name),
    injectedFile_()
{
    if (!dict.isDict("injection"))
    {
        badEntry
        (
            dict, "injection", "(not a dictionary)",
            "a dictionary of named injectors, e.g. injection { inlet { type"
            " patch; patch inlet; rate 100; duration 1; } }"
        );
    }
    const dictionary& props =
        dict.found("fiberProperties", keyType::LITERAL)
      ? dict.subDict("fiberProperties")
      : dictionary::null;
    for (const entry& e : dict_)
    {
        if (!e.isDict())
        {
            badEntry
            (
                dict_, e.keyword(), "(not a dictionary)",
                "each entry of 'injection' is an injector: a dictionary with"
                " type, its patch, box or cellZone, rate or number, and"
                " duration"
            );
        }
        readInjector(e.keyword(), e.dict(), props);
    }
    if (injectors_.empty())
    {
        FatalIOErrorInFunction(dict_)
            << "'injection' in " << dict.name() << " holds no injector" << nl
            << "    Give one, e.g. inlet { type patch; patch inlet; rate 100;"
            << " duration 1; }, or remove 'injection'" << nl
            << exit(FatalIOError);
    }
}


Foam::fiberFoam::FiberInjection::~FiberInjection()
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::fiberFoam::FiberInjection::readInjector
(
    const word& name,
    const dictionary& d,
    const dictionary& props
)
{
    const string what = "injector '" + name + "' of 'injection'";
    checkKnownEntries(d, injectorEntries, what);

    std::unique_ptr<Injector> inj(new Injector());
    inj->name = name;
    inj->index = label(injectors_.size());
    inj->site.reset(new InjectionSite(mesh_, d));

    // How many: a rate, or a number over the duration
    const bool hasRate = d.found("rate", keyType::LITERAL);
    const bool hasNumber = d.found("number", keyType::LITERAL);
    if (hasRate == hasNumber)
    {
        FatalIOErrorInFunction(d)
            << "The " << what.c_str() << " needs one of 'rate' (fibres per"
            << " second) and 'number' (fibres in all over the duration), "
            << (hasRate ? "not both" : "it has neither") << nl
            << exit(FatalIOError);
    }
    inj->byRate = hasRate;
    inj->rate = hasRate ? getScalar(d, "rate", 0, false) : 0;
    inj->number = 0;
    if (hasNumber)
    {
        inj->number = d.get<label>("number", keyType::LITERAL);
        if (inj->number < 1 || inj->number > maxInjectorFibers)
        {
            badEntry
            (
                d, "number", show(inj->number),
                "an integer from 1 to " + show(maxInjectorFibers)
            );
        }
    }
    inj->start =
        d.found("start", keyType::LITERAL) ? getScalar(d, "start", 0, true) : 0;
    inj->duration = getScalar(d, "duration", 0, false);
    if (inj->byRate && inj->rate*inj->duration > scalar(maxInjectorFibers))
    {
        FatalIOErrorInFunction(d)
            << "The " << what.c_str() << " would inject rate x duration = "
            << inj->rate*inj->duration << " fibres: at most "
            << maxInjectorFibers << " per injector" << nl
            << exit(FatalIOError);
    }

    // Directions
    inj->direction = DirectionKind::random;
    inj->fixedDirection = Zero;
    if (d.found("direction", keyType::LITERAL))
    {
        ITstream& is = d.lookup("direction", keyType::LITERAL);
        token t(is);
        is.rewind();
        if (t.isWord())
        {
            if (t.wordToken() == "random")
            {
                inj->direction = DirectionKind::random;
            }
            else if (t.wordToken() == "flow")
            {
                inj->direction = DirectionKind::flow;
            }
            else
            {
                badEntry
                (
                    d, "direction", t.wordToken(),
                    "random (uniform on the sphere), flow (along the velocity"
                    " where the fibre is injected) or a vector, e.g. (1 0 0)"
                );
            }
        }
        else
        {
            inj->direction = DirectionKind::fixed;
            inj->fixedDirection = getDirection(d, "direction");
        }
    }
    inj->seed = uint64_t(int64_t(d.getOrDefault<label>("seed", 1)));

    // The fibres: the injector's own fiberProperties over the shared ones
    dictionary own
    (
        d.found("fiberProperties", keyType::LITERAL)
      ? d.subDict("fiberProperties")
      : dictionary::null
    );
    checkKnownEntries
    (
        own, fiberPropertyEntries, "fiberProperties of the " + what
    );
    inj->length = SizeDistribution(d, "lengthDistribution", 0, false);
    inj->youngsModulus =
        SizeDistribution(d, "youngsModulusDistribution", 0, true);
    if
    (
        inj->length.given()
     && !own.found("length", keyType::LITERAL)
     && !props.found("length", keyType::LITERAL)
    )
    {
        // Drawn: no 'length' needed
        own.add("length", inj->length.smallest());
    }
    inj->base = config_.readFiberParams(own, props);

    // The smallest fibre the distributions give must be one the core
    // builds (the aspect ratio of its segments)
    {
        fiberfoam_fiber_params p = inj->base;
        if (inj->length.given())
        {
            p.length = inj->length.smallest();
        }
        if (inj->youngsModulus.given())
        {
            p.youngs_modulus = inj->youngsModulus.smallest();
        }
        CoreCloud scratch(config_.cloudParams(), d);
        const std::string check =
            "the shortest fibre of injector " + name + " (length "
          + std::to_string(p.length) + " m)";
        scratch.addFiber(p, check.c_str(), &d);
    }

    const label most = inj->dueBy(inj->start + inj->duration);
    Info<< "    injection " << name << ": " << inj->site->describe().c_str()
        << ", ";
    if (inj->byRate)
    {
        Info<< inj->rate << " fibres/s";
    }
    else
    {
        Info<< inj->number << " fibres";
    }
    Info<< " from " << inj->start << " s for " << inj->duration << " s ("
        << most << " in all), directions ";
    switch (inj->direction)
    {
        case DirectionKind::random: Info<< "random"; break;
        case DirectionKind::flow: Info<< "along the flow"; break;
        case DirectionKind::fixed: Info<< inj->fixedDirection; break;
    }
    Info<< ", seed " << label(int64_t(inj->seed));
    if (inj->length.given())
    {
        Info<< ", length " << inj->length.describe().c_str();
    }
    if (inj->youngsModulus.given())
    {
        Info<< ", Young's modulus " << inj->youngsModulus.describe().c_str();
    }
    Info<< nl;
    injectors_.push_back(std::move(inj));
}


Foam::word Foam::fiberFoam::FiberInjection::fiberName
(
    const word& injector,
    const label k
)
{
    return injector + "_" + Foam::name(k);
}


Foam::label Foam::fiberFoam::FiberInjection::injectedInAll() const
{
    label n = 0;
    for (const auto& inj : injectors_)
    {
        n += inj->injected;
    }
    return n;
}


void Foam::fiberFoam::FiberInjection::draw
(
    Injector& inj,
    const label count,
    const PeriodicImages& images,
    const volVectorField& U,
    std::vector<fiberfoam_fiber_params>& params,
    List<point>& drawnPoints
)
{
    const InjectionSite& site = *inj.site;
    const bool patch = site.type() == InjectionSite::Type::patch;
    const bool zone = site.type() == InjectionSite::Type::cellZone;
    const bool flow = inj.direction == DirectionKind::flow;
    const List<vector> faceU =
        (patch && flow) ? site.faceVelocities(U) : List<vector>();
    const Vector<label>& solved = mesh_.solutionD();

    const label first = label(params.size());
    params.resize(size_t(first + count), inj.base);
    drawnPoints.setSize(first + count);

    std::vector<InjectionStream> positions;
    std::vector<InjectionStream> properties;
    positions.reserve(size_t(count));
    properties.reserve(size_t(count));
    for (label j = 0; j < count; ++j)
    {
        const uint64_t k = uint64_t(inj.injected + j);
        positions.emplace_back
        (
            inj.seed, uint64_t(inj.index), k, InjectionStream::positions
        );
        properties.emplace_back
        (
            inj.seed, uint64_t(inj.index), k, InjectionStream::properties
        );
    }
    labelList misfits(count, 0);
    labelList outside(count, 0);

    labelList pending(identity(count));
    while (!pending.empty())
    {
        const label n = pending.size();
        List<InjectionSite::Point> drawn(n);
        List<point> points(n);
        std::vector<fiberfoam_fiber_params> candidates(size_t(n), inj.base);
        List<vector> randomDirection(n);
        forAll(pending, m)
        {
            const label j = pending[m];
            drawn[m] = site.draw(positions[size_t(j)]);
            points[m] = drawn[m].p;
            InjectionStream& s = properties[size_t(j)];
            fiberfoam_fiber_params& c = candidates[size_t(m)];
            if (inj.length.given())
            {
                c.length = inj.length.draw(s);
            }
            if (inj.youngsModulus.given())
            {
                c.youngs_modulus = inj.youngsModulus.draw(s);
            }
            // Always drawn (the fallback of flow where U is zero): the
            // streams advance alike whatever the direction
            vector dir(Zero);
            while (!(mag(dir) > 1e-6))
            {
                dir = vector(s.normal(), s.normal(), s.normal());
                if (twoDimensional_)
                {
                    for (direction d = 0; d < vector::nComponents; ++d)
                    {
                        if (solved[d] < 0)
                        {
                            dir[d] = 0;
                        }
                    }
                }
            }
            randomDirection[m] = dir;
        }

        // Box and cellZone: the velocity at the point, and whether it is in
        // the zone
        PointProbe probe;
        if (zone || (flow && !patch))
        {
            probe = probePoints
            (
                cells_, images, points, flow ? &U : nullptr,
                [&](const label celli) { return site.inZone(celli); }
            );
        }

        DynamicList<label> tried;
        std::vector<fiberfoam_fiber_params> tryParams;
        forAll(pending, m)
        {
            const label j = pending[m];
            if (zone && !probe.inZone[m])
            {
                if (++outside[j] > maxZoneDraws)
                {
                    FatalIOErrorInFunction(dict_)
                        << "Injector " << inj.name << ": " << maxZoneDraws
                        << " points drawn in the bounding box of "
                        << site.describe().c_str() << " all fell outside the"
                        << " zone: it fills too little of its box to draw"
                        << " from. Use a box injector, or a more compact zone"
                        << nl << exit(FatalIOError);
                }
                continue;
            }
            vector dir = randomDirection[m];
            if (inj.direction == DirectionKind::fixed)
            {
                dir = inj.fixedDirection;
            }
            else if (flow)
            {
                const vector u = patch ? faceU[drawn[m].face] : probe.U[m];
                if (largestComponent(u) > 0)
                {
                    dir = u;
                }
            }
            dir /= largestComponent(dir);
            dir /= mag(dir);
            fiberfoam_fiber_params& c = candidates[size_t(m)];
            point centre = drawn[m].p;
            if (patch)
            {
                // Into the mesh: its first end a diameter in from the face
                const vector& n = drawn[m].inward;
                if ((dir & n) < 0)
                {
                    dir = -dir;
                }
                centre += c.diameter*n + 0.5*c.length*dir;
            }
            copyVector(centre, c.centre);
            copyVector(dir, c.direction);
            tried.append(m);
            tryParams.push_back(c);
        }

        const boolList fits = whollyInside
        (
            cells_, images, config_.cloudParams(), tryParams,
            [&](const label i)
            {
                return "injecting fibre "
                  + std::to_string(inj.injected + pending[tried[i]])
                  + " of injector " + inj.name;
            },
            dict_
        );

        DynamicList<label> still;
        boolList done(n, false);
        forAll(tried, i)
        {
            const label m = tried[i];
            const label j = pending[m];
            if (fits[i])
            {
                done[m] = true;
                params[size_t(first + j)] = tryParams[size_t(i)];
                drawnPoints[first + j] = drawn[m].p;
            }
            else
            {
                ++inj.redrawn;
                ++inj.redrawnSinceWrite;
                if (++misfits[j] > maxRedraws)
                {
                    FatalIOErrorInFunction(dict_)
                        << "Injector " << inj.name << ": fibre "
                        << inj.injected + j << " did not lie wholly inside"
                        << " the mesh in " << maxRedraws << " draws at "
                        << site.describe().c_str() << " (the last at "
                        << drawn[m].p << "): there is no room there for"
                        << " fibres of length " << tryParams[size_t(i)].length
                        << " m. Inject shorter fibres, or elsewhere" << nl
                        << exit(FatalIOError);
                }
            }
        }
        forAll(pending, m)
        {
            if (!done[m])
            {
                still.append(pending[m]);
            }
        }
        pending = still;
    }
    for (const label o : outside)
    {
        inj.rejected += o;
    }
}


void Foam::fiberFoam::FiberInjection::recordInjected
(
    const label fiber,
    const Injector& inj,
    const point& p,
    const fiberfoam_fiber_params& params
)
{
    if (!Pstream::master() || !files_.writeToFile())
    {
        return;
    }
    if (!injectedFile_.valid())
    {
        injectedFile_ = files_.createFile("injected");
        OFstream& os = injectedFile_();
        files_.writeHeader(os, "Fibres injected");
        files_.writeCommented(os, "Time");
        files_.writeTabbed(os, "fiber");
        files_.writeTabbed(os, "injector");
        files_.writeTabbed(os, "point");
        files_.writeTabbed(os, "direction");
        files_.writeTabbed(os, "length");
        files_.writeTabbed(os, "youngsModulus");
        os  << endl;
    }
    OFstream& os = injectedFile_();
    files_.writeCurrentTime(os);
    os  << tab << fiber << tab << inj.name << tab << p << tab
        << vector(params.direction[0], params.direction[1], params.direction[2])
        << tab << params.length << tab << params.youngs_modulus << nl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::fiberFoam::FiberInjection::maxFibers() const
{
    label n = config_.dictionaryFibers();
    for (const auto& inj : injectors_)
    {
        n += inj->dueBy(inj->start + inj->duration);
    }
    return n;
}


void Foam::fiberFoam::FiberInjection::start(const scalar t0)
{
    for (auto& inj : injectors_)
    {
        inj->injected = 0;
        inj->skipped = inj->dueBy(t0);
        if (inj->skipped > 0)
        {
            Info<< "fiberCloud " << name_ << ": injector " << inj->name
                << ": the run starts at " << t0 << " s, after its start at "
                << inj->start << " s: the " << inj->skipped << " fibres due"
                << " before are not injected" << nl;
        }
    }
}


Foam::label Foam::fiberFoam::FiberInjection::inject
(
    const scalar time,
    FiberOwnership& ownership,
    const PeriodicImages& images,
    const volVectorField& U
)
{
    // The master's time (every processor's is the same sum of steps)
    scalar t = time;
    Pstream::scatter(t);

    const label first = label(config_.fibers().size());
    for (auto& injPtr : injectors_)
    {
        Injector& inj = *injPtr;
        const label count = inj.dueBy(t) - inj.skipped - inj.injected;
        if (count <= 0)
        {
            continue;
        }
        std::vector<fiberfoam_fiber_params> params;
        List<point> drawnPoints;
        draw(inj, count, images, U, params, drawnPoints);
        for (label j = 0; j < count; ++j)
        {
            FiberSpec spec;
            spec.name = fiberName(inj.name, inj.injected + j);
            spec.params = params[size_t(j)];
            const label fi = config_.addFiber(spec);
            origin_.push_back({inj.index, inj.injected + j});
            recordInjected(fi, inj, drawnPoints[j], spec.params);
        }
        inj.injected += count;
        inj.sinceWrite += count;
    }
    const label last = label(config_.fibers().size());
    if (last == first)
    {
        return 0;
    }
    injectedGone_.resize(size_t(last - config_.dictionaryFibers()), false);
    ownership.placeRange(first, last, config_.cloudParams(), dict_);
    if (injectedFile_.valid() && mesh_.time().writeTime())
    {
        injectedFile_().flush();
    }
    return last - first;
}


void Foam::fiberFoam::FiberInjection::noteRemoval
(
    const label fiber,
    const word& patch
)
{
    if (patch.empty())
    {
        ++removed_;
    }
    else
    {
        ++escaped_[patch];
    }
    const label k = fiber - config_.dictionaryFibers();
    if (k >= 0 && k < label(injectedGone_.size()))
    {
        injectedGone_[size_t(k)] = true;
    }
}


void Foam::fiberFoam::FiberInjection::logWriteTime(const label activeFibres)
{
    for (auto& inj : injectors_)
    {
        Info<< "fiberCloud " << name_ << ": injector " << inj->name << ": "
            << inj->sinceWrite << " fibres injected since the last write"
            << " time, " << inj->injected << " in all";
        if (inj->redrawn > 0)
        {
            Info<< " (candidates not wholly inside the mesh drawn again: "
                << inj->redrawnSinceWrite << " since the last write time, "
                << inj->redrawn << " in all)";
        }
        Info<< nl;
        inj->sinceWrite = 0;
        inj->redrawnSinceWrite = 0;
    }
    logBudget(activeFibres, false);
    if (injectedFile_.valid())
    {
        injectedFile_().flush();
    }
}


void Foam::fiberFoam::FiberInjection::logBudget
(
    const label activeFibres,
    const bool atEnd
) const
{
    const label placed = config_.dictionaryFibers();
    const label injected = injectedInAll();
    label escaped = 0;
    for (const auto& pc : escaped_)
    {
        escaped += pc.second;
    }
    const label out = activeFibres + escaped + removed_;
    Info<< "fiberCloud " << name_ << ": fibre budget" << (atEnd ? " at the end" : "")
        << ": " << placed << " placed + " << injected << " injected (";
    for (size_t i = 0; i < injectors_.size(); ++i)
    {
        Info<< (i ? " " : "") << injectors_[i]->name << ' '
            << injectors_[i]->injected;
    }
    Info<< ") = " << activeFibres << " in the domain + " << escaped
        << " escaped";
    if (!escaped_.empty())
    {
        bool any = false;
        Info<< " (";
        for (const auto& pc : escaped_)
        {
            Info<< (any ? " " : "") << pc.first << ' ' << pc.second;
            any = true;
        }
        Info<< ")";
    }
    Info<< " + " << removed_ << " removed: "
        << (placed + injected == out ? "closes" : "DOES NOT CLOSE") << nl;
    if (placed + injected != out)
    {
        WarningInFunction
            << "fiberCloud " << name_ << ": the fibre budget does not close: "
            << placed + injected << " placed and injected, " << out
            << " in the domain, escaped and removed (difference "
            << placed + injected - out << ")" << endl;
    }
}


// ************************************************************************* //
