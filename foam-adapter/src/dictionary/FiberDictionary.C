/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "FiberDictionary.H"
#include "DictionaryReading.H"
#include "FiberSchema.H"
#include "FiberFields.H"
#include "CoreCloud.H"
#include "UncoupledRun.H"
#include "IOdictionary.H"
#include "OStringStream.H"
#include "Switch.H"
#include "token.H"

#include <cmath>
#include <limits>




// * * * * * * * * * * * * * * * Local helpers * * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;
using namespace Foam::fiberFoam;

//- A list of field names (FiberFields::names), each checked
wordList readFieldNames(const dictionary& dict, const word& key)
{
    const wordList fields = dict.get<wordList>(key, keyType::LITERAL);
    for (const word& f : fields)
    {
        if (!FiberFields::names().found(f))
        {
            OStringStream allowed;
            forAll(FiberFields::names(), i)
            {
                allowed<< (i ? ", " : "") << FiberFields::names()[i];
            }
            badEntry
            (
                dict, key, f, "a list of field names from " + allowed.str()
            );
        }
    }
    return fields;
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
    dictionaryFibers_(0),
    outOfMeshPolicy_(OutOfMeshPolicy::remove),
    flowFrozen_(false),
    uncoupled_(isUncoupledRun(mesh)),
    steady_(false),
    fiberDeltaT_(-1),
    writeVTK_(true),
    maxFiberFiles_(100),
    seriesInterval_(0),
    fields_(),
    fieldAverage_(),
    restart_(RestartPolicy::automatic),
    writeAtStart_(false),
    twoWay_(false),
    selfInteractionCorrected_(true),
    forceField_("fiberForce"),
    contacts_()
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

    {
        static const Enum<OutOfMeshPolicy> names
        ({
            {OutOfMeshPolicy::remove, "remove"},
            {OutOfMeshPolicy::fatal, "fatal"}
        });
        outOfMeshPolicy_ = getKeywordOr
        (
            dict, "outOfMeshPolicy", names, OutOfMeshPolicy::remove,
            "remove or fatal"
        );
        if (outOfMeshPolicy_ == OutOfMeshPolicy::fatal)
        {
            logChoice(dict, "outOfMeshPolicy", names.get(outOfMeshPolicy_));
        }
    }

    // frozen: a converged flow, sampled from one copy of the start time's U
    // (taken when the function object starts, before the solver's first
    // step); live (default): U as the solver updates it. Under
    // uncoupledFiberFoam frozen by construction: U is read once, never solved
    {
        static const Enum<bool> names({{false, "live"}, {true, "frozen"}});
        flowFrozen_ = getKeywordOr(dict, "flow", names, false, "live or frozen");
        if (uncoupled_)
        {
            Info<< "    flow frozen (" << uncoupledRunApplication << " reads "
                << UName_ << " once and never solves it";
            if (!flowFrozen_ && dict.found("flow", keyType::LITERAL))
            {
                Info<< "; the dictionary's flow live has no effect here";
            }
            Info<< ")" << nl;
            flowFrozen_ = true;
        }
        else if (flowFrozen_)
        {
            logChoice(dict, "flow", names.get(flowFrozen_));
        }
    }

    writeVTK_ = getSwitchOr(dict, "writeVTK", true) == 1;
    maxFiberFiles_ = getLabelOr(dict, "maxFiberFiles", 100, 0, 100000);
    // Time steps between rows of the time series; 0: the solver's write times
    seriesInterval_ = getLabelOr(dict, "seriesInterval", 0, 0, 1000000000);

    // Restore from the start time folder's cloud: auto (when an advanced
    // run wrote it), yes, no
    {
        static const Enum<RestartPolicy> names
        ({
            {RestartPolicy::automatic, "auto"},
            {RestartPolicy::always, "yes"},
            {RestartPolicy::never, "no"}
        });
        restart_ = getKeywordOr
        (
            dict, "restart", names, RestartPolicy::automatic,
            "auto (restore the cloud of the start time folder when a run"
            " advanced to it wrote it), yes (restore it) or no (place the"
            " fibres from the dictionary)"
        );
        if (restart_ != RestartPolicy::automatic)
        {
            logChoice(dict, "restart", names.get(restart_));
        }
    }
    writeAtStart_ = getSwitchOr(dict, "writeAtStart", false) == 1;

    readFields(dict);
    readCoupling(dict);
    readContacts(dict);

    readFibers(mesh, dict);
    dictionaryFibers_ = label(fibers_.size());

    Info<< "    (" << fibers_.size() << " fibres";
    if (dict.found("injection", keyType::LITERAL))
    {
        Info<< "; more injected during the run";
    }
    Info<< ")" << nl << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::fiberFoam::FiberDictionary::addFiber(const FiberSpec& spec)
{
    fibers_.push_back(spec);
    return label(fibers_.size()) - 1;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::fiberFoam::FiberDictionary::readCoupling(const dictionary& dict)
{
    // oneWay (default): the fluid moves the fibres and never feels them;
    // twoWay: the segments' reaction is deposited into forceField for the
    // fvOption fiberForceSource (coupling/FiberForceDeposit)
    static const Enum<bool> names({{false, "oneWay"}, {true, "twoWay"}});
    twoWay_ = getKeywordOr(dict, "coupling", names, false, "oneWay or twoWay");
    if (!twoWay_ && dict.found("selfInteraction", keyType::LITERAL))
    {
        badEntry
        (
            dict, "selfInteraction", dict.get<word>("selfInteraction"),
            "only with coupling twoWay; (a one-way cloud's drag is the whole"
            " fibre's)"
        );
    }
    if (dict.found("forceField", keyType::LITERAL))
    {
        if (!twoWay_)
        {
            badEntry
            (
                dict, "forceField", dict.get<word>("forceField"),
                "only with coupling twoWay; (a one-way cloud deposits no force)"
            );
        }
        forceField_ = dict.get<word>("forceField", keyType::LITERAL);
    }
    if (!twoWay_)
    {
        return;
    }
    logChoice(dict, "coupling", names.get(twoWay_));
    if (forceField_ != "fiberForce") logChoice(dict, "forceField", forceField_);
    // corrected (default): the segments' drag the local slender-body drag
    // out to the spreading's radius, the mesh flow carrying the rest of the
    // fibre's own disturbance (the core's drag_two_way.rs); uncorrected: the
    // whole fibre's drag, its self-interaction then counted twice (to show
    // the error)
    static const Enum<bool> corrections
    (
        {{true, "corrected"}, {false, "uncorrected"}}
    );
    selfInteractionCorrected_ = getKeywordOr
    (
        dict, "selfInteraction", corrections, true, "corrected or uncorrected"
    );
    if (!selfInteractionCorrected_)
    {
        logChoice(dict, "selfInteraction", "uncorrected");
    }
    if (uncoupled_)
    {
        badEntry
        (
            dict, "coupling", "twoWay",
            "oneWay under " + word(uncoupledRunApplication) + ", which never"
            " solves the flow (run pisoFoam, pimpleFoam or simpleFoam with the"
            " fvOption fiberForceSource for two-way coupling)"
        );
    }
    if (flowFrozen_)
    {
        badEntry
        (
            dict, "coupling", "twoWay",
            "oneWay with flow frozen (a frozen flow cannot feel the fibres);"
            " or flow live; with twoWay"
        );
    }
}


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
        static const Enum<int32_t> names
        ({
            {FIBERFOAM_HYDRODYNAMICS_SLENDER_BODY, "slenderBody"},
            {FIBERFOAM_HYDRODYNAMICS_SEGMENTS, "segments"}
        });
        cloudParams_.hydrodynamics = getKeywordOr<int32_t>
        (
            dict, "hydrodynamics", names, FIBERFOAM_HYDRODYNAMICS_SLENDER_BODY,
            "slenderBody (the whole fibre's slender-body resistance) or"
            " segments (the paper's model)"
        );
        Info<< "    hydrodynamics " << names.get(cloudParams_.hydrodynamics)
            << nl;
    }

    cloudParams_.inertia =
        getSwitchOr(dict, "inertia", cloudParams_.inertia != 0);

    if (dict.found("inertialDrag", keyType::LITERAL))
    {
        static const Enum<int32_t> names
        ({
            {FIBERFOAM_INERTIAL_DRAG_OFF, "off"},
            {FIBERFOAM_INERTIAL_DRAG_OFF, "no"},
            {FIBERFOAM_INERTIAL_DRAG_OFF, "false"},
            {FIBERFOAM_INERTIAL_DRAG_ON, "on"},
            {FIBERFOAM_INERTIAL_DRAG_ON, "yes"},
            {FIBERFOAM_INERTIAL_DRAG_ON, "true"},
            {FIBERFOAM_INERTIAL_DRAG_AUTO, "auto"}
        });
        cloudParams_.inertial_drag = getKeywordOr<int32_t>
        (
            dict, "inertialDrag", names, cloudParams_.inertial_drag,
            "off, on or auto"
        );
        if (cloudParams_.inertial_drag != FIBERFOAM_INERTIAL_DRAG_OFF)
        {
            logChoice(dict, "inertialDrag", dict.get<word>("inertialDrag"));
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
        static const Enum<int32_t> names
        ({
            {FIBERFOAM_BENDING_IMPLICIT, "implicit"},
            {FIBERFOAM_BENDING_EXPLICIT, "explicit"}
        });
        cloudParams_.bending = getKeywordOr<int32_t>
        (
            dict, "bending", names, cloudParams_.bending,
            "implicit or explicit"
        );
        if (cloudParams_.bending == FIBERFOAM_BENDING_EXPLICIT)
        {
            logChoice(dict, "bending", names.get(cloudParams_.bending));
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
        static const Enum<int32_t> names
        ({
            {FIBERFOAM_TIME_INTEGRATION_EULER, "Euler"},
            {FIBERFOAM_TIME_INTEGRATION_EXTRAPOLATED, "extrapolated"}
        });
        cloudParams_.time_integration = getKeywordOr<int32_t>
        (
            dict, "timeIntegration", names, cloudParams_.time_integration,
            "Euler or extrapolated"
        );
        if
        (
            cloudParams_.time_integration
         == FIBERFOAM_TIME_INTEGRATION_EXTRAPOLATED
        )
        {
            logChoice
            (
                dict, "timeIntegration",
                names.get(cloudParams_.time_integration)
            );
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
    if (uncoupled_)
    {
        // The run's time is the fibres' physical time, whatever the ddt
        // scheme (a case copied from simpleFoam's says steadyState): each
        // time step advances the fibres by deltaT
        steady_ = false;
        const scalar deltaT = mesh.time().deltaTValue();
        if (dict.found("fiberDeltaT", keyType::LITERAL))
        {
            const scalar given = getScalar(dict, "fiberDeltaT", 0, false);
            if (mag(given - deltaT) > 1e-12*deltaT)
            {
                FatalIOErrorInFunction(dict)
                    << "Entry 'fiberDeltaT " << given << "' in " << dict.name()
                    << ", but under " << uncoupledRunApplication << " the"
                    << " run's time is the fibres' physical time: each time"
                    << " step advances them by deltaT (" << deltaT << " in"
                    << " system/controlDict)." << nl
                    << "    Set 'deltaT " << given << ";' in"
                    << " system/controlDict and remove 'fiberDeltaT' (a"
                    << " steady solver's entry: the physical time of an"
                    << " iteration)." << nl
                    << exit(FatalIOError);
            }
            Info<< "    fiberDeltaT " << given << " (equal to deltaT, which"
                << " sets the fibre time step under "
                << uncoupledRunApplication << ")" << nl;
        }
        Info<< "    " << uncoupledRunApplication << ": the run's time is the"
            << " fibres' physical time, deltaT " << deltaT << " s a step"
            << nl;
        return;
    }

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


void Foam::fiberFoam::FiberDictionary::readFields(const dictionary& dict)
{
    // Eulerian fields at the write times, each asked for by name
    if (dict.found("fields", keyType::LITERAL))
    {
        fields_ = readFieldNames(dict, "fields");
        logChoice(dict, "fields", fields_);
    }

    // Their time averages, as OpenFOAM's fieldAverage takes them
    if (!dict.found("fieldAverage", keyType::LITERAL))
    {
        return;
    }
    const dictionary& ad = getSubDict
    (
        dict, "fieldAverage",
        "a dictionary, e.g. fieldAverage { timeStart 0.5; } (the time averages"
        " of the fields of 'fields' from t = 0.5 s) or"
        " fieldAverage { fields (orientation); }"
    );
    checkKnownEntries(ad, fieldAverageEntries, "'fieldAverage'");
    FieldAverageSettings& avg = fieldAverage_;
    avg.fields =
        ad.found("fields", keyType::LITERAL)
      ? readFieldNames(ad, "fields")
      : fields_;
    if (avg.fields.empty())
    {
        FatalIOErrorInFunction(ad)
            << "Nothing to average in " << ad.name() << ": it has no entry"
            << " 'fields' and 'fields' of " << dict.name() << " is "
            << (dict.found("fields", keyType::LITERAL) ? "empty" : "absent")
            << "." << nl << "    Name the fields to average, e.g."
            << " fieldAverage { fields (numberDensity orientation); } (any of"
            << " numberDensity, volumeFraction, orientation, velocity, stress)."
            << nl << exit(FatalIOError);
    }
    if (ad.found("timeStart", keyType::LITERAL))
    {
        avg.hasTimeStart = true;
        avg.timeStart = ad.get<scalar>("timeStart", keyType::LITERAL);
        if (!isFinite(avg.timeStart))
        {
            badEntry(ad, "timeStart", show(avg.timeStart), "a finite time [s]");
        }
    }
    avg.restartOnRestart = getSwitchOr(ad, "restartOnRestart", false) == 1;
    Info<< "    fieldAverage of";
    for (const word& f : avg.fields)
    {
        Info<< ' ' << f;
    }
    Info<< ": ";
    if (avg.hasTimeStart)
    {
        Info<< "the steps from fibre time " << avg.timeStart;
    }
    else
    {
        Info<< "every step";
    }
    if (avg.restartOnRestart)
    {
        Info<< ", afresh on a restart (restartOnRestart yes)";
    }
    Info<< nl;
}


// ************************************************************************* //
