/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "FiberCoupling.H"
#include "FiberCloudWriter.H"
#include "FlowSampler.H"
#include "SegmentExchange.H"
#include "PeriodicImages.H"
#include "SegmentStateTransfer.H"
#include "Time.H"
#include "cloud.H"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::fiberFoam::checkStatus
(
    fiberfoam_status status,
    const char* what,
    const fiberfoam_cloud* cloud,
    const dictionary* dict
)
{
    if (status == FIBERFOAM_OK)
    {
        return;
    }

    char buf[4096];
    size_t written = 0;
    const fiberfoam_status got =
        cloud
      ? fiberfoam_cloud_last_error(cloud, buf, sizeof(buf), &written)
      : fiberfoam_last_error(buf, sizeof(buf), &written);
    const std::string message =
        (got == FIBERFOAM_OK && written > 0)
      ? std::string(buf, std::min(written, sizeof(buf) - 1))
      : std::string("(no message from the core)");
    const char* desc = fiberfoam_status_description(status);

    if (dict)
    {
        FatalIOErrorInFunction(*dict)
            << "fiberfoam core: " << what << " failed with status "
            << int(status) << " (" << (desc ? desc : "unknown status")
            << "):" << nl << "    " << message.c_str() << nl
            << exit(FatalIOError);
    }
    else
    {
        FatalErrorInFunction
            << "fiberfoam core: " << what << " failed with status "
            << int(status) << " (" << (desc ? desc : "unknown status")
            << "):" << nl << "    " << message.c_str() << nl
            << exit(FatalError);
    }
}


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

//- Every processor's list on the master (empty elsewhere), in processor
//  order
scalarList onMaster(const DynamicList<scalar>& local)
{
    List<scalarList> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = scalarList(local);
    Pstream::gatherList(all);
    if (!Pstream::master())
    {
        return scalarList();
    }
    label n = 0;
    for (const scalarList& l : all)
    {
        n += l.size();
    }
    scalarList joined(n);
    n = 0;
    for (const scalarList& l : all)
    {
        for (const scalar v : l)
        {
            joined[n++] = v;
        }
    }
    return joined;
}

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
    cloud_(),
    globalOf_(),
    localSegments_(),
    localSlotStart_(),
    nextSlot_(0),
    slotCapacity_(0),
    freePlaces_(),
    localOf_(config_.fibers().size(), -1),
    sampler_
    (
        new FlowSampler(mesh, config_.UName(), config_.flowFrozen())
    ),
    exchange_(new SegmentExchange(mesh)),
    writer_
    (
        new FiberCloudWriter
        (
            mesh, name, config_.cloudName(), dict, config_.writeVTK(),
            config_.maxFiberFiles()
        )
    ),
    work_(),
    stepSeconds_(0),
    stepSegments_(0),
    handedOn_(0),
    seriesSeconds_(0),
    cloudSeconds_(0),
    bookkeepingSeconds_(0),
    fieldsChecked_(false),
    lastReport_(),
    lastWriteIndex_(-1)
{
    fiberfoam_cloud* raw = nullptr;
    checkStatus
    (
        fiberfoam_cloud_new(&config_.cloudParams(), &raw),
        "fiberfoam_cloud_new", nullptr, &dict
    );
    if (!raw)
    {
        FatalIOErrorInFunction(dict)
            << "fiberfoam core: fiberfoam_cloud_new returned no cloud"
            << exit(FatalIOError);
    }
    cloud_.reset(raw);

    const bool restored = build(dict);
    if (!restored)
    {
        // The initial state, in the start time folder
        writeCloud();
    }
}


Foam::fiberFoam::FiberCoupling::~FiberCoupling()
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::fiberFoam::FiberCoupling::check
(
    fiberfoam_status status,
    const char* what
) const
{
    if (status != FIBERFOAM_OK && writer_)
    {
        // The run ends here: the rows written since the last write time
        // must reach the files first
        writer_->flushSeries();
    }
    checkStatus(status, what, cloud_.get(), nullptr);
}


Foam::label Foam::fiberFoam::FiberCoupling::middleSegment
(
    const label fiber
) const
{
    return label(config_.fibers()[fiber].params.segments)/2;
}


Foam::label Foam::fiberFoam::FiberCoupling::placeFiber
(
    const label fiber,
    const dictionary* dict
)
{
    const FiberSpec& spec = config_.fibers()[fiber];
    const label nSegments = label(spec.params.segments);
    const std::string what =
        "adding fibre " + std::to_string(fiber) + " ('" + spec.name + "')";

    label local = -1;
    auto free = freePlaces_.find(nSegments);
    if (free != freePlaces_.end() && !free->second.empty())
    {
        // The place of a fibre handed on or removed, of the same length:
        // its slots are reused
        local = free->second.back();
        checkStatus
        (
            fiberfoam_cloud_replace_fiber
            (
                cloud_.get(), size_t(local), &spec.params
            ),
            what.c_str(), cloud_.get(), dict
        );
        free->second.pop_back();
        sampler_->resetSlots(localSlotStart_[local], nSegments);
        exchange_->resetSlots(localSlotStart_[local], nSegments);
    }
    else
    {
        size_t index = 0;
        checkStatus
        (
            fiberfoam_cloud_add_fiber(cloud_.get(), &spec.params, &index),
            what.c_str(), cloud_.get(), dict
        );
        if (label(index) != label(globalOf_.size()))
        {
            FatalErrorInFunction
                << "fiberfoam core: fibre " << fiber << " got index "
                << label(index) << ", expected " << label(globalOf_.size())
                << exit(FatalError);
        }
        local = label(index);
        globalOf_.push_back(-1);
        localSegments_.push_back(nSegments);
        localSlotStart_.push_back(nextSlot_);
        nextSlot_ += nSegments;
        if (nextSlot_ > slotCapacity_)
        {
            // Grown by doubling: placing n fibres costs O(n)
            slotCapacity_ = max(nextSlot_, 2*slotCapacity_);
            sampler_->reserveSlots(slotCapacity_);
            exchange_->reserveSlots(slotCapacity_);
        }
    }
    globalOf_[local] = fiber;
    localOf_[fiber] = local;
    return local;
}


