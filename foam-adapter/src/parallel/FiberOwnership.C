/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "FiberOwnership.H"
#include "FlowSampler.H"
#include "SegmentExchange.H"
#include "PeriodicImages.H"
#include "SegmentStateTransfer.H"
#include "ProcessorLists.H"

#include <string>

// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * * //

Foam::fiberFoam::FiberOwnership::FiberOwnership
(
    const fvMesh& mesh,
    CoreCloud& cloud,
    const std::vector<FiberSpec>& specs,
    FlowSampler& sampler,
    SegmentExchange& exchange
)
:
    mesh_(mesh),
    cloud_(cloud),
    specs_(specs),
    sampler_(sampler),
    exchange_(exchange),
    globalOf_(),
    localSegments_(),
    localSlotStart_(),
    nextSlot_(0),
    slotCapacity_(0),
    freePlaces_(),
    localOf_(specs.size(), -1),
    handedOn_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::fiberFoam::FiberOwnership::middleSegment
(
    const label fiber
) const
{
    return label(specs_[fiber].params.segments)/2;
}


Foam::label Foam::fiberFoam::FiberOwnership::place
(
    const label fiber,
    const dictionary* dict
)
{
    const FiberSpec& spec = specs_[fiber];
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
        cloud_.replaceFiber(size_t(local), spec.params, what.c_str(), dict);
        free->second.pop_back();
        sampler_.resetSlots(localSlotStart_[local], nSegments);
        exchange_.resetSlots(localSlotStart_[local], nSegments);
    }
    else
    {
        const size_t index = cloud_.addFiber(spec.params, what.c_str(), dict);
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
            sampler_.reserveSlots(slotCapacity_);
            exchange_.reserveSlots(slotCapacity_);
        }
    }
    globalOf_[local] = fiber;
    if (fiber >= label(localOf_.size()))
    {
        // A fibre injected during the run
        localOf_.resize(size_t(fiber) + 1, -1);
    }
    localOf_[fiber] = local;
    return local;
}


void Foam::fiberFoam::FiberOwnership::release(const label local)
{
    cloud_.deactivateFiber(size_t(local));
    localOf_[globalOf_[local]] = -1;
    globalOf_[local] = -1;
    freePlaces_[localSegments_[local]].push_back(local);
}


void Foam::fiberFoam::FiberOwnership::orderContacts() const
{
    const uint64_t nFibers = uint64_t(localOf_.size());
    std::vector<uint64_t> keys(globalOf_.size());
    for (size_t lf = 0; lf < keys.size(); ++lf)
    {
        keys[lf] = globalOf_[lf] >= 0 ? uint64_t(globalOf_[lf]) : nFibers + lf;
    }
    cloud_.setContactOrder(keys);
}


void Foam::fiberFoam::FiberOwnership::placeOwn
(
    const fiberfoam_cloud_params& params,
    const dictionary& dict
)
{
    placeRange(0, label(specs_.size()), params, dict);
}


void Foam::fiberFoam::FiberOwnership::placeRange
(
    const label firstFiber,
    const label lastFiber,
    const fiberfoam_cloud_params& params,
    const dictionary& dict
)
{
    // Which processor owns a fibre depends on where its middle segment is,
    // known once the core has built it: every processor builds the fibres
    // batch by batch in a scratch cloud, locates the segments it holds, and
    // keeps the fibres whose middle segment is in its cells. The same pass
    // checks that every segment is in the mesh.
    const std::vector<FiberSpec>& specs = specs_;
    const label nFibers = lastFiber;
    const label me = Pstream::myProcNo();
    const label batchSegments = 1 << 20;
    sampler_.prepareSearch();

    label first = firstFiber;
    while (first < nFibers)
    {
        CoreCloud scratch(params, dict);

        label last = first;
        label nSegments = 0;
        while
        (
            last < nFibers
         && (last == first || nSegments + label(specs[last].params.segments) <= batchSegments)
        )
        {
            const std::string what =
                "adding fibre " + std::to_string(last) + " ('"
              + specs[last].name + "')";
            scratch.addFiber(specs[last].params, what.c_str(), &dict);
            nSegments += label(specs[last].params.segments);
            ++last;
        }

        std::vector<double> c(size_t(3*nSegments));
        scratch.check
        (
            fiberfoam_cloud_segment_centres(scratch.get(), c.data(), c.size()),
            "fiberfoam_cloud_segment_centres", &dict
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
                cells[k] = sampler_.findCell(p, previous);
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
                const PeriodicImages& images = sampler_.images();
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
                const label local = place(fi, &dict);
                for (label s = 0; s < n; ++s)
                {
                    sampler_.setSlotCell(localSlotStart_[local] + s, cells[k + s]);
                }
            }
            k += n;
        }
        first = last;
    }
}


