/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
    FiberCoupling: the fibres at the mesh's boundary: those that left
    it (removed by the out-of-mesh policy), those that touch a wall in a step
    (their contacts resolved by the core), and those held stuck to walls.
\*---------------------------------------------------------------------------*/

#include "FiberCoupling.H"
#include "FlowSampler.H"
#include "SegmentExchange.H"
#include "Time.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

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
        const label fi = work_.segments.fiberOf[i];
        const label lf = work_.segments.localOf[i];
        // The segment's centre as the fibre carries it (unwrapped)
        const std::vector<double>& c = work_.segments.coordinates;
        const point p(c[3*i], c[3*i + 1], c[3*i + 2]);
        if (config_.outOfMeshPolicy() == OutOfMeshPolicy::fatal)
        {
            if (writer_)
            {
                writer_->flushSeries();
            }
            FatalErrorInFunction
                << "fiberCloud " << name_ << ": segment " << work_.segments.segmentOf[i]
                << " of fibre " << fi << " (" << specs[fi].name << ") is"
                << " outside the mesh at position " << p
                << ", time " << mesh_.time().timeName() << nl
                << "    (outOfMeshPolicy fatal; with 'remove' the fibre is"
                << " removed and the run goes on)" << exit(FatalError);
        }
        if (ownership_->globalOf(lf) == fi)
        {
            removals.append(fi);
            removals.append(work_.segments.segmentOf[i]);
            removals.append(p.x());
            removals.append(p.y());
            removals.append(p.z());
            ownership_->release(lf);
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
    if (all.empty())
    {
        return;
    }
    // The patch each fibre left through (collective)
    pointField where(all.size()/5);
    forAll(where, r)
    {
        where[r] = point(all[5*r + 2], all[5*r + 3], all[5*r + 4]);
    }
    const labelList patches = exits_.patchesOf(where);
    for (label k = 0; k + 5 <= all.size(); k += 5)
    {
        const label fi = label(all[k]);
        const label segment = label(all[k + 1]);
        const point p(all[k + 2], all[k + 3], all[k + 4]);
        const label patchi = patches[k/5];
        // The first warned about; the others counted in the log at the
        // write times (a line each floods the log)
        if (!watch_.removalWarned)
        {
            watch_.removalWarned = true;
            WarningInFunction
                << "fiberCloud " << name_ << ": fibre " << fi << " ("
                << specs[fi].name << ") left the mesh (segment " << segment
                << " at " << p << " through patch " << exits_.name(patchi)
                << ", time " << mesh_.time().timeName()
                << "): removed. Further removals are counted in the log at"
                << " the write times; each is in escaped.dat" << endl;
        }
        ++watch_.removedSinceWrite;
        ++watch_.removedInAll;
        ++watch_.leftThrough[patchi];
        if (injection_)
        {
            injection_->noteRemoval(fi, patchi < 0 ? word::null : exits_.name(patchi));
        }
        writer_->recordRemoval(fi, specs[fi].name, segment, p, exits_.name(patchi));
    }
}


void Foam::fiberFoam::FiberCoupling::touchWalls()
{
    if (!interaction_.anyWalls())
    {
        return;
    }
    std::vector<fiberfoam_segment_state>& states = work_.wallStates;
    cloud_.segmentStates(states);
    DynamicList<WallContacts::Contact>& found = work_.wallContacts;
    walls_.find(states, config_.fiberDeltaT(mesh_.time().deltaTValue()), found);

    // Per fibre (the core's local index) its contacts, in the order found
    DynamicList<scalar> newlyStuck;
    std::vector<fiberfoam_wall_contact> contacts;
    label k = 0;
    while (k < found.size())
    {
        const size_t lf = states[found[k].state].fiber;
        contacts.clear();
        label stickState = -1;
        scalar stickDepth = -1;
        for (; k < found.size() && states[found[k].state].fiber == lf; ++k)
        {
            const WallContacts::Contact& c = found[k];
            const PatchInteraction::Rule& rule = interaction_.rule(c.patch);
            fiberfoam_wall_contact w = fiberfoam_wall_contact();
            w.segment = states[c.state].segment;
            w.offset = c.offset;
            for (direction d = 0; d < vector::nComponents; ++d)
            {
                w.normal[d] = c.normal[d];
            }
            w.depth = c.depth;
            w.restitution = rule.e;
            w.friction = rule.mu;
            contacts.push_back(w);
            ++watch_.contactsSinceWrite[c.patch];
            if (rule.kind == PatchInteraction::Kind::stick && c.depth > stickDepth)
            {
                stickDepth = c.depth;
                stickState = c.state;
            }
        }
        cloud_.resolveWallContacts(lf, contacts);
        if (stickState >= 0)
        {
            const label segment = label(states[stickState].segment);
            if (cloud_.stickFiber(lf, size_t(segment)))
            {
                newlyStuck.append(ownership_->globalOf(label(lf)));
                newlyStuck.append(segment);
            }
        }
    }

    // Announced on every processor: a fibre handed on stays stuck, and the
    // restart properties list them all
    scalarList all(newlyStuck);
    if (Pstream::parRun())
    {
        all = onMaster(newlyStuck);
        Pstream::scatter(all);
    }
    for (label i = 0; i + 2 <= all.size(); i += 2)
    {
        stuck_[label(all[i])] = label(all[i + 1]);
        ++watch_.stuckInAll;
    }
    if (!all.empty())
    {
        labelList pairs;
        for (const auto& fs : stuck_)
        {
            pairs.append(fs.first);
            pairs.append(fs.second);
        }
        writer_->setStuck(pairs);
    }
}


void Foam::fiberFoam::FiberCoupling::holdStuck()
{
    for (label lf = 0; lf < ownership_->size() && !stuck_.empty(); ++lf)
    {
        const auto it = stuck_.find(ownership_->globalOf(lf));
        if (it != stuck_.end())
        {
            cloud_.stickFiber(size_t(lf), size_t(it->second));
        }
    }
}

// ************************************************************************* //