void Foam::fiberFoam::FiberCoupling::releaseFiber(const label local)
{
    check
    (
        fiberfoam_cloud_deactivate_fiber(cloud_.get(), size_t(local)),
        "fiberfoam_cloud_deactivate_fiber"
    );
    localOf_[globalOf_[local]] = -1;
    globalOf_[local] = -1;
    freePlaces_[localSegments_[local]].push_back(local);
}


void Foam::fiberFoam::FiberCoupling::placeOwnFibers(const dictionary& dict)
{
    // Which processor owns a fibre depends on where its middle segment is,
    // known once the core has built it: every processor builds the fibres
    // batch by batch in a scratch cloud, locates the segments it holds, and
    // keeps the fibres whose middle segment is in its cells. The same pass
    // checks that every segment is in the mesh.
    const std::vector<FiberSpec>& specs = config_.fibers();
    const label nFibers = label(specs.size());
    const label me = Pstream::myProcNo();
    const label batchSegments = 1 << 20;
    sampler_->prepareSearch();

    label first = 0;
    while (first < nFibers)
    {
        fiberfoam_cloud* raw = nullptr;
        checkStatus
        (
            fiberfoam_cloud_new(&config_.cloudParams(), &raw),
            "fiberfoam_cloud_new", nullptr, &dict
        );
        std::unique_ptr<fiberfoam_cloud, CloudDeleter> scratch(raw);

        label last = first;
        label nSegments = 0;
        while
        (
            last < nFibers
         && (last == first || nSegments + label(specs[last].params.segments) <= batchSegments)
        )
        {
            size_t index = 0;
            const fiberfoam_status status =
                fiberfoam_cloud_add_fiber(scratch.get(), &specs[last].params, &index);
            if (status != FIBERFOAM_OK)
            {
                const std::string what =
                    "adding fibre " + std::to_string(last) + " ('"
                  + specs[last].name + "')";
                checkStatus(status, what.c_str(), scratch.get(), &dict);
            }
            nSegments += label(specs[last].params.segments);
            ++last;
        }

        std::vector<double> c(size_t(3*nSegments));
        checkStatus
        (
            fiberfoam_cloud_segment_centres(scratch.get(), c.data(), c.size()),
            "fiberfoam_cloud_segment_centres", scratch.get(), &dict
        );

        // Each segment searched from its neighbour's cell (the octree only
        // for a fibre's first segment here)
        boolList inside(nSegments, false);
        labelList cells(nSegments, -1);
        labelList owner(last - first, -1);
        label k = 0;
        for (label fi = first; fi < last; ++fi)
        {
            const label mid = middleSegment(fi);
            label previous = -1;
            for (label s = 0; s < label(specs[fi].params.segments); ++s, ++k)
            {
                const point p(c[3*k], c[3*k + 1], c[3*k + 2]);
                cells[k] = sampler_->findCell(p, previous);
                if (cells[k] >= 0)
                {
                    previous = cells[k];
                    inside[k] = true;
                    if (s == mid)
                    {
                        owner[fi - first] = me;
                    }
                }
            }
        }
        if (Pstream::parRun())
        {
            Pstream::listCombineGather(inside, orEqOp<bool>());
            Pstream::listCombineScatter(inside);
            Pstream::listCombineGather(owner, maxEqOp<label>());
            Pstream::listCombineScatter(owner);
        }

        k = 0;
        for (label fi = first; fi < last; ++fi)
        {
            for (label s = 0; s < label(specs[fi].params.segments); ++s, ++k)
            {
                if (inside[k])
                {
                    continue;
                }
                const point p(c[3*k], c[3*k + 1], c[3*k + 2]);
                const PeriodicImages& images = sampler_->images();
                FatalIOErrorInFunction(dict)
                    << "Fibre " << fi << " ('" << specs[fi].name << "') is"
                    << " placed outside the mesh: its segment " << s
                    << " is at " << p << ", outside " << mesh_.bounds()
                    << " (or in no cell)";
                if (images.periodic())
                {
                    FatalIOError
                        << "; so is its periodic image " << images.image(p)
                        << " (cyclic pairs: ";
                    images.writeTranslations(FatalIOError);
                    FatalIOError << ")";
                }
                FatalIOError
                    << "." << nl
                    << "    Every segment must start inside the mesh (across"
                    << " a cyclic patch: its image inside); on a"
                    << " two-dimensional mesh (an 'empty' direction) the"
                    << " fibre must lie within the one cell layer." << nl
                    << exit(FatalIOError);
            }
        }
        k = 0;
        for (label fi = first; fi < last; ++fi)
        {
            const label n = label(specs[fi].params.segments);
            if (owner[fi - first] == me)
            {
                // The search of its first sampling starts from these cells
                const label local = placeFiber(fi, &dict);
                for (label s = 0; s < n; ++s)
                {
                    sampler_->setSlotCell(localSlotStart_[local] + s, cells[k + s]);
                }
            }
            k += n;
        }
        first = last;
    }
}


