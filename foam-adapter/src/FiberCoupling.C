/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "FiberCoupling.H"
#include "FiberCloudWriter.H"
#include "CloudRestart.H"
#include "FlowSampler.H"
#include "SegmentExchange.H"
#include "FiberForceDeposit.H"
#include "PeriodicImages.H"
#include "SegmentStateTransfer.H"
#include "ProcessorLists.H"
#include "ContactClusters.H"
#include "Time.H"
#include "cloud.H"
#include "OStringStream.H"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

// * * * * * * * * * * * * * * * Local helpers * * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

double secondsSince(const std::chrono::steady_clock::time_point& t0)
{
    return std::chrono::duration<double>
    (
        std::chrono::steady_clock::now() - t0
    ).count();
}

//- Adds the seconds of its lifetime to a sum
class ScopedSeconds
{
    double& sum_;
    const std::chrono::steady_clock::time_point start_;

public:

    explicit ScopedSeconds(double& sum)
    :
        sum_(sum),
        start_(std::chrono::steady_clock::now())
    {}

    ~ScopedSeconds()
    {
        sum_ += secondsSince(start_);
    }
};

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * * //

Foam::fiberFoam::FiberCoupling::FiberCoupling
(
    const fvMesh& mesh,
    const word& name,
    const dictionary& dict
)
:
    mesh_(mesh),
    name_(name),
    config_(mesh, dict, name),
    cloud_(config_.cloudParams(), dict),
    sampler_
    (
        new FlowSampler(mesh, config_.UName(), config_.flowFrozen())
    ),
    exchange_(new SegmentExchange(mesh)),
    ownership_
    (
        new FiberOwnership
        (
            mesh, cloud_, config_.fibers(), *sampler_, *exchange_
        )
    ),
    writer_
    (
        new FiberCloudWriter
        (
            mesh, name, config_.cloudName(), dict, config_.writeVTK(),
            config_.maxFiberFiles()
        )
    ),
    fields_(new FiberFields(mesh, config_.fields())),
    exits_(mesh),
    interaction_(mesh, dict),
    walls_(mesh, interaction_),
    dispersion_(mesh, dict),
    stuck_(),
    average_
    (
        config_.fieldAverage().fields.empty()
      ? nullptr
      : new FiberFieldAverage
        (
            mesh, name, config_.cloudName(), config_.fieldAverage()
        )
    ),
    injection_
    (
        FiberInjection::configured(dict)
      ? new FiberInjection(mesh, name, dict, config_)
      : nullptr
    ),
    work_(),
    stepSeconds_(0),
    stepSegments_(0),
    seriesSeconds_(0),
    cloudSeconds_(0),
    bookkeepingSeconds_(0),
    averageSeconds_(0),
    fieldsChecked_(false),
    lastReport_(),
    lastWriteIndex_(-1)
{
    // The stresslets: in every time series row (S_xx ... S_zz) and, asked
    // for, in the field fiberStress; recorded in every step (about 100 flops
    // per segment and sub-step: in the core's CPU time per segment-sub-step,
    // about 0.5 us, within the noise of a shared machine, +-7 %)
    cloud_.recordStresslets(true);

    // A failure of the core ends the run: the rows written since the last
    // write time reach the files first
    cloud_.onFailure
    (
        [this]()
        {
            if (writer_)
            {
                writer_->flushSeries();
            }
        }
    );

    // flow frozen: the start time's U, before the solver's first step
    // (uncoupledFiberFoam's U, which it never solves)
    sampler_->freeze();

    const bool restored = build(dict);
    startContacts(dict);
    if (restored)
    {
        restoreContacts(dict);
    }
    if (config_.twoWay())
    {
        startTwoWay(dict);
    }
    if (average_)
    {
        average_->start(restored);
    }
    if (!restored)
    {
        // The initial state: the polylines, and the cloud in the start time
        // folder when asked (it holds the solver's input)
        writeCloud(true, config_.writeAtStart());
    }
}


