/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "FiberDictionary.H"
#include "CoreCloud.H"
#include "IOdictionary.H"
#include "OStringStream.H"
#include "Random.H"
#include "Switch.H"
#include "boundBox.H"
#include "token.H"

#include <cmath>
#include <limits>

// * * * * * * * * * * * * * * Local helpers * * * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

template<class T>
string show(const T& value)
{
    OStringStream os;
    os << value;
    return os.str();
}

//- Stop with a message naming the entry, the value and what is allowed
void badEntry
(
    const dictionary& dict,
    const word& key,
    const string& value,
    const string& allowed
)
{
    FatalIOErrorInFunction(dict)
        << "Entry '" << key << "' = " << value.c_str() << " in dictionary "
        << dict.name() << " is not allowed: " << allowed.c_str() << nl
        << exit(FatalIOError);
}

//- Log an entry set to a non-default value (once, at construction)
template<class T>
void logChoice(const dictionary& dict, const word& key, const T& value)
{
    if (dict.found(key, keyType::LITERAL))
    {
        Info<< "    " << key << ' ' << value << nl;
    }
}

bool isFinite(const scalar x)
{
    return std::isfinite(x);
}

//- A scalar in (lo, hi] (or [lo, hi] when loClosed), mandatory
scalar getScalar
(
    const dictionary& dict,
    const word& key,
    const scalar lo,
    const bool loClosed,
    const scalar hi = std::numeric_limits<scalar>::max()
)
{
    const scalar v = dict.get<scalar>(key, keyType::LITERAL);
    const bool ok = isFinite(v) && (loClosed ? v >= lo : v > lo) && v <= hi;
    if (!ok)
    {
        string allowed = "a finite number " + word(loClosed ? ">= " : "> ")
            + show(lo);
        if (hi < std::numeric_limits<scalar>::max())
        {
            allowed += " and <= " + show(hi);
        }
        badEntry(dict, key, show(v), allowed);
    }
    return v;
}

//- As getScalar, optional with a default; a non-default value is logged
scalar getScalarOr
(
    const dictionary& dict,
    const word& key,
    const scalar deflt,
    const scalar lo,
    const bool loClosed,
    const scalar hi = std::numeric_limits<scalar>::max()
)
{
    if (!dict.found(key, keyType::LITERAL))
    {
        return deflt;
    }
    const scalar v = getScalar(dict, key, lo, loClosed, hi);
    if (v != deflt)
    {
        Info<< "    " << key << ' ' << v << " (default " << deflt << ')' << nl;
    }
    return v;
}

//- An integer in [lo, hi], optional with a default
label getLabelOr
(
    const dictionary& dict,
    const word& key,
    const label deflt,
    const label lo,
    const label hi
)
{
    if (!dict.found(key, keyType::LITERAL))
    {
        return deflt;
    }
    const label v = dict.get<label>(key, keyType::LITERAL);
    if (v < lo || v > hi)
    {
        badEntry
        (
            dict, key, show(v),
            "an integer from " + show(lo) + " to " + show(hi)
        );
    }
    if (v != deflt)
    {
        Info<< "    " << key << ' ' << v << " (default " << deflt << ')' << nl;
    }
    return v;
}

//- A switch (yes/no, on/off, true/false), optional with a default
int32_t getSwitchOr(const dictionary& dict, const word& key, const bool deflt)
{
    if (!dict.found(key, keyType::LITERAL))
    {
        return deflt ? 1 : 0;
    }
    const word w = dict.get<word>(key, keyType::LITERAL);
    const Switch sw(w, true);
    if (!sw.valid())
    {
        badEntry(dict, key, w, "yes/no, on/off or true/false");
    }
    const bool v = sw;
    if (v != deflt)
    {
        Info<< "    " << key << ' ' << w << " (default "
            << (deflt ? "yes" : "no") << ')' << nl;
    }
    return v ? 1 : 0;
}