bool Foam::fiberFoam::FiberCoupling::build(const dictionary& dict)
{
    const auto setupStart = std::chrono::steady_clock::now();
    const std::vector<FiberSpec>& specs = config_.fibers();
    const label nFibers = label(specs.size());
    labelList segments(nFibers);
    forAll(segments, fi)
    {
        segments[fi] = label(specs[fi].params.segments);
    }

    RestartState restart;
    if
    (
        FiberCloudWriter::readCloud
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
                   /FiberCloudWriter::restartProperties(config_.cloudName())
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
            const label local = placeFiber(fi, &dict);
            for (fiberfoam_segment_state& s : segs)
            {
                s.fiber = size_t(local);
            }
            const std::string what =
                "restoring fibre " + std::to_string(fi) + " ('"
              + specs[fi].name + "')";
            checkStatus
            (
                fiberfoam_cloud_restore_fiber
                (
                    cloud_.get(), size_t(local), segs.data(), segs.size()
                ),
                what.c_str(), cloud_.get(), &dict
            );
            ++nRestored;
        }
        check
        (
            fiberfoam_cloud_set_time(cloud_.get(), restart.fiberTime),
            "fiberfoam_cloud_set_time"
        );
        writer_->setRemoved(restart.removed);
        warnExtrapolatedDrag();
        Info<< "fiberCloud " << name_ << ": restored "
            << returnReduce(nRestored, sumOp<label>()) << " of " << nFibers
            << " fibres from " << mesh_.time().timeName() << "/lagrangian/"
            << config_.cloudName() << ", fibre time " << restart.fiberTime
            << nl;
        logTimeStepLimits();
        return true;
    }

    // Transient: the fibres share the solver's clock. Steady: fibre time
    // starts at zero and advances by fiberDeltaT per iteration.
    const double t0 = config_.steady() ? 0.0 : mesh_.time().value();
    check
    (
        fiberfoam_cloud_set_time(cloud_.get(), t0),
        "fiberfoam_cloud_set_time"
    );
    placeOwnFibers(dict);
    warnExtrapolatedDrag();
    Info<< "fiberCloud " << name_ << ": placed " << nFibers << " fibres ("
        << returnReduce(label(segmentCount()), sumOp<label>())
        << " segments) in " << secondsSince(setupStart) << " s";
    if (Pstream::parRun())
    {
        Info<< "; fibres per processor from "
            << returnReduce(activeHere(), minOp<label>()) << " to "
            << returnReduce(activeHere(), maxOp<label>());
    }
    Info<< nl;
    logTimeStepLimits();
    return false;
}


Foam::label Foam::fiberFoam::FiberCoupling::activeHere() const
{
    label n = 0;
    for (const label g : globalOf_)
    {
        if (g >= 0)
        {
            ++n;
        }
    }
    return n;
}


Foam::label Foam::fiberFoam::FiberCoupling::segmentsHere() const
{
    label n = 0;
    forAll(globalOf_, lf)
    {
        if (globalOf_[lf] >= 0)
        {
            n += localSegments_[lf];
        }
    }
    return n;
}


void Foam::fiberFoam::FiberCoupling::activeSegments()
{
    // The segments of the fibres placed here; the core checks that it holds
    // as many (the length of the centres' buffer)
    const label n = segmentsHere();
    std::vector<double>& c = work_.coordinates;
    c.resize(size_t(3*n));
    if (n > 0)
    {
        check
        (
            fiberfoam_cloud_segment_centres(cloud_.get(), c.data(), c.size()),
            "fiberfoam_cloud_segment_centres"
        );
    }

    work_.centres.setSize(n);
    work_.slots.setSize(n);
    work_.fiberOf.setSize(n);
    work_.localOf.setSize(n);
    work_.segmentOf.setSize(n);

    // The core's active segments: its active fibres in index order. The
    // centres searched for are their periodic images in the mesh (with
    // cyclic patches); the core's unwrapped centres stay in coordinates
    const PeriodicImages& images = sampler_->images();
    label k = 0;
    const label nLocal = label(globalOf_.size());
    for (label lf = 0; lf < nLocal; ++lf)
    {
        if (globalOf_[lf] < 0)
        {
            continue;
        }
        for (label s = 0; s < localSegments_[lf]; ++s)
        {
            if (k >= n)
            {
                break;
            }
            work_.centres[k] =
                images.image(point(c[3*k], c[3*k + 1], c[3*k + 2]));
            work_.slots[k] = localSlotStart_[lf] + s;
            work_.fiberOf[k] = globalOf_[lf];
            work_.localOf[k] = lf;
            work_.segmentOf[k] = s;
            ++k;
        }
    }
    if (k != n)
    {
        FatalErrorInFunction
            << "fiberfoam core reports " << n << " active segments, the"
            << " active fibres hold " << k << exit(FatalError);
    }
}