Foam::fiberFoam::FiberCoupling::~FiberCoupling()
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::fiberFoam::FiberCoupling::build(const dictionary& dict)
{
    const auto setupStart = std::chrono::steady_clock::now();
    const std::vector<FiberSpec>& specs = config_.fibers();

    // Restore, or place from the dictionary: by restart auto | yes | no and
    // what the start time folder holds
    const RestartPolicy policy = config_.restart();
    const fileName where
    (
        fileName(mesh_.time().timeName())/cloud::prefix/config_.cloudName()
    );
    RestartRecord record;
    const bool cloudThere =
        policy != RestartPolicy::never
     && readRestartRecord(mesh_, config_.cloudName(), record);
    if (policy == RestartPolicy::always && !cloudThere)
    {
        FatalIOErrorInFunction(dict)
            << "restart yes;, but the start time folder holds no cloud '"
            << config_.cloudName() << "' (neither " << where << " nor "
            << fileName(mesh_.time().timeName())
              /restartProperties(config_.cloudName())
            << "): nothing to restore." << nl
            << "    Start from the time a run wrote the cloud into, or use"
            << " restart auto; (or no;) to place the fibres from the"
            << " dictionary." << exit(FatalIOError);
    }
    const bool restore =
        cloudThere && (policy == RestartPolicy::always || !record.initial);
    if (cloudThere && !restore)
    {
        Info<< "fiberCloud " << name_ << ": " << where << " holds the initial"
            << " state an earlier run wrote (before its first step): the"
            << " fibres are placed from the dictionary (restart yes; would"
            << " restore it)" << nl;
    }
    if (policy == RestartPolicy::never)
    {
        Info<< "fiberCloud " << name_ << ": restart no: the fibres are placed"
            << " from the dictionary, whatever the start time folder holds"
            << nl;
    }
    const string overridden = restore ? checkRestore(record, dict) : string();
    if (restore)
    {
        // The fibres injected before the restart follow the dictionary's
        if (injection_)
        {
            injection_->restore(config_.cloudName());
        }
        else
        {
            FiberInjection::refuseUnconfiguredRestore
            (
                mesh_, config_.cloudName(), dict
            );
        }
    }
    const label nFibers = label(specs.size());
    labelList segments(nFibers);
    forAll(segments, fi)
    {
        segments[fi] = label(specs[fi].params.segments);
    }

    RestartState restart;
    if
    (
        restore
     && readRestart
        (
            mesh_, config_.cloudName(), segments,
            sampler_->images().periodic(), restart
        )
    )
    {
        boolList removed;
        removed.setSize(nFibers);
        removed = false;
        for (const label fi : restart.removed)
        {
            if (fi >= 0 && fi < nFibers)
            {
                removed[fi] = true;
            }
        }
        // A fibre written nowhere must be one that had left the mesh
        const fileName cloudFolder
        (
            fileName(mesh_.time().timeName())/cloud::prefix/config_.cloudName()
        );
        const bool cloudFolderFound = returnReduce
        (
            isDir(mesh_.time().timePath()/cloud::prefix/config_.cloudName()),
            orOp<bool>()
        );
        forAll(restart.written, fi)
        {
            if (!restart.written[fi] && !removed[fi] && !cloudFolderFound)
            {
                // Only the restart properties are there: the cloud folder
                // itself was removed
                const fileName properties
                (
                    fileName(mesh_.time().timeName())
                   /restartProperties(config_.cloudName())
                );
                FatalIOErrorInFunction(dict)
                    << "Restart: " << properties << " makes this a restart"
                    << " of cloud '" << config_.cloudName() << "', but its"
                    << " folder " << cloudFolder << " does not exist"
                    << (Pstream::parRun() ? " on any processor" : "")
                    << ": none of its fibres can be restored (the first"
                    << " missing is fibre " << fi << ", " << specs[fi].name
                    << ")." << nl
                    << "    To start the fibres from the dictionary, remove "
                    << properties.path() << " as well; to restart, put "
                    << cloudFolder << " back." << exit(FatalIOError);
            }
            if (!restart.written[fi] && !removed[fi])
            {
                FatalIOErrorInFunction(dict)
                    << "Restart: field 'segmentIndex' of "
                    << mesh_.time().timeName() << "/lagrangian/"
                    << config_.cloudName() << " holds no segment of fibre "
                    << fi << " (" << specs[fi].name << ") but the dictionary"
                    << " gives it " << segments[fi] << "." << nl
                    << "    The dictionary must describe the same fibres"
                    << " as the run that wrote the cloud; remove the"
                    << " folder to start from the dictionary."
                    << exit(FatalIOError);
            }
        }
        label nRestored = 0;
        for (auto& entry : restart.fibers)
        {
            const label fi = entry.first;
            std::vector<fiberfoam_segment_state>& segs = entry.second;
            if (label(segs.size()) != segments[fi])
            {
                if (removed[fi])
                {
                    // Partly written when it left the mesh
                    continue;
                }
                FatalIOErrorInFunction(dict)
                    << "Restart: field 'segmentIndex' of "
                    << mesh_.time().timeName() << "/lagrangian/"
                    << config_.cloudName() << " holds "
                    << label(segs.size()) << " segments of fibre " << fi
                    << " (" << specs[fi].name << ") but the dictionary"
                    << " gives it " << segments[fi] << "." << nl
                    << "    The dictionary must describe the same fibres"
                    << " as the run that wrote the cloud; remove the"
                    << " folder to start from the dictionary."
                    << exit(FatalIOError);
            }
            const label local = ownership_->place(fi, &dict);
            for (fiberfoam_segment_state& s : segs)
            {
                s.fiber = size_t(local);
            }
            const std::string what =
                "restoring fibre " + std::to_string(fi) + " ('"
              + specs[fi].name + "')";
            cloud_.restoreFiber(size_t(local), segs, what.c_str(), &dict);
            ++nRestored;
        }
        cloud_.setTime(restart.fiberTime);
        writer_->setRemoved(restart.removed);
        writer_->setStuck(restart.stuck);
        dispersion_.restore(restart.dispersion);
        for (label i = 0; i + 2 <= restart.stuck.size(); i += 2)
        {
            stuck_[restart.stuck[i]] = restart.stuck[i + 1];
        }
        holdStuck();
        warnExtrapolatedDrag();
        Info<< "fiberCloud " << name_ << ": restored "
            << returnReduce(nRestored, sumOp<label>()) << " of " << nFibers
            << " fibres from " << mesh_.time().timeName() << "/lagrangian/"
            << config_.cloudName() << ", fibre time " << restart.fiberTime
            << nl;
        if (!overridden.empty())
        {
            Info<< "    " << overridden.c_str() << nl;
        }
        if (injection_)
        {
            injection_->logBudget(activeFibers(), false);
        }
        logTimeStepLimits();
        return true;
    }

    // Transient: the fibres share the solver's clock. Steady: fibre time
    // starts at zero and advances by fiberDeltaT per iteration.
    const double t0 = config_.steady() ? 0.0 : mesh_.time().value();
    cloud_.setTime(t0);
    if (injection_)
    {
        injection_->start(t0);
    }
    ownership_->placeOwn(config_.cloudParams(), dict);
    warnExtrapolatedDrag();
    Info<< "fiberCloud " << name_ << ": placed " << nFibers << " fibres ("
        << returnReduce(label(cloud_.segmentCount()), sumOp<label>())
        << " segments) in " << secondsSince(setupStart) << " s";
    if (Pstream::parRun())
    {
        Info<< "; fibres per processor from "
            << returnReduce(ownership_->activeHere(), minOp<label>()) << " to "
            << returnReduce(ownership_->activeHere(), maxOp<label>());
    }
    Info<< nl;
    logTimeStepLimits();
    return false;
}