//- The largest component magnitude: mag() of (1e200 0 0) overflows (and
//  traps with FOAM_SIGFPE), this does not
scalar largestComponent(const vector& v)
{
    return cmptMax(cmptMag(v));
}

//- A non-zero finite vector, scaled so that its largest component is 1
vector getDirection(const dictionary& dict, const word& key)
{
    const vector v = dict.get<vector>(key, keyType::LITERAL);
    if
    (
        !isFinite(v.x()) || !isFinite(v.y()) || !isFinite(v.z())
     || !(largestComponent(v) > 0)
    )
    {
        badEntry(dict, key, show(v), "a finite, non-zero vector");
    }
    return v/largestComponent(v);
}

vector getPoint(const dictionary& dict, const word& key)
{
    const vector v = dict.get<vector>(key, keyType::LITERAL);
    if (!isFinite(v.x()) || !isFinite(v.y()) || !isFinite(v.z()))
    {
        badEntry(dict, key, show(v), "a point with finite coordinates");
    }
    return v;
}

void copyVector(const vector& v, double out[3])
{
    out[0] = v.x();
    out[1] = v.y();
    out[2] = v.z();
}

//- The dictionary that holds key: the fibre's own, else the shared properties
const dictionary& source
(
    const dictionary& fiberDict,
    const dictionary& propsDict,
    const word& key
)
{
    return fiberDict.found(key, keyType::LITERAL) ? fiberDict : propsDict;
}

//- True when the entry is the word 'random' (else it must be a list)
bool isRandom(const dictionary& dict, const word& key)
{
    if (!dict.found(key, keyType::LITERAL))
    {
        return true;
    }
    ITstream& is = dict.lookup(key, keyType::LITERAL);
    token t(is);
    is.rewind();
    if (t.isWord())
    {
        if (t.wordToken() != "random")
        {
            badEntry
            (
                dict, key, t.wordToken(),
                "'random' or a list of " + word(key == "positions"
                ? "points" : "vectors") + " of length 'number'"
            );
        }
        return true;
    }
    return false;
}

// The known entries, one list per dictionary: an entry is added here and read
// below. Entries a dictionary does not know are a FatalIOError (a misspelled
// optional entry would otherwise be ignored and its default used).

//- Entries of every function object (functionObject, timeControl)
const wordList functionObjectEntries
({
    "type", "libs", "enabled", "log", "region", "timeStart", "timeEnd",
    "executeControl", "executeInterval", "writeControl", "writeInterval",
    "outputControl", "outputInterval", "controlMode", "deltaTCoeff",
    "nStepsToStartTimeChange"
});

//- Entries of the fiberCloud dictionary itself
const wordList fiberCloudEntries
({
    "U", "cloudName", "rhoInf", "nu",
    "hydrodynamics", "bending",
    "inertia", "inertialDrag", "dragCoefficient", "autoReynolds", "twisting",
    "gravity", "g",
    "automaticSubstepping", "substepSafety", "maxSubsteps", "timeIntegration",
    "regularisation", "threads",
    "fiberDeltaT", "outOfMeshPolicy", "writeVTK", "maxFiberFiles",
    "flow", "seriesInterval",
    "fiberProperties", "fibers", "generate"
});

//- Entries of fiberProperties (each fibre and 'generate' may override them)
const wordList fiberPropertyEntries
({
    "segments", "length", "diameter", "density", "youngsModulus",
    "shearModulus", "curvatureRadius", "initialCurvatureRadius",
    "bendPlaneNormal", "constraint", "clampedSegment"
});

//- Entries of one fibre of 'fibers', besides fiberPropertyEntries
const wordList fiberPlacementEntries({"centre", "direction"});

//- Entries of 'generate', besides fiberPropertyEntries
const wordList generateEntries
({
    "number", "seed", "positions", "box", "direction", "directions"
});

wordList join(const wordList& a, const wordList& b)
{
    wordList all(a);
    all.append(b);
    return all;
}