void Foam::fiberFoam::FiberCoupling::removeOutOfMesh()
{
    // Segments outside the mesh (found on no processor)
    const std::vector<FiberSpec>& specs = config_.fibers();
    const labelList& found = work_.found;
    DynamicList<scalar> removals;
    forAll(found, i)
    {
        if (found[i] > 0)
        {
            continue;
        }
        const label fi = work_.fiberOf[i];
        const label lf = work_.localOf[i];
        // The segment's centre as the fibre carries it (unwrapped)
        const std::vector<double>& c = work_.coordinates;
        const point p(c[3*i], c[3*i + 1], c[3*i + 2]);
        if (config_.outOfMeshPolicy() == OutOfMeshPolicy::fatal)
        {
            if (writer_)
            {
                writer_->flushSeries();
            }
            FatalErrorInFunction
                << "fiberCloud " << name_ << ": segment " << work_.segmentOf[i]
                << " of fibre " << fi << " (" << specs[fi].name << ") is"
                << " outside the mesh at position " << p
                << ", time " << mesh_.time().timeName() << nl
                << "    (outOfMeshPolicy fatal; with 'remove' the fibre is"
                << " removed and the run goes on)" << exit(FatalError);
        }
        if (globalOf_[lf] == fi)
        {
            removals.append(fi);
            removals.append(work_.segmentOf[i]);
            removals.append(p.x());
            removals.append(p.y());
            removals.append(p.z());
            releaseFiber(lf);
        }
    }

    // Announced on every processor: the removed fibres go into every
    // processor's restart properties, the master writes the file
    scalarList all(removals);
    if (Pstream::parRun())
    {
        if (!returnReduce(removals.size() > 0, orOp<bool>()))
        {
            return;
        }
        all = onMaster(removals);
        Pstream::scatter(all);
    }
    for (label k = 0; k + 5 <= all.size(); k += 5)
    {
        const label fi = label(all[k]);
        const label segment = label(all[k + 1]);
        const point p(all[k + 2], all[k + 3], all[k + 4]);
        if (Pstream::master())
        {
            WarningInFunction
                << "fiberCloud " << name_ << ": fibre " << fi << " ("
                << specs[fi].name << ") left the mesh (segment " << segment
                << " at " << p << ", time " << mesh_.time().timeName()
                << "): removed" << endl;
        }
        writer_->recordRemoval(fi, specs[fi].name, segment, p);
    }
}


void Foam::fiberFoam::FiberCoupling::handOver(labelList& sampleStart)
{
    const label nLocal = label(globalOf_.size());
    sampleStart.setSize(nLocal);
    sampleStart = -1;
    forAll(work_.localOf, k)
    {
        const label lf = work_.localOf[k];
        if (work_.segmentOf[k] == 0 && globalOf_[lf] == work_.fiberOf[k])
        {
            sampleStart[lf] = k;
        }
    }
    if (!Pstream::parRun())
    {
        return;
    }

    // Fibres whose middle segment another processor holds
    const label me = Pstream::myProcNo();
    const label nProcs = Pstream::nProcs();
    List<DynamicList<label>> leaving(nProcs);
    label nLeaving = 0;
    forAll(work_.localOf, k)
    {
        const label lf = work_.localOf[k];
        const label q = work_.holder[k];
        if
        (
            sampleStart[lf] >= 0
         && work_.segmentOf[k] == middleSegment(work_.fiberOf[k])
         && q >= 0 && q != me
        )
        {
            leaving[q].append(lf);
            ++nLeaving;
        }
    }
    if (!returnReduce(nLeaving > 0, orOp<bool>()))
    {
        return;
    }

    List<DynamicList<scalar>> outgoing(nProcs);
    if (nLeaving > 0)
    {
        // The core's states, in its active order: fibre by fibre by index
        std::vector<fiberfoam_segment_state> states;
        segmentStates(states);
        std::vector<label> stateStart(size_t(nLocal), -1);
        label offset = 0;
        for (label lf = 0; lf < nLocal; ++lf)
        {
            if (globalOf_[lf] >= 0)
            {
                stateStart[lf] = offset;
                offset += localSegments_[lf];
            }
        }

        for (label q = 0; q < nProcs; ++q)
        {
            if (leaving[q].empty())
            {
                continue;
            }
            // Per fibre: its index, then per segment its state and its
            // samples of this step (U, grad(U))
            DynamicList<scalar>& out = outgoing[q];
            for (const label lf : leaving[q])
            {
                out.append(globalOf_[lf]);
                for (label s = 0; s < localSegments_[lf]; ++s)
                {
                    fiberfoam_segment_state st = states[stateStart[lf] + s];
                    st.fiber = size_t(globalOf_[lf]);
                    packState(st, out);
                    const vector& u = work_.U[sampleStart[lf] + s];
                    const tensor& g = work_.gradU[sampleStart[lf] + s];
                    for (direction c = 0; c < vector::nComponents; ++c)
                    {
                        out.append(u[c]);
                    }
                    for (direction c = 0; c < tensor::nComponents; ++c)
                    {
                        out.append(g[c]);
                    }
                }
            }
        }
        for (label q = 0; q < nProcs; ++q)
        {
            for (const label lf : leaving[q])
            {
                releaseFiber(lf);
                sampleStart[lf] = -1;
                ++handedOn_;
            }
        }
    }
    const List<scalarList> incoming = sendToProcessors(outgoing);

    const label perSegment = segmentStateValues + 12;
    forAll(incoming, q)
    {
        if (q == me)
        {
            continue;
        }
        const scalarList& in = incoming[q];
        label k = 0;
        while (k < in.size())
        {
            const label fi = label(in[k++]);
            const label nSegments = label(config_.fibers()[fi].params.segments);
            const label local = placeFiber(fi, nullptr);
            std::vector<fiberfoam_segment_state> segs
            (
                static_cast<size_t>(nSegments), fiberfoam_segment_state()
            );
            const label first = work_.U.size();
            work_.U.setSize(first + nSegments);
            work_.gradU.setSize(first + nSegments);
            for (label s = 0; s < nSegments; ++s, k += perSegment)
            {
                segs[s] = unpackState(&in[k]);
                segs[s].fiber = size_t(local);
                const scalar* v = &in[k + segmentStateValues];
                work_.U[first + s] = vector(v[0], v[1], v[2]);
                work_.gradU[first + s] = tensor
                (
                    v[3], v[4], v[5], v[6], v[7], v[8], v[9], v[10], v[11]
                );
            }
            const std::string what =
                "taking over fibre " + std::to_string(fi) + " from processor "
              + std::to_string(q);
            check
            (
                fiberfoam_cloud_restore_fiber
                (
                    cloud_.get(), size_t(local), segs.data(), segs.size()
                ),
                what.c_str()
            );
            if (local >= sampleStart.size())
            {
                sampleStart.setSize(local + 1, -1);
            }
            sampleStart[local] = first;
        }
    }
}


