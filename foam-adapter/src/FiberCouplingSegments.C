/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
    FiberCoupling: the segments' states after a step and each segment sent
    to the processor whose cell holds it, once a time step, for the cloud
    and the fields written at the write times and for the field averages
    at every step.
\*---------------------------------------------------------------------------*/

#include "FiberCoupling.H"
#include "FlowSampler.H"
#include "SegmentExchange.H"
#include "SegmentStateTransfer.H"
#include "Time.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::fiberFoam::FiberCoupling::collectStates()
{
    if (work_.statesIndex == mesh_.time().timeIndex())
    {
        return;
    }
    work_.statesIndex = mesh_.time().timeIndex();

    ownership_->activeSegments(work_.segments);

    std::vector<fiberfoam_segment_state>& states = work_.states;
    cloud_.segmentStates(states);
    forAll(work_.segments.localOf, k)
    {
        states[k].fiber = size_t(work_.segments.fiberOf[k]);
    }
}


void Foam::fiberFoam::FiberCoupling::segmentsToHolders()
{
    collectStates();
    if (work_.hereIndex == mesh_.time().timeIndex())
    {
        return;
    }
    work_.hereIndex = mesh_.time().timeIndex();
    const std::vector<fiberfoam_segment_state>& states = work_.states;

    // Each segment into the folder of the processor whose cell holds it
    labelList cells;
    sampler_->locate(work_.segments.centres, work_.segments.slots, cells);
    labelList holder;
    labelList holderCell;
    exchange_->holders
    (
        *sampler_, work_.segments.centres, work_.segments.slots, cells, holder, holderCell
    );

    List<DynamicList<label>>& to = work_.routes.clear();
    forAll(holder, k)
    {
        if (holder[k] >= 0)
        {
            to[holder[k]].append(k);
        }
    }
    // This processor's own segments are not packed: they are copied, with
    // the tetrahedra the sampler found them in
    const label me = Pstream::myProcNo();
    const label width = segmentStateValues + 1;
    const List<scalarList> arrived = work_.routes.send
    (
        width,
        [&](const label q, const label k, DynamicList<scalar>& out)
        {
            if (q != me)
            {
                packState(states[k], out);
                out.append(holderCell[k]);
            }
        }
    );

    // This processor's own segments first, then the others' in processor
    // order
    std::vector<fiberfoam_segment_state>& here = work_.here;
    DynamicList<label>& hereCells = work_.hereCells;
    DynamicList<TetLocation>& located = work_.hereLocations;
    here.clear();
    hereCells.clear();
    located.clear();
    here.reserve(states.size());
    for (const label k : work_.routes.to(me))
    {
        here.push_back(states[k]);
        hereCells.append(holderCell[k]);
        TetLocation at;
        if (cells[k] >= 0 && cells[k] == holderCell[k])
        {
            at.tet = sampler_->locatedTet(k);
            at.tri = sampler_->locatedTriangle(k);
            at.w = sampler_->locatedWeights(k);
        }
        located.append(at);
    }
    for (label q = 0; q < Pstream::nProcs(); ++q)
    {
        if (q == me)
        {
            continue;
        }
        const scalarList& in = arrived[q];
        for (label k = 0; k + width <= in.size(); k += width)
        {
            here.push_back(unpackState(&in[k]));
            hereCells.append(label(in[k + segmentStateValues]));
            located.append(TetLocation());
        }
    }
}


void Foam::fiberFoam::FiberCoupling::removeLeftBeforeWrite()
{
    work_.statesIndex = -1;
    work_.hereIndex = -1;
    ownership_->activeSegments(work_.segments);
    labelList cells;
    labelList holder;
    labelList holderCell;
    sampler_->locate(work_.segments.centres, work_.segments.slots, cells);
    exchange_->holders
    (
        *sampler_, work_.segments.centres, work_.segments.slots, cells, holder,
        holderCell
    );
    bool outside = false;
    forAll(holder, k)
    {
        outside = outside || holder[k] < 0;
    }
    if (!returnReduce(outside, orOp<bool>()))
    {
        return;
    }
    // Removed as before a step: by the out-of-mesh policy, each recorded
    work_.found.setSize(holder.size());
    forAll(holder, k)
    {
        work_.found[k] = holder[k] >= 0 ? 1 : 0;
    }
    removeOutOfMesh();
}


// ************************************************************************* //
