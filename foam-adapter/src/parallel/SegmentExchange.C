/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "SegmentExchange.H"
#include "FlowSampler.H"
#include "PstreamBuffers.H"
#include "SegmentRoutes.H"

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
    sendIndex_(),
    routes_()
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

        // The questions: points and where to start searching (the location
        // the processor asked gave the segment last time)
        List<DynamicList<label>>& to = routes_.clear();
        for (label q = 0; q < nProcs; ++q)
        {
            if (q != me)
            {
                to[q] = sendIndex_[q];
            }
        }
        const label questionWidth = 6;
        const List<scalarList> questions = routes_.send
        (
            questionWidth,
            [&](const label q, const label i, DynamicList<scalar>& out)
            {
                const label slot = slots[i];
                const point& p = points[i];
                out.append(p.x());
                out.append(p.y());
                out.append(p.z());
                // The hint only for the processor that gave it
                const bool hinted = slotProc_[slot] == q;
                out.append(hinted ? slotCell_[slot] : -1);
                out.append(hinted ? slotTetFace_[slot] : -1);
                out.append(hinted ? slotTetPt_[slot] : -1);
            }
        );

        // The answers: whether each point is here, where, and the flow
        const label answerWidth = sampled ? 16 : 4;
        List<DynamicList<scalar>> replies(nProcs);
        for (label q = 0; q < nProcs; ++q)
        {
            const scalarList& in = questions[q];
            const label n = in.size()/questionWidth;
            if (q == me || n == 0)
            {
                continue;
            }
            List<point> pts(n);
            labelList cells(n);
            labelList faces(n);
            labelList tetPts(n);
            for (label k = 0; k < n; ++k)
            {
                const scalar* v = &in[questionWidth*k];
                pts[k] = point(v[0], v[1], v[2]);
                cells[k] = label(v[3]);
                faces[k] = label(v[4]);
                tetPts[k] = label(v[5]);
            }
            List<vector> Uq;
            List<tensor> gradUq;
            sampler.answer(pts, cells, faces, tetPts, Uq, gradUq);

            DynamicList<scalar>& out = replies[q];
            out.reserve(answerWidth*n);
            for (label k = 0; k < n; ++k)
            {
                out.append(cells[k]);
                out.append(faces[k]);
                out.append(tetPts[k]);
                out.append(cells[k] >= 0 ? 1 : 0);
                if (sampled)
                {
                    for (direction c = 0; c < vector::nComponents; ++c)
                    {
                        out.append(Uq[k][c]);
                    }
                    for (direction c = 0; c < tensor::nComponents; ++c)
                    {
                        out.append(gradUq[k][c]);
                    }
                }
            }
        }
        const List<scalarList> answers = routes_.reply(replies, answerWidth);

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
            if (q == me)
            {
                continue;
            }
            const scalarList& in = answers[q];
            const DynamicList<label>& idx = routes_.to(q);
            for (label k = 0; answerWidth*k < in.size(); ++k)
            {
                const scalar* v = &in[answerWidth*k];
                if (v[3] == 0)
                {
                    continue;
                }
                const label i = idx[k];
                const label slot = slots[i];
                if (sampled)
                {
                    // Summed here, divided by the count below
                    if (found[i] == 0)
                    {
                        U[i] = Zero;
                        gradU[i] = Zero;
                    }
                    U[i] += vector(v[4], v[5], v[6]);
                    gradU[i] += tensor
                    (
                        v[7], v[8], v[9], v[10], v[11], v[12], v[13], v[14],
                        v[15]
                    );
                }
                ++found[i];
                if (holder[i] < 0 || q < holder[i])
                {
                    holder[i] = q;
                    remoteCell[i] = label(v[0]);
                    slotProc_[slot] = q;
                    slotCell_[slot] = label(v[0]);
                    slotTetFace_[slot] = label(v[1]);
                    slotTetPt_[slot] = label(v[2]);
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