void Foam::fiberFoam::FiberCoupling::logCosts() const
{
    const FlowSampler::Costs& c = sampler_->costs();
    label calls = c.calls;
    reduce(calls, maxOp<label>());
    if (calls == 0)
    {
        return;
    }
    // Per segment-step, in microseconds: the processors' maxima of the
    // seconds over the segment-steps of all processors
    scalar locate = c.locate;
    scalar interpolate = c.interpolate;
    scalar build = c.build;
    scalar combine = c.combine;
    scalar step = stepSeconds_;
    scalar series = seriesSeconds_;
    scalar cloud = cloudSeconds_;
    scalar output = series + cloud;
    scalar bookkeeping = bookkeepingSeconds_;
    scalar first = c.firstCall;
    reduce(first, maxOp<scalar>());
    reduce(locate, maxOp<scalar>());
    reduce(interpolate, maxOp<scalar>());
    reduce(build, maxOp<scalar>());
    reduce(combine, maxOp<scalar>());
    reduce(step, maxOp<scalar>());
    reduce(output, maxOp<scalar>());
    reduce(series, maxOp<scalar>());
    reduce(cloud, maxOp<scalar>());
    reduce(bookkeeping, maxOp<scalar>());
    const label samples = returnReduce(c.samples, sumOp<label>());
    const label answered = returnReduce(c.answered, sumOp<label>());
    const label stepped = returnReduce(stepSegments_, sumOp<label>());
    const label handedOn = returnReduce(handedOn_, sumOp<label>());
    const label sameTet = returnReduce(c.sameTet, sumOp<label>());
    const label walked = returnReduce(c.walked, sumOp<label>());
    const label searched = returnReduce(c.searched, sumOp<label>());
    const scalar us = samples > 0 ? 1e6/scalar(samples) : 0;
    const scalar perStepped = stepped > 0 ? 1e6/scalar(stepped) : 0;
    Info<< "fiberCloud " << name_ << ": first sampling (mesh search"
        << " structures) " << 1e3*first << " ms; cost per segment-step over "
        << samples << " segment-steps (" << calls - 1
        << " steps after the first): sampling "
        << us*(locate + interpolate + build + combine) << " us (location "
        << us*locate << ", interpolation " << us*interpolate
        << ", flow structures " << us*build << " in " << c.builds
        << " mesh-wide and " << c.localBuilds << " local builds,"
        << " combination over processors " << us*combine
        << "; segments found in their previous tetrahedron " << sameTet
        << ", by walking " << walked << ", by the octree " << searched
        << "); core step " << perStepped*step
        << " us per segment-step; output (time series and cloud) "
        << perStepped*output << " us per segment-step (time series "
        << perStepped*series << ", cloud " << perStepped*cloud
        << "); bookkeeping (segment centres, hand-over, flow arrays) "
        << perStepped*bookkeeping << " us per segment-step";
    if (Pstream::parRun())
    {
        Info<< "; segments sampled for other processors " << answered
            << ", fibres handed to another processor " << handedOn;
    }
    Info<< endl;
}


