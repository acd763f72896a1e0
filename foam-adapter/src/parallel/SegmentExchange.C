/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "SegmentExchange.H"
#include "FlowSampler.H"
#include "PstreamBuffers.H"

#include <chrono>

// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * * //

Foam::fiberFoam::SegmentExchange::SegmentExchange(const fvMesh& mesh)
:
    mesh_(mesh),
    procBounds_(),
    slotProc_(),
    slotCell_(),
    slotTetFace_(),
    slotTetPt_(),
    sendIndex_()
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::fiberFoam::SegmentExchange::prepare()
{
    if (procBounds_.size() == Pstream::nProcs())
    {
        return;
    }
    procBounds_.setSize(Pstream::nProcs());
    boundBox local(mesh_.points(), false);
    local.inflate(1e-6);
    procBounds_[Pstream::myProcNo()] = local;
    Pstream::gatherList(procBounds_);
    Pstream::scatterList(procBounds_);
    sendIndex_.setSize(Pstream::nProcs());
}


void Foam::fiberFoam::SegmentExchange::ask
(
    FlowSampler& sampler,
    const UList<point>& points,
    const labelUList& slots,
    const bool sampled,
    List<vector>& U,
    List<tensor>& gradU,
    labelList& found,
    labelList& holder,
    labelList& remoteCell
)
{
    const label me = Pstream::myProcNo();
    const label nProcs = Pstream::nProcs();
    const label n = points.size();

    holder.setSize(n);
    remoteCell.setSize(n);
    forAll(found, i)
    {
        holder[i] = found[i] > 0 ? me : -1;
        remoteCell[i] = -1;
        if (found[i] > 0)
        {
            // Here now: no other processor to ask next time
            slotProc_[slots[i]] = -1;
        }
    }

    // Round 0: each point to the processor that held it last (its location
    // there as the search's start), or to every processor whose bounds
    // hold it. Round 1: points that the processor of round 0 no longer
    // held, to the other processors whose bounds hold them.
    boolList askedAll;
    askedAll.setSize(n);
    askedAll = false;
    labelList lastProc(n, -1);
    forAll(points, i)
    {
        lastProc[i] = slotProc_[slots[i]];
    }
    for (label round = 0; round < 2; ++round)
    {
        for (DynamicList<label>& l : sendIndex_)
        {
            l.clear();
        }
        label nAsked = 0;
        forAll(points, i)
        {
            if (found[i] > 0 || (round == 1 && askedAll[i]))
            {
                continue;
            }
            const point& p = points[i];
            const label last = lastProc[i];
            if
            (
                round == 0
             && last >= 0 && last != me && last < nProcs
             && procBounds_[last].contains(p)
            )
            {
                sendIndex_[last].append(i);
                ++nAsked;
                continue;
            }
            for (label q = 0; q < nProcs; ++q)
            {
                if
                (
                    q != me && procBounds_[q].contains(p)
                 && !(round == 1 && q == last)
                )
                {
                    sendIndex_[q].append(i);
                    ++nAsked;
                }
            }
            askedAll[i] = true;
        }
        if (round == 1 && !returnReduce(nAsked > 0, orOp<bool>()))
        {
            break;
        }

        // The questions: points and where to start searching
        PstreamBuffers questions(Pstream::commsTypes::nonBlocking);
        for (label q = 0; q < nProcs; ++q)
        {
            const DynamicList<label>& idx = sendIndex_[q];
            if (q == me || idx.empty())
            {
                continue;
            }
            List<point> pts(idx.size());
            labelList cells(idx.size(), -1);
            labelList faces(idx.size(), -1);
            labelList tetPts(idx.size(), -1);
            forAll(idx, k)
            {
                const label i = idx[k];
                const label slot = slots[i];
                pts[k] = points[i];
                if (slotProc_[slot] == q)
                {
                    cells[k] = slotCell_[slot];
                    faces[k] = slotTetFace_[slot];
                    tetPts[k] = slotTetPt_[slot];
                }
            }
            UOPstream os(q, questions);
            os << pts << cells << faces << tetPts;
        }
        labelList recvSizes;
        questions.finishedSends(recvSizes);

        // The answers: which of the points are here, where, and the flow
        PstreamBuffers answers(Pstream::commsTypes::nonBlocking);
        for (label q = 0; q < nProcs; ++q)
        {
            if (q == me || recvSizes[q] == 0)
            {
                continue;
            }
            List<point> pts;
            labelList cells;
            labelList faces;
            labelList tetPts;
            {
                UIPstream is(q, questions);
                is >> pts >> cells >> faces >> tetPts;
            }
            List<vector> Uq;
            List<tensor> gradUq;
            sampler.answer(pts, cells, faces, tetPts, Uq, gradUq);

            label nHere = 0;
            forAll(cells, k)
            {
                if (cells[k] >= 0)
                {
                    ++nHere;
                }
            }
            labelList which(nHere);
            labelList hereCells(nHere);
            labelList hereFaces(nHere);
            labelList herePts(nHere);
            List<vector> hereU(sampled ? nHere : 0);
            List<tensor> hereGradU(sampled ? nHere : 0);
            nHere = 0;
            forAll(cells, k)
            {
                if (cells[k] < 0)
                {
                    continue;
                }
                which[nHere] = k;
                hereCells[nHere] = cells[k];
                hereFaces[nHere] = faces[k];
                herePts[nHere] = tetPts[k];
                if (sampled)
                {
                    hereU[nHere] = Uq[k];
                    hereGradU[nHere] = gradUq[k];
                }
                ++nHere;
            }
            UOPstream os(q, answers);
            os << which << hereCells << hereFaces << herePts << hereU
               << hereGradU;
        }
        answers.finishedSends(recvSizes);

        // Forget the hint of every point asked; set again from the answers
        for (label q = 0; q < nProcs; ++q)
        {
            for (const label i : sendIndex_[q])
            {
                if (slotProc_[slots[i]] == q)
                {
                    slotProc_[slots[i]] = -1;
                }
            }
        }
        for (label q = 0; q < nProcs; ++q)
        {
            if (q == me || recvSizes[q] == 0)
            {
                continue;
            }
            labelList which;
            labelList cells;
            labelList faces;
            labelList tetPts;
            List<vector> Uq;
            List<tensor> gradUq;
            {
                UIPstream is(q, answers);
                is >> which >> cells >> faces >> tetPts >> Uq >> gradUq;
            }
            const DynamicList<label>& idx = sendIndex_[q];
            forAll(which, k)
            {
                const label i = idx[which[k]];
                const label slot = slots[i];
                if (sampled)
                {
                    // Summed here, divided by the count below
                    if (found[i] == 0)
                    {
                        U[i] = Zero;
                        gradU[i] = Zero;
                    }
                    U[i] += Uq[k];
                    gradU[i] += gradUq[k];
                }
                ++found[i];
                if (holder[i] < 0 || q < holder[i])
                {
                    holder[i] = q;
                    remoteCell[i] = cells[k];
                    slotProc_[slot] = q;
                    slotCell_[slot] = cells[k];
                    slotTetFace_[slot] = faces[k];
                    slotTetPt_[slot] = tetPts[k];
                }
            }
        }
    }

    if (sampled)
    {
        forAll(found, i)
        {
            if (found[i] > 1)
            {
                U[i] /= scalar(found[i]);
                gradU[i] /= scalar(found[i]);
            }
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fiberFoam::SegmentExchange::reserveSlots(const label nSlots)
{
    if (nSlots > slotProc_.size())
    {
        slotProc_.setSize(nSlots, -1);
        slotCell_.setSize(nSlots, -1);
        slotTetFace_.setSize(nSlots, -1);
        slotTetPt_.setSize(nSlots, -1);
    }
}


void Foam::fiberFoam::SegmentExchange::resetSlots
(
    const label start,
    const label n
)
{
    reserveSlots(start + n);
    for (label slot = start; slot < start + n; ++slot)
    {
        slotProc_[slot] = -1;
        slotCell_[slot] = -1;
        slotTetFace_[slot] = -1;
        slotTetPt_[slot] = -1;
    }
}


void Foam::fiberFoam::SegmentExchange::complete
(
    FlowSampler& sampler,
    const UList<point>& points,
    const labelUList& slots,
    List<vector>& U,
    List<tensor>& gradU,
    labelList& found,
    labelList& holder
)
{
    if (!Pstream::parRun())
    {
        holder.setSize(found.size());
        forAll(found, i)
        {
            holder[i] = found[i] > 0 ? 0 : -1;
        }
        return;
    }
    const auto t0 = std::chrono::steady_clock::now();
    prepare();
    labelList remoteCell;
    ask(sampler, points, slots, true, U, gradU, found, holder, remoteCell);
    sampler.addExchangeTime
    (
        std::chrono::duration<double>
        (
            std::chrono::steady_clock::now() - t0
        ).count()
    );
}


void Foam::fiberFoam::SegmentExchange::holders
(
    FlowSampler& sampler,
    const UList<point>& points,
    const labelUList& slots,
    const labelUList& localCells,
    labelList& holder,
    labelList& holderCell
)
{
    labelList found(localCells.size());
    forAll(localCells, i)
    {
        found[i] = localCells[i] >= 0 ? 1 : 0;
    }
    if (!Pstream::parRun())
    {
        holder.setSize(found.size());
        holderCell.setSize(found.size());
        forAll(found, i)
        {
            holder[i] = found[i] > 0 ? 0 : -1;
            holderCell[i] = localCells[i];
        }
        return;
    }
    prepare();
    List<vector> U;
    List<tensor> gradU;
    ask(sampler, points, slots, false, U, gradU, found, holder, holderCell);
    forAll(localCells, i)
    {
        if (localCells[i] >= 0)
        {
            holderCell[i] = localCells[i];
        }
    }
}


// ************************************************************************* //