Foam::label Foam::fiberFoam::FiberOwnership::activeHere() const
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


Foam::label Foam::fiberFoam::FiberOwnership::segmentsHere() const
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


void Foam::fiberFoam::FiberOwnership::activeSegments
(
    ActiveSegments& segments
) const
{
    // The segments of the fibres placed here; the core checks that it holds
    // as many (the length of the centres' buffer)
    const label n = segmentsHere();
    std::vector<double>& c = segments.coordinates;
    c.resize(size_t(3*n));
    if (n > 0)
    {
        cloud_.segmentCentres(c);
    }

    segments.centres.setSize(n);
    segments.slots.setSize(n);
    segments.fiberOf.setSize(n);
    segments.localOf.setSize(n);
    segments.segmentOf.setSize(n);

    // The core's active segments: its active fibres in index order. The
    // centres searched for are their periodic images in the mesh (with
    // cyclic patches); the core's unwrapped centres stay in coordinates
    const PeriodicImages& images = sampler_.images();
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
            segments.centres[k] =
                images.image(point(c[3*k], c[3*k + 1], c[3*k + 2]));
            segments.slots[k] = localSlotStart_[lf] + s;
            segments.fiberOf[k] = globalOf_[lf];
            segments.localOf[k] = lf;
            segments.segmentOf[k] = s;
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


void Foam::fiberFoam::FiberOwnership::handOver
(
    const ActiveSegments& segments,
    const labelUList& holder,
    List<vector>& U,
    List<tensor>& gradU,
    labelList& sampleStart,
    const labelList* stepper
)
{
    const label nLocal = label(globalOf_.size());
    sampleStart.setSize(nLocal);
    sampleStart = -1;
    forAll(segments.localOf, k)
    {
        const label lf = segments.localOf[k];
        if (segments.segmentOf[k] == 0 && globalOf_[lf] == segments.fiberOf[k])
        {
            sampleStart[lf] = k;
        }
    }
    if (!Pstream::parRun())
    {
        return;
    }

    // Fibres another processor is to step: the one given, else the one
    // that holds the middle segment
    const label me = Pstream::myProcNo();
    const label nProcs = Pstream::nProcs();
    List<DynamicList<label>> leaving(nProcs);
    label nLeaving = 0;
    auto leave = [&](const label lf, const label q)
    {
        if (sampleStart[lf] >= 0 && q >= 0 && q != me)
        {
            leaving[q].append(lf);
            ++nLeaving;
        }
    };
    if (stepper)
    {
        for (label lf = 0; lf < nLocal; ++lf)
        {
            leave(lf, (*stepper)[lf]);
        }
    }
    else
    {
        forAll(segments.localOf, k)
        {
            if (segments.segmentOf[k] == middleSegment(segments.fiberOf[k]))
            {
                leave(segments.localOf[k], holder[k]);
            }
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
        cloud_.segmentStates(states);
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
                    const vector& u = U[sampleStart[lf] + s];
                    const tensor& g = gradU[sampleStart[lf] + s];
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
                release(lf);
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
            const label nSegments = label(specs_[fi].params.segments);
            const label local = place(fi, nullptr);
            std::vector<fiberfoam_segment_state> segs
            (
                static_cast<size_t>(nSegments), fiberfoam_segment_state()
            );
            const label first = U.size();
            U.setSize(first + nSegments);
            gradU.setSize(first + nSegments);
            for (label s = 0; s < nSegments; ++s, k += perSegment)
            {
                segs[s] = unpackState(&in[k]);
                segs[s].fiber = size_t(local);
                const scalar* v = &in[k + segmentStateValues];
                U[first + s] = vector(v[0], v[1], v[2]);
                gradU[first + s] = tensor
                (
                    v[3], v[4], v[5], v[6], v[7], v[8], v[9], v[10], v[11]
                );
            }
            const std::string what =
                "taking over fibre " + std::to_string(fi) + " from processor "
              + std::to_string(q);
            cloud_.restoreFiber(size_t(local), segs, what.c_str());
            if (local >= sampleStart.size())
            {
                sampleStart.setSize(local + 1, -1);
            }
            sampleStart[local] = first;
        }
    }
}


// ************************************************************************* //