void Foam::fiberFoam::FiberCoupling::logTimeStepLimits() const
{
    // The stiffest fibre sets the sub-step: say which and how small
    double binding = std::numeric_limits<double>::infinity();
    double explicitBending = std::numeric_limits<double>::infinity();
    label stiffest = labelMax;
    double relaxation = std::numeric_limits<double>::infinity();
    for (size_t lf = 0; lf < globalOf_.size(); ++lf)
    {
        if (globalOf_[lf] < 0)
        {
            continue;
        }
        fiberfoam_time_step_limits l = fiberfoam_time_step_limits();
        check
        (
            fiberfoam_cloud_time_step_limits(cloud_.get(), lf, &l),
            "fiberfoam_cloud_time_step_limits"
        );
        if (l.binding < binding)
        {
            binding = l.binding;
            stiffest = globalOf_[lf];
        }
        relaxation = std::min(relaxation, l.inertial_relaxation);
        explicitBending = std::min(explicitBending, l.explicit_bending);
    }
    // Over all processors: the smallest limit, and the lowest fibre index
    // among the fibres that have it
    const double localBinding = binding;
    reduce(binding, minOp<double>());
    if (localBinding != binding)
    {
        stiffest = labelMax;
    }
    reduce(stiffest, minOp<label>());
    reduce(relaxation, minOp<double>());
    reduce(explicitBending, minOp<double>());

    const scalar dt = config_.fiberDeltaT(mesh_.time().deltaTValue());
    const bool implicitBending =
        config_.cloudParams().bending == FIBERFOAM_BENDING_IMPLICIT;
    // Which limits bind under the selected bending scheme
    if (implicitBending)
    {
        Info<< "    bending implicit: no bending time-step limit";
        if (std::isfinite(explicitBending))
        {
            Info<< " (the explicit scheme's would be " << explicitBending
                << " s, about " << label(std::ceil(dt/explicitBending))
                << " sub-steps per step)";
        }
        Info<< "; sub-steps are set by the flow strain (|L| h <= "
            << "0.1), the connectivity forces in compression (a tension is"
            << " implicit) and the joint turn" << nl;
    }
    else
    {
        Info<< "    bending explicit (the paper's scheme): its limit binds"
            << " for stiff fibres" << nl;
    }
    if
    (
        config_.cloudParams().time_integration
     == FIBERFOAM_TIME_INTEGRATION_EXTRAPOLATED
    )
    {
        Info<< "    time integration extrapolated (Richardson, second order):"
            << " three solves per sub-step" << nl;
    }
    else
    {
        Info<< "    time integration Euler: one solve per sub-step" << nl;
    }
    if (stiffest != labelMax && std::isfinite(binding))
    {
        Info<< "    stability limit of the fibre time step " << binding
            << " s (fibre " << stiffest << ", "
            << config_.fibers()[stiffest].name << "); fibre time step " << dt
            << " s, so about " << label(std::ceil(dt/binding))
            << " sub-steps per step at the limit";
        if (std::isfinite(relaxation))
        {
            Info<< "; inertial relaxation time " << relaxation << " s";
        }
        Info<< nl;
    }
    Info<< endl;
}


void Foam::fiberFoam::FiberCoupling::warnExtrapolatedDrag() const
{
    // One message for the whole cloud (a generated cloud has many fibres
    // alike): how many fibres, and the first of them
    label nFibres = 0;
    label first = labelMax;
    label firstSegments = 0;
    scalar firstRatio = 0;
    double smallest = std::numeric_limits<double>::infinity();
    for (size_t lf = 0; lf < globalOf_.size(); ++lf)
    {
        if (globalOf_[lf] < 0)
        {
            continue;
        }
        const fiberfoam_fiber_diagnostics d = diagnostics(lf);
        if (d.extrapolated_drag_segments == 0)
        {
            continue;
        }
        if (globalOf_[lf] < first)
        {
            first = globalOf_[lf];
            firstSegments = label(d.extrapolated_drag_segments);
            firstRatio = d.min_segment_aspect_ratio;
        }
        ++nFibres;
        smallest = std::min(smallest, d.min_segment_aspect_ratio);
    }
    reduce(nFibres, sumOp<label>());
    if (nFibres == 0)
    {
        return;
    }
    const label localFirst = first;
    reduce(first, minOp<label>());
    if (localFirst != first)
    {
        firstSegments = 0;
        firstRatio = 0;
    }
    reduce(firstSegments, sumOp<label>());
    reduce(firstRatio, sumOp<scalar>());
    reduce(smallest, minOp<double>());
    if (Pstream::master())
    {
        WarningInFunction
            << "fiberCloud " << name_ << ": " << nFibres << " of "
            << label(config_.fibers().size()) << " fibres have segments with"
            << " an aspect ratio l/d below "
            << FIBERFOAM_COX_FIT_MIN_ASPECT_RATIO << " (fibre " << first
            << ", " << config_.fibers()[first].name << ": " << firstSegments
            << " of " << label(config_.fibers()[first].params.segments)
            << " segments, l/d " << firstRatio << "; smallest of all "
            << smallest << "). Cox's equivalent aspect ratio is extrapolated"
            << " there, so their drag is less certain; use fewer segments."
            << endl;
    }
}


Foam::label Foam::fiberFoam::FiberCoupling::activeFibers() const
{
    return returnReduce(activeHere(), sumOp<label>());
}


