/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
    FiberCoupling: contacts between fibres (a 'contacts' dictionary; the
    core's contacts/, docs/contacts.md). The core finds and resolves them in
    its step; here they are switched on, told where to look (all of space, or
    a periodic box whose edges are the cyclic patches' translations),
    reported at the start and at the write times, and what the core
    remembers of them between steps written with the cloud and restored at
    a restart. In a decomposed run each cluster of fibres that may touch in
    a step is stepped by one processor (ContactClusters), with what the
    contacts remember of its fibres.
\*---------------------------------------------------------------------------*/

#include "FiberCoupling.H"
#include "CloudRestart.H"
#include "FlowSampler.H"
#include "PeriodicImages.H"
#include "ContactClusters.H"
#include "ProcessorLists.H"
#include "Time.H"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace
{

//- A remembered contact's fibres from the core's local indices to the
//  dictionary's (the memory's file, and between processors)
void toDictionaryIndices
(
    const Foam::fiberFoam::FiberOwnership& ownership,
    fiberfoam_remembered_contact& m
)
{
    m.first_fiber = size_t(ownership.globalOf(Foam::label(m.first_fiber)));
    m.second_fiber = size_t(ownership.globalOf(Foam::label(m.second_fiber)));
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::fiberFoam::FiberCoupling::startContacts(const dictionary& dict)
{
    if (!config_.contactsOn())
    {
        return;
    }
    // Where to look: all of space without cyclic patches; else a periodic
    // box, each cyclic translation an edge. Along a direction without one
    // (walls) the edge is three times the mesh's span: two segments in the
    // mesh are then nearer than any image of each other, and no image comes
    // within reach (docs/contacts.md)
    const PeriodicImages& images = sampler_->images();
    if (!images.periodic())
    {
        cloud_.setContactBox(nullptr);
        if (Pstream::parRun())
        {
            clusters_.reset(new ContactClusters(nullptr));
        }
        Info<< "fiberCloud " << name_ << ": contacts looked for in all of"
            << " space (no cyclic patches)" << nl;
    }
    else
    {
        const vector span = mesh_.bounds().span();
        double size[3] = {3*span.x(), 3*span.y(), 3*span.z()};
        bool along[3] = {false, false, false};
        forAll(images.translations(), i)
        {
            const vector& t = images.translations()[i];
            label axis = -1;
            for (direction k = 0; k < vector::nComponents; ++k)
            {
                if (std::abs(t[k]) > (1 - 1e-9)*mag(t))
                {
                    axis = k;
                }
            }
            if (axis < 0 || along[axis])
            {
                FatalIOErrorInFunction(dict)
                    << "fiberCloud " << name_ << ": contacts across cyclic"
                    << " patches need translations along the coordinate"
                    << " axes, one per axis; cyclic pair "
                    << images.pairs()[i] << " translates by " << t << nl
                    << "    Align the periodic directions with x, y and z,"
                    << " or leave out 'contacts'" << exit(FatalIOError);
            }
            along[axis] = true;
            size[axis] = mag(t);
        }
        cloud_.setContactBox(size);
        if (Pstream::parRun())
        {
            clusters_.reset(new ContactClusters(size));
        }
        Info<< "fiberCloud " << name_ << ": contacts looked for in a periodic"
            << " box of " << vector(size[0], size[1], size[2]) << " m (";
        images.writeTranslations(Info);
        Info<< "; a direction without a cyclic pair has three times the"
            << " mesh's span, so that no image comes near)" << nl;
    }
    cloud_.setContacts(config_.contacts());
    writer_->writeContacts(true);

    const fiberfoam_contact_params& c = config_.contacts();
    const scalar limit = cloud_.contactStepLimit();
    const scalar dt = config_.fiberDeltaT(mesh_.time().deltaTValue());
    if (c.model == FIBERFOAM_CONTACTS_REPULSIVE)
    {
        Info<< "fiberCloud " << name_ << ": repulsive contacts are stable for"
            << " fibre time steps up to " << limit << " s" << nl;
        if (dt > limit)
        {
            const dictionary& cd = dict.subDict("contacts");
            FatalIOErrorInFunction(cd)
                << "fiberCloud " << name_ << ": the fibre time step " << dt
                << " s is above the repulsive model's limit " << limit
                << " s (2 zeta_eff / k: the contact stiffness), where it"
                << " blows up." << nl << "    Take a deltaT (or fiberDeltaT)"
                << " below it, or model constraint;, whose step is set by"
                << " geometry" << exit(FatalIOError);
        }
    }
    if (interaction_.anyWalls())
    {
        // Not silent: the walls' response comes after the contacts are
        // solved (docs/contacts.md, Limits)
        WarningInFunction
            << "fiberCloud " << name_ << ": walls do not take part in the"
            << " contact solve. A fibre a wall moves back after the step"
            << " (rebound, stick) can be pushed into its neighbours, when"
            << " they press it against the wall: the log counts the"
            << " overlapping pairs at the write times. Walls of type escape"
            << " remove the fibre instead." << nl;
    }
    if (clusters_)
    {
        Info<< "fiberCloud " << name_ << ": decomposed: each cluster of"
            << " fibres that may touch in a step is stepped by one processor"
            << " (the owner of its first fibre)" << nl;
    }
}


void Foam::fiberFoam::FiberCoupling::restoreContacts(const dictionary& dict)
{
    if (!config_.contactsOn())
    {
        return;
    }
    std::vector<fiberfoam_remembered_contact> memory;
    fileName file;
    if (!readContactMemory(mesh_, config_.cloudName(), memory, file))
    {
        // A warning, not an error: a cloud written by a run without
        // contacts, or before the memory was written, is a restart that
        // steps as before (every contact starts afresh)
        WarningInFunction
            << "fiberCloud " << name_ << ": restart without " << file
            << ": the contacts start afresh (no remembered forces, every"
            << " contact sticking at first). With friction the run then"
            << " differs from one that was not interrupted." << nl;
        return;
    }
    // The file holds the dictionary's fibre indices, restored before the
    // first step, when each cluster is on the processor that steps it
    const label nFibers = label(config_.fibers().size());
    for (size_t k = 0; k < memory.size(); ++k)
    {
        for (const size_t f : {memory[k].first_fiber, memory[k].second_fiber})
        {
            if (label(f) >= nFibers)
            {
                FatalIOErrorInFunction(dict)
                    << "Restart: " << file << ", contact point " << label(k)
                    << ": fibre " << label(f) << " is not a fibre of this run"
                    << " (" << nFibers << " fibres)." << nl << "    Remove "
                    << file << " to start the contacts afresh."
                    << exit(FatalIOError);
            }
        }
    }
    pendingMemory_ = memory;
    pendingMemoryFile_ = file;
}


void Foam::fiberFoam::FiberCoupling::handOverWithContacts
(
    const scalar dt,
    labelList& sampleStart
)
{
    const label me = Pstream::myProcNo();
    // What the contacts remember of the fibres leaving goes with them, by
    // the fibres' dictionary indices (both fibres of a remembered pair are
    // in one cluster: they touch)
    List<DynamicList<scalar>> outgoing(Pstream::nProcs());
    if (clusters_)
    {
        clusters_->steppers
        (
            *ownership_, work_.segments, work_.clusterStates, work_.U,
            work_.gradU, work_.holder, dt, work_.stepper
        );
        std::vector<fiberfoam_remembered_contact> memory;
        cloud_.contactMemory(memory);
        for (fiberfoam_remembered_contact m : memory)
        {
            const label q = work_.stepper[label(m.first_fiber)];
            if (q != me)
            {
                toDictionaryIndices(*ownership_, m);
                packRememberedContact(m, outgoing[q]);
                ++carriedSinceWrite_;
            }
        }
    }
    ownership_->handOver
    (
        work_.segments, work_.holder, work_.U, work_.gradU, sampleStart,
        clusters_ ? &work_.stepper : nullptr
    );
    ownership_->orderContacts();

    std::vector<fiberfoam_remembered_contact> arrived;
    if (clusters_)
    {
        const List<scalarList> incoming = sendToProcessors(outgoing);
        forAll(incoming, q)
        {
            if (q != me)
            {
                unpackRememberedContacts(incoming[q], arrived);
            }
        }
    }
    const bool restart = !pendingMemory_.empty();
    arrived.insert(arrived.end(), pendingMemory_.begin(), pendingMemory_.end());
    pendingMemory_.clear();
    if (returnReduce(!arrived.empty(), orOp<bool>()))
    {
        restoreArrivedMemory(arrived, restart);
    }

    if (contactsStarting_)
    {
        contactsStarting_ = false;
        const fiberfoam_contact_totals start = reducedCensus();
        Info<< "fiberCloud " << name_ << ": at the start " << start.touching
            << " segment pairs touch and " << start.overlapping << " overlap";
        if (start.overlapping > 0)
        {
            Info<< " (pushed apart over the first steps: the constraint"
                << " halves an overlap each step)";
        }
        Info<< nl;
    }
}


void Foam::fiberFoam::FiberCoupling::restoreArrivedMemory
(
    const std::vector<fiberfoam_remembered_contact>& arrived,
    const bool restart
)
{
    // Those of the fibres here, to local indices, beside what is remembered
    // here already; a pair with one fibre here and one elsewhere is not
    // one a cluster can hold (it is counted)
    std::vector<fiberfoam_remembered_contact> memory;
    cloud_.contactMemory(memory);
    const size_t before = memory.size();
    label split = 0;
    label sliding = 0;
    for (fiberfoam_remembered_contact m : arrived)
    {
        const label a = ownership_->localOf(label(m.first_fiber));
        const label b = ownership_->localOf(label(m.second_fiber));
        if (a < 0 || b < 0)
        {
            split += (a >= 0) != (b >= 0);
            continue;
        }
        m.first_fiber = size_t(a);
        m.second_fiber = size_t(b);
        sliding += m.sliding;
        memory.push_back(m);
    }
    const label restored = label(memory.size() - before);
    const std::string refused = cloud_.restoreContactMemory(memory);
    if (!refused.empty())
    {
        FatalErrorInFunction
            << "fiberCloud " << name_ << ": the contact memory "
            << (restart ? "read from " + pendingMemoryFile_ : fileName("carried"))
            << " cannot be restored (memory[k] is its contact point k): "
            << refused.c_str() << nl << "    Remove the restart's"
            << " contactMemory to start the contacts afresh."
            << exit(FatalError);
    }
    if (restart)
    {
        Info<< "fiberCloud " << name_ << ": restored "
            << returnReduce(restored, sumOp<label>()) << " remembered contact"
            << " points (" << returnReduce(sliding, sumOp<label>())
            << " sliding) from " << pendingMemoryFile_ << nl;
    }
    const label splitInAll = returnReduce(split, sumOp<label>());
    if (splitInAll > 0)
    {
        WarningInFunction
            << "fiberCloud " << name_ << ": "
            << splitInAll << " remembered contact"
            << " points join fibres stepped by different processors; they"
            << " start afresh" << nl;
    }
}


void Foam::fiberFoam::FiberCoupling::checkClustersHeld()
{
    if (!clusters_)
    {
        return;
    }
    cloud_.segmentStates(work_.clusterStates);
    clusters_->checkStayed(*ownership_, work_.clusterStates, cloud_.time());
}


fiberfoam_contact_totals Foam::fiberFoam::FiberCoupling::reducedCensus() const
{
    fiberfoam_contact_totals t = cloud_.contactCensus();
    t.touching = size_t(returnReduce(label(t.touching), sumOp<label>()));
    t.overlapping = size_t(returnReduce(label(t.overlapping), sumOp<label>()));
    t.forced_points = size_t(returnReduce(label(t.forced_points), sumOp<label>()));
    t.min_gap = returnReduce(t.min_gap, minOp<double>());
    t.normal_force = returnReduce(t.normal_force, sumOp<double>());
    t.friction_force = returnReduce(t.friction_force, sumOp<double>());
    t.passes = uint32_t(returnReduce(label(t.passes), maxOp<label>()));
    return t;
}


void Foam::fiberFoam::FiberCoupling::writeContactMemory() const
{
    if (!config_.contactsOn())
    {
        return;
    }
    std::vector<fiberfoam_remembered_contact> memory;
    cloud_.contactMemory(memory);
    for (fiberfoam_remembered_contact& m : memory)
    {
        toDictionaryIndices(*ownership_, m);
    }
    if (Pstream::parRun())
    {
        // Every processor writes all of it: a restart on any decomposition
        // (or reconstructed) finds each pair
        List<scalarList> all(Pstream::nProcs());
        DynamicList<scalar> mine;
        for (const fiberfoam_remembered_contact& m : memory)
        {
            packRememberedContact(m, mine);
        }
        all[Pstream::myProcNo()] = scalarList(mine);
        Pstream::gatherList(all);
        Pstream::scatterList(all);
        memory.clear();
        for (const scalarList& in : all)
        {
            unpackRememberedContacts(in, memory);
        }
        std::sort
        (
            memory.begin(), memory.end(),
            [](const fiberfoam_remembered_contact& a, const fiberfoam_remembered_contact& b)
            {
                return std::tie(a.first_fiber, a.first_segment, a.second_fiber, a.second_segment, a.point)
                     < std::tie(b.first_fiber, b.first_segment, b.second_fiber, b.second_segment, b.point);
            }
        );
    }
    Foam::fiberFoam::writeContactMemory(mesh_, config_.cloudName(), memory);
}


void Foam::fiberFoam::FiberCoupling::logContacts()
{
    if (!config_.contactsOn())
    {
        return;
    }
    const fiberfoam_contact_totals t = reducedCensus();
    Info<< "fiberCloud " << name_ << ": contacts: " << t.touching
        << " segment pairs touch, " << t.overlapping << " overlap, smallest"
        << " gap ";
    if (std::isfinite(t.min_gap))
    {
        Info<< t.min_gap << " m";
    }
    else
    {
        Info<< "(no pair within a diameter)";
    }
    Info<< "; in the last step " << label(t.forced_points) << " contact points"
        << " with force, normal forces " << t.normal_force << " N, friction "
        << t.friction_force << " N";
    if (config_.contacts().model == FIBERFOAM_CONTACTS_CONSTRAINT)
    {
        Info<< ", " << label(t.passes) << " passes of the solve";
    }
    Info<< nl;
    if (clusters_)
    {
        // How the contacts share the fibres out: a cluster is stepped whole
        // by one processor
        Info<< "fiberCloud " << name_ << ": " << clusters_->joined()
            << " clusters of fibres that may touch (two or more), the"
            << " largest of " << clusters_->largest() << " fibres; fibres"
            << " stepped per processor from "
            << returnReduce(ownership_->activeHere(), minOp<label>()) << " to "
            << returnReduce(ownership_->activeHere(), maxOp<label>())
            << "; remembered contact points carried with their fibres to"
            << " another processor since the last write time "
            << returnReduce(carriedSinceWrite_, sumOp<label>()) << nl;
        carriedSinceWrite_ = 0;
    }
}


// ************************************************************************* //