Foam::label Foam::fiberFoam::FiberCoupling::activeFibers() const
{
    return returnReduce(ownership_->activeHere(), sumOp<label>());
}


void Foam::fiberFoam::FiberCoupling::writeCloud
(
    const bool initial,
    const bool intoTimeFolder
)
{
    if (lastWriteIndex_ == mesh_.time().timeIndex())
    {
        return;
    }
    lastWriteIndex_ = mesh_.time().timeIndex();
    if (dispersion_.active())
    {
        writer_->setDispersion(dispersion_.state());
    }

    collectStates();
    const std::vector<fiberfoam_segment_state>& states = work_.states;

    watchBending(states);
    std::vector<label> globalOf(size_t(ownership_->size()));
    for (label lf = 0; lf < ownership_->size(); ++lf)
    {
        globalOf[size_t(lf)] = ownership_->globalOf(lf);
    }
    if (!intoTimeFolder)
    {
        if (writer_->writesVTK())
        {
            writer_->writeVTK(cloud_, states, globalOf, config_);
        }
        return;
    }

    segmentsToHolders();
    // The injection's counts and its fibres' record, for a restart
    dictionary injectionState;
    if (injection_)
    {
        injection_->addState(injectionState);
        injection_->writeRecord(config_.cloudName());
    }
    writer_->writeCloud
    (
        work_.here, work_.hereCells, sampler_->images(), cloud_.time(),
        config_.fibers(), config_.dictionaryFibers(), initial, injectionState
    );
    writeContactMemory();
    fields_->write(work_.here, work_.hereCells, config_.fibers());
    if (deposit_)
    {
        deposit_->writeFields();
    }
    if (average_)
    {
        average_->write();
    }
    if (writer_->writesVTK())
    {
        writer_->writeVTK(cloud_, states, globalOf, config_);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fiberFoam::FiberCoupling::read(const dictionary&)
{
    // The fibres, their material and the physics are set when the run
    // starts; a changed dictionary takes effect at the next (re)start.
    Info<< "fiberCloud " << name_ << ": the dictionary changed; the changes"
        << " take effect when the run is restarted" << endl;
}


void Foam::fiberFoam::FiberCoupling::execute(const bool log)
{
    if (!fieldsChecked_)
    {
        sampler_->checkFields();
        fieldsChecked_ = true;
    }

    const scalar dt = config_.fiberDeltaT(mesh_.time().deltaTValue());

    {
        const ScopedSeconds timing(bookkeepingSeconds_);
        ownership_->activeSegments(work_.segments);
        if (clusters_)
        {
            cloud_.segmentStates(work_.clusterStates);
        }
    }
    sampler_->sample
    (
        work_.segments.centres, work_.segments.slots, work_.U, work_.gradU, work_.found
    );
    exchange_->complete
    (
        *sampler_, work_.segments.centres, work_.segments.slots, work_.U, work_.gradU,
        work_.found, work_.holder
    );
    const auto tBookkeeping = std::chrono::steady_clock::now();
    watchCourant(dt);
    checkFrozenFlow();
    removeOutOfMesh();
    labelList& sampleStart = work_.sampleStart;
    if (config_.contactsOn())
    {
        handOverWithContacts(dt, sampleStart);
    }
    else
    {
        ownership_->handOver
        (
            work_.segments, work_.holder, work_.U, work_.gradU, sampleStart
        );
    }
    holdStuck();
    if (dispersion_.active() || deposit_)
    {
        findMiddleCells();
    }
    disperse(dt, sampleStart);
    if (deposit_)
    {
        setTwoWayDrag();
    }

    // Flow at the segments of the fibres here now, in the core's order
    std::vector<double>& velocity = work_.velocity;
    std::vector<double>& grad = work_.grad;
    velocity.clear();
    grad.clear();
    for (label lf = 0; lf < ownership_->size(); ++lf)
    {
        if (ownership_->globalOf(lf) < 0)
        {
            continue;
        }
        for (label s = 0; s < ownership_->segmentsOf(lf); ++s)
        {
            const vector& u = work_.U[sampleStart[lf] + s];
            const tensor& g = work_.gradU[sampleStart[lf] + s];
            for (direction c = 0; c < vector::nComponents; ++c)
            {
                velocity.push_back(u[c]);
            }
            // OpenFOAM's order: grad(U)_ij = dU_j/dx_i, row-major
            for (direction c = 0; c < tensor::nComponents; ++c)
            {
                grad.push_back(g[c]);
            }
        }
    }

    bookkeepingSeconds_ += secondsSince(tBookkeeping);

    fiberfoam_step_report report = fiberfoam_step_report();
    if (velocity.empty())
    {
        cloud_.setTime(cloud_.time() + dt);
        report.time = cloud_.time();
    }
    else
    {
        const auto t0 = std::chrono::steady_clock::now();
        report = cloud_.step(dt, velocity, grad);
        stepSeconds_ += secondsSince(t0);
        stepSegments_ += label(velocity.size()/3);
    }
    lastReport_ = report;
    {
        const ScopedSeconds timing(bookkeepingSeconds_);
        touchWalls();
        checkClustersHeld();
    }
    if (deposit_)
    {
        const ScopedSeconds timing(depositSeconds_);
        {
            const ScopedSeconds locating(depositLocateSeconds_);
            segmentsToHolders();
        }
        depositForces(dt);
    }

    // The fibres due by the end of the step join now, stepped from the next
    if (injection_)
    {
        const ScopedSeconds timing(bookkeepingSeconds_);
        injection_->inject
        (
            cloud_.time(), *ownership_, sampler_->images(), sampler_->velocity()
        );
    }

    if (log)
    {
        const label substeps =
            returnReduce(label(report.max_substeps), maxOp<label>());
        // Not flushed here: the solver flushes its next line (endl)
        Info<< "fiberCloud " << name_ << ": " << activeFibers() << " fibres, "
            << returnReduce(ownership_->segmentsHere(), sumOp<label>())
            << " segments, substeps " << substeps << nl << nl;
    }

    // A fibre that left the mesh in this step is removed now at a write
    // time, not at the next step: the cloud written holds whole fibres
    if (mesh_.time().writeTime())
    {
        const ScopedSeconds timing(bookkeepingSeconds_);
        removeLeftBeforeWrite();
    }

    // The field averages take every step from their start
    if (average_ && average_->due(cloud_.time(), dt))
    {
        const ScopedSeconds timing(averageSeconds_);
        segmentsToHolders();
        average_->add(work_.here, work_.hereCells, config_.fibers(), dt);
    }

    // The cloud goes into every time folder the solver writes
    if (mesh_.time().writeTime())
    {
        const ScopedSeconds timing(cloudSeconds_);
        writeCloud();
        logWriteTime();
        logContacts();
        if (injection_)
        {
            injection_->logWriteTime(activeFibers());
        }
    }
}


void Foam::fiberFoam::FiberCoupling::write()
{
    const label interval = config_.seriesInterval();
    const bool due =
        interval > 0
      ? mesh_.time().timeIndex() % interval == 0
      : mesh_.time().writeTime();
    if (!due)
    {
        return;
    }
    const ScopedSeconds timing(seriesSeconds_);

    // This processor's rows; the master writes every processor's (the list
    // kept: a row may be due every step)
    DynamicList<SeriesRow>& rows = work_.seriesRows;
    rows.clear();
    for (label lf = 0; lf < ownership_->size(); ++lf)
    {
        if (ownership_->globalOf(lf) < 0)
        {
            continue;
        }
        rows.append
        (
            SeriesRow{ownership_->globalOf(lf), cloud_.diagnostics(lf), 0, 0}
        );
    }
    if (config_.contactsOn())
    {
        // The core's census is of its active fibres in order: those here
        std::vector<fiberfoam_fiber_contacts>& perFibre = work_.fiberContacts;
        cloud_.contactCensus(size_t(rows.size()), &perFibre);
        forAll(rows, k)
        {
            rows[k].contacts = label(perFibre[k].contacts);
            rows[k].minGap = perFibre[k].min_gap;
        }
    }
    // With injection: as many fibres as the run can hold, so that the
    // series choose one file per fibre or one for all once
    const label seriesFibers =
        injection_
      ? max(label(config_.fibers().size()), injection_->maxFibers())
      : label(config_.fibers().size());
    writer_->writeSeries(rows, seriesFibers, config_.fibers(), cloud_.time());
}


void Foam::fiberFoam::FiberCoupling::end()
{
    if (mesh_.time().writeTime())
    {
        const ScopedSeconds timing(cloudSeconds_);
        writeCloud();
        logWriteTime();
    }
    if (watch_.removedInAll > 0)
    {
        Info<< "fiberCloud " << name_ << ": " << watch_.removedInAll
            << " fibres left the mesh in this run:";
        for (const auto& patchCount : watch_.leftThrough)
        {
            Info<< ' ' << exits_.name(patchCount.first) << ' '
                << patchCount.second;
        }
        Info<< " (escaped.dat)" << nl;
    }
    logWallContacts(true);
    if (injection_)
    {
        injection_->logBudget(activeFibers(), true);
    }
    logCosts();
}


// * * * * * * * * * * * * * * * * Core access * * * * * * * * * * * * * * * //

// ************************************************************************* //