void Foam::fiberFoam::FiberCoupling::writeCloud()
{
    if (lastWriteIndex_ == mesh_.time().timeIndex())
    {
        return;
    }
    lastWriteIndex_ = mesh_.time().timeIndex();

    activeSegments();

    std::vector<fiberfoam_segment_state> states;
    segmentStates(states);
    forAll(work_.localOf, k)
    {
        states[k].fiber = size_t(work_.fiberOf[k]);
    }

    // Each segment into the folder of the processor whose cell holds it
    labelList cells;
    sampler_->locate(work_.centres, work_.slots, cells);
    labelList holder;
    labelList holderCell;
    exchange_->holders
    (
        *sampler_, work_.centres, work_.slots, cells, holder, holderCell
    );

    const label me = Pstream::myProcNo();
    std::vector<fiberfoam_segment_state> here;
    DynamicList<label> hereCells;
    here.reserve(states.size());
    List<DynamicList<scalar>> elsewhere(Pstream::nProcs());
    forAll(holder, k)
    {
        if (holder[k] == me)
        {
            here.push_back(states[k]);
            hereCells.append(holderCell[k]);
        }
        else if (holder[k] >= 0)
        {
            DynamicList<scalar>& out = elsewhere[holder[k]];
            packState(states[k], out);
            out.append(holderCell[k]);
        }
    }
    if (Pstream::parRun())
    {
        const List<scalarList> incoming = sendToProcessors(elsewhere);
        const label perSegment = segmentStateValues + 1;
        forAll(incoming, q)
        {
            const scalarList& in = incoming[q];
            for (label k = 0; q != me && k + perSegment <= in.size(); k += perSegment)
            {
                here.push_back(unpackState(&in[k]));
                hereCells.append(label(in[k + segmentStateValues]));
            }
        }
    }

    writer_->writeCloud(here, hereCells, sampler_->images(), cloudTime());
    if (writer_->writesVTK())
    {
        writeVTK();
    }
}


void Foam::fiberFoam::FiberCoupling::writeVTK()
{
    const fileName dir(mesh_.time().globalPath()/"VTK"/config_.cloudName());
    if (!Pstream::parRun())
    {
        check
        (
            fiberfoam_cloud_write_vtk
            (
                cloud_.get(), dir.c_str(), config_.cloudName().c_str(),
                mesh_.time().value()
            ),
            "fiberfoam_cloud_write_vtk"
        );
        return;
    }

    // Every processor's fibres to the master, which builds them all in a
    // scratch cloud (in the dictionary's order, so that the file is the
    // serial run's) and writes the polylines whole
    std::vector<fiberfoam_segment_state> states;
    segmentStates(states);
    DynamicList<scalar> mine;
    label k = 0;
    for (size_t lf = 0; lf < globalOf_.size(); ++lf)
    {
        if (globalOf_[lf] < 0)
        {
            continue;
        }
        for (label s = 0; s < localSegments_[lf]; ++s, ++k)
        {
            fiberfoam_segment_state st = states[k];
            st.fiber = size_t(globalOf_[lf]);
            packState(st, mine);
        }
    }
    const scalarList all = onMaster(mine);
    if (!Pstream::master())
    {
        return;
    }

    fiberfoam_cloud* raw = nullptr;
    check
    (
        fiberfoam_cloud_new(&config_.cloudParams(), &raw),
        "fiberfoam_cloud_new"
    );
    std::unique_ptr<fiberfoam_cloud, CloudDeleter> whole(raw);
    const std::vector<FiberSpec>& specs = config_.fibers();
    for (size_t fi = 0; fi < specs.size(); ++fi)
    {
        size_t index = 0;
        checkStatus
        (
            fiberfoam_cloud_add_fiber(whole.get(), &specs[fi].params, &index),
            "fiberfoam_cloud_add_fiber", whole.get()
        );
    }
    std::vector<bool> seen(specs.size(), false);
    std::vector<fiberfoam_segment_state> segs;
    for (label i = 0; i < all.size(); i += segmentStateValues)
    {
        const label fi = label(all[i]);
        const label n = label(specs[fi].params.segments);
        segs.clear();
        for (label s = 0; s < n; ++s, i += segmentStateValues)
        {
            segs.push_back(unpackState(&all[i]));
        }
        i -= segmentStateValues;
        checkStatus
        (
            fiberfoam_cloud_restore_fiber
            (
                whole.get(), size_t(fi), segs.data(), segs.size()
            ),
            "fiberfoam_cloud_restore_fiber", whole.get()
        );
        seen[fi] = true;
    }
    for (size_t fi = 0; fi < specs.size(); ++fi)
    {
        if (!seen[fi])
        {
            checkStatus
            (
                fiberfoam_cloud_deactivate_fiber(whole.get(), fi),
                "fiberfoam_cloud_deactivate_fiber", whole.get()
            );
        }
    }
    checkStatus
    (
        fiberfoam_cloud_set_time(whole.get(), cloudTime()),
        "fiberfoam_cloud_set_time", whole.get()
    );
    checkStatus
    (
        fiberfoam_cloud_write_vtk
        (
            whole.get(), dir.c_str(), config_.cloudName().c_str(),
            mesh_.time().value()
        ),
        "fiberfoam_cloud_write_vtk", whole.get()
    );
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
        activeSegments();
    }
    sampler_->sample
    (
        work_.centres, work_.slots, work_.U, work_.gradU, work_.found
    );
    exchange_->complete
    (
        *sampler_, work_.centres, work_.slots, work_.U, work_.gradU,
        work_.found, work_.holder
    );
    const auto tBookkeeping = std::chrono::steady_clock::now();
    removeOutOfMesh();
    labelList& sampleStart = work_.sampleStart;
    handOver(sampleStart);

    // Flow at the segments of the fibres here now, in the core's order
    std::vector<double>& velocity = work_.velocity;
    std::vector<double>& grad = work_.grad;
    velocity.clear();
    grad.clear();
    for (size_t lf = 0; lf < globalOf_.size(); ++lf)
    {
        if (globalOf_[lf] < 0)
        {
            continue;
        }
        for (label s = 0; s < localSegments_[lf]; ++s)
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
        check
        (
            fiberfoam_cloud_set_time(cloud_.get(), cloudTime() + dt),
            "fiberfoam_cloud_set_time"
        );
        report.time = cloudTime();
    }
    else
    {
        const auto t0 = std::chrono::steady_clock::now();
        check
        (
            fiberfoam_cloud_step
            (
                cloud_.get(), dt,
                velocity.data(), velocity.size(),
                grad.data(), grad.size(),
                &report
            ),
            "fiberfoam_cloud_step"
        );
        stepSeconds_ += secondsSince(t0);
        stepSegments_ += label(velocity.size()/3);
    }
    lastReport_ = report;

    if (log)
    {
        const label substeps =
            returnReduce(label(report.max_substeps), maxOp<label>());
        // Not flushed here: the solver flushes its next line (endl)
        Info<< "fiberCloud " << name_ << ": " << activeFibers() << " fibres, "
            << returnReduce(segmentsHere(), sumOp<label>())
            << " segments, substeps " << substeps << nl << nl;
    }

    // The cloud goes into every time folder the solver writes
    if (mesh_.time().writeTime())
    {
        const ScopedSeconds timing(cloudSeconds_);
        writeCloud();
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

    // The rows of every processor's fibres, written by the master in the
    // dictionary's order (the lists kept: a row may be due every step)
    DynamicList<scalar>& mine = work_.seriesValues;
    mine.clear();
    for (size_t lf = 0; lf < globalOf_.size(); ++lf)
    {
        if (globalOf_[lf] < 0)
        {
            continue;
        }
        const fiberfoam_fiber_diagnostics d = diagnostics(lf);
        mine.append(globalOf_[lf]);
        mine.append(d.end_to_end[0]);
        mine.append(d.end_to_end[1]);
        mine.append(d.end_to_end[2]);
        mine.append(d.length_error);
        mine.append(d.max_bend_angle);
        mine.append(d.max_twist_angle);
        mine.append(d.substeps);
    }
    const scalarList gathered = Pstream::parRun() ? onMaster(mine) : scalarList();
    const UList<scalar>& all = Pstream::parRun() ? gathered : mine;
    if (!Pstream::master())
    {
        return;
    }
    DynamicList<SeriesRow>& rows = work_.seriesRows;
    rows.setSize(all.size()/8);
    forAll(rows, r)
    {
        const scalar* v = &all[8*r];
        SeriesRow& row = rows[r];
        row.fiber = label(v[0]);
        row.diagnostics = fiberfoam_fiber_diagnostics();
        for (int c = 0; c < 3; ++c)
        {
            row.diagnostics.end_to_end[c] = v[1 + c];
        }
        row.diagnostics.length_error = v[4];
        row.diagnostics.max_bend_angle = v[5];
        row.diagnostics.max_twist_angle = v[6];
        row.diagnostics.substeps = uint32_t(v[7]);
    }
    std::sort
    (
        rows.begin(), rows.end(),
        [](const SeriesRow& a, const SeriesRow& b) { return a.fiber < b.fiber; }
    );
    writer_->writeSeries
    (
        rows, label(config_.fibers().size()), config_.fibers(), cloudTime()
    );
}