//- Levenshtein distance, for the nearest known entry
label editDistance(const std::string& a, const std::string& b)
{
    std::vector<label> row(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) row[j] = label(j);
    for (size_t i = 0; i < a.size(); ++i)
    {
        label prev = row[0];
        row[0] = label(i + 1);
        for (size_t j = 0; j < b.size(); ++j)
        {
            const label cur = row[j + 1];
            row[j + 1] = std::min
            (
                prev + (a[i] == b[j] ? 0 : 1),
                std::min(row[j] + 1, cur + 1)
            );
            prev = cur;
        }
    }
    return row[b.size()];
}

//- FatalIOError for the first entry of dict that is not in known, listing the
//  known ones and suggesting the nearest
void checkKnownEntries
(
    const dictionary& dict,
    const wordList& known,
    const string& what
)
{
    for (const entry& e : dict)
    {
        const word key(e.keyword());
        if (known.found(key))
        {
            continue;
        }
        word nearest;
        label best = labelMax;
        for (const word& k : known)
        {
            const label d = editDistance(key, k);
            if (d < best)
            {
                best = d;
                nearest = k;
            }
        }
        const label len = label(std::max(key.size(), nearest.size()));
        OStringStream hint;
        if (best > 0 && best <= (len + 2)/3)
        {
            hint<< " (did you mean '" << nearest << "'?)";
        }
        OStringStream list;
        forAll(known, i)
        {
            list<< (i ? ", " : "") << known[i];
        }
        FatalIOErrorInFunction(dict)
            << "Unknown entry '" << key << "' in " << what.c_str()
            << hint.str().c_str() << "." << nl
            << "    The entries of " << what.c_str() << " are: "
            << list.str().c_str() << nl
            << exit(FatalIOError);
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * * * //

Foam::fiberFoam::FiberDictionary::FiberDictionary
(
    const fvMesh& mesh,
    const dictionary& dict,
    const word& functionObjectName
)
:
    UName_("U"),
    cloudName_(functionObjectName),
    cloudParams_(),
    fibers_(),
    outOfMeshPolicy_(OutOfMeshPolicy::remove),
    flowFrozen_(false),
    steady_(false),
    fiberDeltaT_(-1),
    writeVTK_(true),
    maxFiberFiles_(100),
    seriesInterval_(0)
{
    checkStatus
    (
        fiberfoam_cloud_params_default(&cloudParams_),
        "fiberfoam_cloud_params_default", nullptr, &dict
    );

    checkKnownEntries
    (
        dict, join(functionObjectEntries, fiberCloudEntries),
        "the fiberCloud dictionary " + functionObjectName
    );

    Info<< "fiberCloud " << functionObjectName
        << ": settings other than the defaults:" << nl;

    UName_ = dict.getOrDefault<word>("U", "U");
    if (UName_ != "U") logChoice(dict, "U", UName_);
    cloudName_ = dict.getOrDefault<word>("cloudName", functionObjectName);
    if (cloudName_ != functionObjectName) logChoice(dict, "cloudName", cloudName_);

    readFluid(mesh, dict);
    readPhysics(dict);
    readSubstepping(dict);
    readTimeStep(mesh, dict);

    if (dict.found("outOfMeshPolicy", keyType::LITERAL))
    {
        const word policy = dict.get<word>("outOfMeshPolicy");
        if (policy == "remove")
        {
            outOfMeshPolicy_ = OutOfMeshPolicy::remove;
        }
        else if (policy == "fatal")
        {
            outOfMeshPolicy_ = OutOfMeshPolicy::fatal;
            logChoice(dict, "outOfMeshPolicy", policy);
        }
        else
        {
            badEntry(dict, "outOfMeshPolicy", policy, "remove or fatal");
        }
    }

    // frozen: a converged flow, sampled from one copy taken at the first
    // fibre step; live (default): U as the solver updates it
    const word flow = dict.getOrDefault<word>("flow", "live");
    if (flow == "frozen")
    {
        flowFrozen_ = true;
        logChoice(dict, "flow", flow);
    }
    else if (flow != "live")
    {
        badEntry(dict, "flow", flow, "live or frozen");
    }

    writeVTK_ = getSwitchOr(dict, "writeVTK", true) == 1;
    maxFiberFiles_ = getLabelOr(dict, "maxFiberFiles", 100, 0, 100000);
    // Time steps between rows of the time series; 0: the solver's write times
    seriesInterval_ = getLabelOr(dict, "seriesInterval", 0, 0, 1000000000);

    readFibers(mesh, dict);

    Info<< "    (" << fibers_.size() << " fibres)" << nl << endl;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::fiberFoam::FiberDictionary::readFluid
(
    const fvMesh& mesh,
    const dictionary& dict
)
{
    const scalar rhoInf = getScalar(dict, "rhoInf", 0, false);

    scalar nu = 0;
    if (dict.found("nu", keyType::LITERAL))
    {
        nu = getScalar(dict, "nu", 0, false);
        Info<< "    nu " << nu << " (instead of constant/transportProperties)"
            << nl;
    }
    else
    {
        IOdictionary transport
        (
            IOobject
            (
                "transportProperties",
                mesh.time().constant(),
                mesh,
                IOobject::READ_IF_PRESENT,
                IOobject::NO_WRITE,
                false
            )
        );
        if (!transport.found("nu"))
        {
            FatalIOErrorInFunction(dict)
                << "No entry 'nu' in " << dict.name() << " and none in "
                << transport.objectPath() << nl
                << "    The fibres need the fluid's kinematic viscosity: give"
                << " it as 'nu <m2/s>;' in this dictionary (needed for"
                << " non-Newtonian or compressible cases)." << nl
                << exit(FatalIOError);
        }
        nu = dimensionedScalar("nu", dimViscosity, transport).value();
        if (!(nu > 0) || !isFinite(nu))
        {
            badEntry
            (
                transport, "nu", show(nu), "a finite kinematic viscosity > 0"
            );
        }
    }

    cloudParams_.viscosity = nu*rhoInf;
    cloudParams_.fluid_density = rhoInf;
    Info<< "    fluid: nu " << nu << " m2/s, rhoInf " << rhoInf
        << " kg/m3, dynamic viscosity " << cloudParams_.viscosity << " Pa s"
        << nl;
}


void Foam::fiberFoam::FiberDictionary::readPhysics(const dictionary& dict)
{
    {
        // Always logged: the choice changes every hydrodynamic time scale.
        const word w = dict.getOrDefault<word>("hydrodynamics", "slenderBody");
        if (w == "slenderBody")
        {
            cloudParams_.hydrodynamics = FIBERFOAM_HYDRODYNAMICS_SLENDER_BODY;
        }
        else if (w == "segments")
        {
            cloudParams_.hydrodynamics = FIBERFOAM_HYDRODYNAMICS_SEGMENTS;
        }
        else
        {
            badEntry
            (
                dict, "hydrodynamics", w,
                "slenderBody (the whole fibre's slender-body resistance) or"
                " segments (the paper's model)"
            );
        }
        Info<< "    hydrodynamics " << w << nl;
    }

    cloudParams_.inertia =
        getSwitchOr(dict, "inertia", cloudParams_.inertia != 0);

    if (dict.found("inertialDrag", keyType::LITERAL))
    {
        const word w = dict.get<word>("inertialDrag");
        if (w == "off" || w == "no" || w == "false")
        {
            cloudParams_.inertial_drag = FIBERFOAM_INERTIAL_DRAG_OFF;
        }
        else if (w == "on" || w == "yes" || w == "true")
        {
            cloudParams_.inertial_drag = FIBERFOAM_INERTIAL_DRAG_ON;
        }
        else if (w == "auto")
        {
            cloudParams_.inertial_drag = FIBERFOAM_INERTIAL_DRAG_AUTO;
        }
        else
        {
            badEntry(dict, "inertialDrag", w, "off, on or auto");
        }
        if (cloudParams_.inertial_drag != FIBERFOAM_INERTIAL_DRAG_OFF)
        {
            logChoice(dict, "inertialDrag", w);
        }
    }
    if (cloudParams_.inertial_drag != FIBERFOAM_INERTIAL_DRAG_OFF)
    {
        cloudParams_.drag_coefficient = getScalarOr
        (
            dict, "dragCoefficient", cloudParams_.drag_coefficient, 0, false
        );
    }
    if (cloudParams_.inertial_drag == FIBERFOAM_INERTIAL_DRAG_AUTO)
    {
        cloudParams_.auto_reynolds = getScalarOr
        (
            dict, "autoReynolds", cloudParams_.auto_reynolds, 0, false
        );
    }

    cloudParams_.twisting =
        getSwitchOr(dict, "twisting", cloudParams_.twisting != 0);

    // The bending scheme: implicit (no bending time-step limit, the default)
    // or the paper's explicit torque
    if (dict.found("bending", keyType::LITERAL))
    {
        const word w = dict.get<word>("bending");
        if (w == "implicit")
        {
            cloudParams_.bending = FIBERFOAM_BENDING_IMPLICIT;
        }
        else if (w == "explicit")
        {
            cloudParams_.bending = FIBERFOAM_BENDING_EXPLICIT;
            logChoice(dict, "bending", w);
        }
        else
        {
            badEntry(dict, "bending", w, "implicit or explicit");
        }
    }

    cloudParams_.gravity =
        getSwitchOr(dict, "gravity", cloudParams_.gravity != 0);
    if (cloudParams_.gravity)
    {
        const vector g = getPoint(dict, "g");
        copyVector(g, cloudParams_.gravity_vector);
        Info<< "    g " << g << nl;
    }
}


void Foam::fiberFoam::FiberDictionary::readSubstepping(const dictionary& dict)
{
    cloudParams_.automatic_substepping = getSwitchOr
    (
        dict, "automaticSubstepping", cloudParams_.automatic_substepping != 0
    );
    cloudParams_.substep_safety = getScalarOr
    (
        dict, "substepSafety", cloudParams_.substep_safety, 0, false, 1
    );
    cloudParams_.max_substeps = uint32_t
    (
        getLabelOr
        (
            dict, "maxSubsteps", label(cloudParams_.max_substeps), 1,
            std::numeric_limits<int32_t>::max()
        )
    );
    // Each sub-step one Euler step (first order, the default) or its
    // Richardson extrapolation (second order, three solves)
    if (dict.found("timeIntegration", keyType::LITERAL))
    {
        const word w = dict.get<word>("timeIntegration");
        if (w == "Euler")
        {
            cloudParams_.time_integration = FIBERFOAM_TIME_INTEGRATION_EULER;
        }
        else if (w == "extrapolated")
        {
            cloudParams_.time_integration =
                FIBERFOAM_TIME_INTEGRATION_EXTRAPOLATED;
            logChoice(dict, "timeIntegration", w);
        }
        else
        {
            badEntry(dict, "timeIntegration", w, "Euler or extrapolated");
        }
    }
    cloudParams_.regularisation = getScalarOr
    (
        dict, "regularisation", cloudParams_.regularisation, 0, true
    );
    cloudParams_.threads = uint32_t
    (
        getLabelOr(dict, "threads", label(cloudParams_.threads), 0, 1024)
    );
}


void Foam::fiberFoam::FiberDictionary::readTimeStep
(
    const fvMesh& mesh,
    const dictionary& dict
)
{
    // The solver is steady when the ddt scheme of U is steadyState
    // (simpleFoam and the other SIMPLE solvers).
    word ddtScheme("unknown");
    {
        ITstream& is = mesh.ddtScheme("ddt(" + UName_ + ')');
        token t(is);
        if (t.isWord())
        {
            ddtScheme = t.wordToken();
        }
        is.rewind();
    }
    steady_ = (ddtScheme == "steadyState");

    if (dict.found("fiberDeltaT", keyType::LITERAL) && !steady_)
    {
        FatalIOErrorInFunction(dict)
            << "Entry 'fiberDeltaT' in " << dict.name() << " is for steady"
            << " solvers only (ddt scheme steadyState, e.g. simpleFoam), but"
            << " the ddt scheme of " << UName_ << " is " << ddtScheme
            << ": the fibres follow the solver's own time step." << nl
            << "    Remove 'fiberDeltaT' (with it the fibres would move at a"
            << " different speed than the flow)." << nl
            << exit(FatalIOError);
    }
    if (dict.found("fiberDeltaT", keyType::LITERAL))
    {
        fiberDeltaT_ = getScalar(dict, "fiberDeltaT", 0, false);
        Info<< "    fiberDeltaT " << fiberDeltaT_
            << " s of fibre motion per solver time step" << nl;
    }
    else if (steady_)
    {
        FatalIOErrorInFunction(dict)
            << "The ddt scheme of " << UName_ << " is steadyState: the solver"
            << " time step is an iteration, not a physical time." << nl
            << "    Give the physical time the fibres advance per iteration"
            << " as entry 'fiberDeltaT <s>;' in " << dict.name() << nl
            << exit(FatalIOError);
    }
}


::fiberfoam_fiber_params Foam::fiberFoam::FiberDictionary::readFiberParams
(
    const dictionary& fd,
    const dictionary& pd
) const
{
    fiberfoam_fiber_params p;
    checkStatus
    (
        fiberfoam_fiber_params_default(&p),
        "fiberfoam_fiber_params_default", nullptr, &fd
    );

    {
        const dictionary& d = source(fd, pd, "segments");
        const label n = d.get<label>("segments", keyType::LITERAL);
        if (n < 1 || n > 100000)
        {
            badEntry(d, "segments", show(n), "an integer from 1 to 100000");
        }
        p.segments = uint32_t(n);
    }
    p.length = getScalar(source(fd, pd, "length"), "length", 0, false);
    p.diameter = getScalar(source(fd, pd, "diameter"), "diameter", 0, false);
    {
        const dictionary& d = source(fd, pd, "density");
        if (d.found("density", keyType::LITERAL))
        {
            p.density = getScalar(d, "density", 0, false);
        }
    }
    {
        const dictionary& d = source(fd, pd, "youngsModulus");
        if (d.found("youngsModulus", keyType::LITERAL))
        {
            p.youngs_modulus = getScalar(d, "youngsModulus", 0, false);
        }
    }
    {
        const dictionary& d = source(fd, pd, "shearModulus");
        if (d.found("shearModulus", keyType::LITERAL))
        {
            p.has_shear_modulus = 1;
            p.shear_modulus = getScalar(d, "shearModulus", 0, false);
        }
    }
    {
        const dictionary& d = source(fd, pd, "curvatureRadius");
        if (d.found("curvatureRadius", keyType::LITERAL))
        {
            p.curvature_radius = getScalar(d, "curvatureRadius", 0, true);
        }
    }
    {
        const dictionary& d = source(fd, pd, "initialCurvatureRadius");
        if (d.found("initialCurvatureRadius", keyType::LITERAL))
        {
            p.has_initial_shape = 1;
            p.initial_curvature_radius =
                getScalar(d, "initialCurvatureRadius", 0, true);
        }
    }
    {
        const dictionary& d = source(fd, pd, "bendPlaneNormal");
        if (d.found("bendPlaneNormal", keyType::LITERAL))
        {
            p.has_bend_plane_normal = 1;
            copyVector(getDirection(d, "bendPlaneNormal"), p.bend_plane_normal);
        }
    }
    {
        const dictionary& d = source(fd, pd, "constraint");
        if (d.found("constraint", keyType::LITERAL))
        {
            const word c = d.get<word>("constraint");
            if (c == "free")
            {
                p.constraint = FIBERFOAM_CONSTRAINT_FREE;
            }
            else if (c == "clamped")
            {
                p.constraint = FIBERFOAM_CONSTRAINT_CLAMPED;
                const dictionary& ds = source(fd, pd, "clampedSegment");
                const label s = ds.get<label>("clampedSegment");
                if (s < 0 || s >= label(p.segments))
                {
                    badEntry
                    (
                        ds, "clampedSegment", show(s),
                        "a segment index from 0 to " + show(p.segments - 1)
                    );
                }
                p.clamped_segment = uint32_t(s);
            }
            else if (c == "pinnedStart")
            {
                p.constraint = FIBERFOAM_CONSTRAINT_PINNED_START;
            }
            else if (c == "pinnedEnd")
            {
                p.constraint = FIBERFOAM_CONSTRAINT_PINNED_END;
            }
            else
            {
                badEntry
                (
                    d, "constraint", c,
                    "free, clamped, pinnedStart or pinnedEnd"
                );
            }
        }
    }
    return p;
}


void Foam::fiberFoam::FiberDictionary::readFibers
(
    const fvMesh& mesh,
    const dictionary& dict
)
{
    const dictionary& props =
        dict.found("fiberProperties", keyType::LITERAL)
      ? dict.subDict("fiberProperties")
      : dictionary::null;
    checkKnownEntries(props, fiberPropertyEntries, "fiberProperties");

    const bool hasList = dict.found("fibers", keyType::LITERAL);
    const bool hasGen = dict.found("generate", keyType::LITERAL);
    if (!hasList && !hasGen)
    {
        FatalIOErrorInFunction(dict)
            << "No fibres in " << dict.name() << ": give a dictionary"
            << " 'fibers' of named fibres { centre (x y z); direction"
            << " (x y z); } and/or a dictionary 'generate' { number N; }"
            << nl << exit(FatalIOError);
    }

    if (hasList)
    {
        if (!dict.isDict("fibers"))
        {
            badEntry
            (
                dict, "fibers", "(not a dictionary)",
                "a dictionary of named fibres, e.g."
                " fibers { fiber1 { centre (0 0 0); direction (1 0 0); } }"
            );
        }
        const dictionary& fibersDict = dict.subDict("fibers");
        for (const entry& e : fibersDict)
        {
            if (!e.isDict())
            {
                badEntry
                (
                    fibersDict, e.keyword(), "(not a dictionary)",
                    "each entry of 'fibers' is a dictionary with at least"
                    " 'centre' and 'direction'"
                );
            }
            const dictionary& fd = e.dict();
            checkKnownEntries
            (
                fd, join(fiberPropertyEntries, fiberPlacementEntries),
                "fibre '" + e.keyword() + "' of 'fibers'"
            );
            FiberSpec spec;
            spec.name = e.keyword();
            spec.params = readFiberParams(fd, props);
            copyVector(getPoint(fd, "centre"), spec.params.centre);
            copyVector(getDirection(fd, "direction"), spec.params.direction);
            fibers_.push_back(spec);
        }
    }

    if (hasGen)
    {
        readGenerated(mesh, dict.subDict("generate"), props);
    }

    if (fibers_.empty())
    {
        FatalIOErrorInFunction(dict)
            << "No fibres in " << dict.name() << ": 'fibers' is empty"
            << nl << exit(FatalIOError);
    }
}


void Foam::fiberFoam::FiberDictionary::readGenerated
(
    const fvMesh& mesh,
    const dictionary& gd,
    const dictionary& props
)
{
    checkKnownEntries
    (
        gd, join(fiberPropertyEntries, generateEntries), "'generate'"
    );
    const label n = gd.get<label>("number");
    if (n < 1 || n > 10000000)
    {
        badEntry(gd, "number", show(n), "an integer from 1 to 10000000");
    }
    const label seed = gd.getOrDefault<label>("seed", 1);
    Info<< "    generate: " << n << " fibres, seed " << seed << nl;

    const fiberfoam_fiber_params base = readFiberParams(gd, props);

    // Centres: random in a box, or given
    const bool randomPositions = isRandom(gd, "positions");
    List<point> positions;
    boundBox box;
    if (randomPositions)
    {
        if (gd.found("box", keyType::LITERAL))
        {
            const List<point> corners = gd.get<List<point>>("box");
            if
            (
                corners.size() != 2
             || cmptMin(corners[1] - corners[0]) < 0
            )
            {
                badEntry
                (
                    gd, "box", show(corners),
                    "two corners ((xmin ymin zmin) (xmax ymax zmax))"
                    " with min <= max"
                );
            }
            box = boundBox(corners[0], corners[1]);
        }
        else
        {
            // Default: the mesh's bounding box (over all processors), less
            // half a fibre length on each side where it is wide enough
            box = mesh.bounds();
            const scalar margin = 0.5*base.length;
            point lo = box.min();
            point hi = box.max();
            for (direction d = 0; d < vector::nComponents; ++d)
            {
                if (hi[d] - lo[d] > 2*margin)
                {
                    lo[d] += margin;
                    hi[d] -= margin;
                }
                else
                {
                    lo[d] = hi[d] = 0.5*(lo[d] + hi[d]);
                }
            }
            box = boundBox(lo, hi);
        }
        Info<< "    generate: random centres in " << box << nl;
    }
    else
    {
        positions = gd.get<List<point>>("positions");
        if (positions.size() != n)
        {
            badEntry
            (
                gd, "positions", "(a list of " + show(positions.size())
              + " points)", "'random' or a list of 'number' = " + show(n)
              + " points"
            );
        }
    }

    // Directions: random on the unit sphere, one for all, or given
    const bool oneDirection = gd.found("direction", keyType::LITERAL);
    const bool randomDirections = !oneDirection && isRandom(gd, "directions");
    List<vector> directions;
    if (oneDirection)
    {
        directions = List<vector>(n, getDirection(gd, "direction"));
    }
    else if (!randomDirections)
    {
        directions = gd.get<List<vector>>("directions");
        if (directions.size() != n)
        {
            badEntry
            (
                gd, "directions", "(a list of " + show(directions.size())
              + " vectors)", "'random' or a list of 'number' = " + show(n)
              + " vectors"
            );
        }
        forAll(directions, i)
        {
            const vector& v = directions[i];
            if
            (
                !isFinite(v.x()) || !isFinite(v.y()) || !isFinite(v.z())
             || !(largestComponent(v) > 0)
            )
            {
                badEntry
                (
                    gd, "directions", "(" + show(v) + " at index " + show(i)
                  + ")", "finite, non-zero vectors"
                );
            }
        }
    }

    // The same seed on every processor: every processor knows the same
    // fibres (and places the ones it owns)
    Random rnd(seed);
    const label first = label(fibers_.size());
    for (label i = 0; i < n; ++i)
    {
        FiberSpec spec;
        spec.name = "fiber" + Foam::name(first + i);
        spec.params = base;

        const point c =
            randomPositions ? rnd.position<point>(box.min(), box.max())
          : positions[i];

        vector dir(Zero);
        if (randomDirections)
        {
            while (mag(dir) < 1e-6)
            {
                dir = vector
                (
                    rnd.GaussNormal<scalar>(),
                    rnd.GaussNormal<scalar>(),
                    rnd.GaussNormal<scalar>()
                );
            }
        }
        else
        {
            dir = directions[i];
        }
        copyVector(c, spec.params.centre);
        // The core normalises; scaled here only so that nothing overflows
        copyVector(dir/largestComponent(dir), spec.params.direction);
        fibers_.push_back(spec);
    }
}


// ************************************************************************* //