void Foam::fiberFoam::FiberCoupling::end()
{
    if (mesh_.time().writeTime())
    {
        const ScopedSeconds timing(cloudSeconds_);
        writeCloud();
    }
    logCosts();
}


// * * * * * * * * * * * * * * * * Core access * * * * * * * * * * * * * * * //

size_t Foam::fiberFoam::FiberCoupling::segmentCount() const
{
    size_t n = 0;
    check
    (
        fiberfoam_cloud_segment_count(cloud_.get(), &n),
        "fiberfoam_cloud_segment_count"
    );
    return n;
}


double Foam::fiberFoam::FiberCoupling::cloudTime() const
{
    double t = 0;
    check(fiberfoam_cloud_time(cloud_.get(), &t), "fiberfoam_cloud_time");
    return t;
}


void Foam::fiberFoam::FiberCoupling::segmentStates
(
    std::vector<fiberfoam_segment_state>& states
) const
{
    states.assign(segmentCount(), fiberfoam_segment_state());
    if (!states.empty())
    {
        check
        (
            fiberfoam_cloud_segment_states
            (
                cloud_.get(), states.data(), states.size()
            ),
            "fiberfoam_cloud_segment_states"
        );
    }
}


::fiberfoam_fiber_diagnostics Foam::fiberFoam::FiberCoupling::diagnostics
(
    size_t fiber
) const
{
    fiberfoam_fiber_diagnostics d = fiberfoam_fiber_diagnostics();
    check
    (
        fiberfoam_cloud_fiber_diagnostics(cloud_.get(), fiber, &d),
        "fiberfoam_cloud_fiber_diagnostics"
    );
    return d;
}


// ************************************************************************* //
