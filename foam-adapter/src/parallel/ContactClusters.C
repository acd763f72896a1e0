/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "ContactClusters.H"
#include "Pstream.H"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

namespace
{

//- Per segment gathered: its fibre, its index, its fibre's owner by the
//  middle segment, the box's min and max
constexpr Foam::label boxValues = 9;

//- The root of i, halving the path on the way
Foam::label findRoot(std::vector<Foam::label>& parent, Foam::label i)
{
    while (parent[i] != i)
    {
        parent[i] = parent[parent[i]];
        i = parent[i];
    }
    return i;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * * //

Foam::fiberFoam::ContactClusters::ContactClusters(const double* period)
:
    period_(Zero),
    halo_(0),
    joined_(0),
    largest_(0)
{
    if (period)
    {
        period_ = vector(period[0], period[1], period[2]);
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

bool Foam::fiberFoam::ContactClusters::near
(
    const boundBox& a,
    const boundBox& b
) const
{
    const vector ca = a.midpoint();
    const vector cb = b.midpoint();
    const vector ha = 0.5*a.span();
    const vector hb = 0.5*b.span();
    for (direction k = 0; k < vector::nComponents; ++k)
    {
        scalar gap = ca[k] - cb[k];
        const scalar reach = ha[k] + hb[k] + halo_;
        if (period_[k] > 0)
        {
            if (reach >= 0.5*period_[k])
            {
                continue;
            }
            gap -= period_[k]*std::round(gap/period_[k]);
        }
        if (std::abs(gap) > reach)
        {
            return false;
        }
    }
    return true;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fiberFoam::ContactClusters::steppers
(
    const FiberOwnership& ownership,
    const ActiveSegments& segments,
    const std::vector<fiberfoam_segment_state>& states,
    const UList<vector>& U,
    const UList<tensor>& gradU,
    const labelUList& holder,
    const scalar dt,
    labelList& stepper
)
{
    const label me = Pstream::myProcNo();
    const label nLocal = ownership.size();
    scalar diameter = 0;
    for (const fiberfoam_segment_state& s : states)
    {
        diameter = max(diameter, s.diameter);
    }
    halo_ = 2*returnReduce(diameter, maxOp<scalar>());

    // This processor's fibres' owners by their middle segments
    labelList owner(nLocal, me);
    forAll(segments.localOf, k)
    {
        const label lf = segments.localOf[k];
        if
        (
            ownership.globalOf(lf) == segments.fiberOf[k]
         && segments.segmentOf[k] == ownership.middleSegment(segments.fiberOf[k])
        )
        {
            owner[lf] = holder[k] >= 0 ? holder[k] : me;
        }
    }
    // Each segment's box: its ends now and where the sampled flow carries
    // them, widened by its radius and half the halo
    List<scalarList> gathered(Pstream::nProcs());
    {
        DynamicList<scalar> mine;
        forAll(segments.localOf, k)
        {
            const label lf = segments.localOf[k];
            if (ownership.globalOf(lf) != segments.fiberOf[k])
            {
                continue;
            }
            const fiberfoam_segment_state& s = states[k];
            const vector c(s.position[0], s.position[1], s.position[2]);
            const vector a =
                0.5*s.length*vector(s.frame[2], s.frame[5], s.frame[8]);
            // grad(U)_ij = dU_j/dx_i: the velocity's change along a is a & gradU
            const vector da = a & gradU[k];
            boundBox box(boundBox::invertedBox);
            for (const scalar sign : {-1.0, 1.0})
            {
                const point now = c + sign*a;
                box.add(now);
                box.add(now + (U[k] + sign*da)*dt);
            }
            const vector widen = vector::uniform(0.5*s.diameter + 0.5*halo_);
            mine.append(segments.fiberOf[k]);
            mine.append(segments.segmentOf[k]);
            mine.append(owner[lf]);
            for (direction c = 0; c < vector::nComponents; ++c)
            {
                mine.append(box.min()[c] - widen[c]);
            }
            for (direction c = 0; c < vector::nComponents; ++c)
            {
                mine.append(box.max()[c] + widen[c]);
            }
        }
        gathered[me] = scalarList(mine);
    }
    Pstream::gatherList(gathered);
    Pstream::scatterList(gathered);

    // Every segment's box, in processor order: each fibre's contiguous, in
    // segment order
    std::vector<label> fiber;
    std::vector<label> natural;
    std::vector<boundBox> boxes;
    for (const scalarList& in : gathered)
    {
        for (label k = 0; k + boxValues <= in.size(); k += boxValues)
        {
            fiber.push_back(label(in[k]));
            natural.push_back(label(in[k + 2]));
            boxes.emplace_back
            (
                point(in[k + 3], in[k + 4], in[k + 5]),
                point(in[k + 6], in[k + 7], in[k + 8])
            );
        }
    }
    const label n = label(fiber.size());
    label nFibers = 0;
    for (const label f : fiber)
    {
        nFibers = max(nFibers, f + 1);
    }
    boxStart_.assign(size_t(nFibers), -1);
    stepper_.assign(size_t(nFibers), -1);
    for (label i = 0; i < n; ++i)
    {
        if (boxStart_[fiber[i]] < 0)
        {
            boxStart_[fiber[i]] = i;
        }
    }

    // Near pairs by a cell list: cells at least as wide as the widest box
    // and the halo, so that near boxes are in neighbouring cells
    scalar width = halo_;
    for (const boundBox& b : boxes)
    {
        width = max(width, cmptMax(b.span()) + halo_);
    }
    std::array<label, 3> cells{{0, 0, 0}};
    vector cell(vector::uniform(width));
    for (direction k = 0; k < vector::nComponents; ++k)
    {
        if (period_[k] > 0)
        {
            cells[k] = max(label(1), label(std::floor(period_[k]/width)));
            cell[k] = period_[k]/cells[k];
        }
    }
    auto cellOf = [&](const point& p)
    {
        std::array<label, 3> at;
        for (direction k = 0; k < vector::nComponents; ++k)
        {
            label i = label(std::floor(p[k]/cell[k]));
            if (cells[k] > 0)
            {
                i = ((i % cells[k]) + cells[k]) % cells[k];
            }
            at[k] = i;
        }
        return at;
    };
    std::map<std::array<label, 3>, std::vector<label>> grid;
    for (label i = 0; i < n; ++i)
    {
        grid[cellOf(boxes[i].midpoint())].push_back(i);
    }
    // A fibre's segments are one: each joined to its first
    std::vector<label> parent(static_cast<size_t>(n));
    for (label i = 0; i < n; ++i)
    {
        parent[i] = boxStart_[fiber[i]];
    }
    for (const auto& entry : grid)
    {
        std::set<std::array<label, 3>> around;
        for (label dx = -1; dx <= 1; ++dx)
        for (label dy = -1; dy <= 1; ++dy)
        for (label dz = -1; dz <= 1; ++dz)
        {
            std::array<label, 3> at = entry.first;
            const label d[3] = {dx, dy, dz};
            for (direction k = 0; k < vector::nComponents; ++k)
            {
                at[k] += d[k];
                if (cells[k] > 0)
                {
                    at[k] = ((at[k] % cells[k]) + cells[k]) % cells[k];
                }
            }
            around.insert(at);
        }
        for (const std::array<label, 3>& at : around)
        {
            const auto other = grid.find(at);
            if (other == grid.end())
            {
                continue;
            }
            for (const label i : entry.second)
            {
                for (const label j : other->second)
                {
                    if (i < j && near(boxes[i], boxes[j]))
                    {
                        parent[findRoot(parent, i)] = findRoot(parent, j);
                    }
                }
            }
        }
    }

    // Each cluster to the owner of its fibre of the smallest index
    std::vector<label> first(static_cast<size_t>(n), -1);
    std::vector<label> members(static_cast<size_t>(n), 0);
    for (label i = 0; i < n; ++i)
    {
        const label r = findRoot(parent, i);
        if (first[r] < 0 || fiber[i] < fiber[first[r]])
        {
            first[r] = i;
        }
        members[r] += boxStart_[fiber[i]] == i;
    }
    joined_ = 0;
    largest_ = 0;
    for (label i = 0; i < n; ++i)
    {
        const label r = findRoot(parent, i);
        stepper_[fiber[i]] = natural[first[r]];
        if (r == i)
        {
            joined_ += members[r] > 1;
            largest_ = max(largest_, members[r]);
        }
    }
    segmentBoxes_ = std::move(boxes);

    stepper.setSize(nLocal);
    for (label lf = 0; lf < nLocal; ++lf)
    {
        const label f = ownership.globalOf(lf);
        stepper[lf] = f >= 0 && f < nFibers && stepper_[f] >= 0 ? stepper_[f] : me;
    }
}


void Foam::fiberFoam::ContactClusters::checkStayed
(
    const FiberOwnership& ownership,
    const std::vector<fiberfoam_segment_state>& states,
    const scalar time
) const
{
    for (const fiberfoam_segment_state& s : states)
    {
        const label f = ownership.globalOf(label(s.fiber));
        if (f < 0 || f >= label(boxStart_.size()) || boxStart_[f] < 0)
        {
            continue;
        }
        const vector c(s.position[0], s.position[1], s.position[2]);
        const vector a =
            0.5*s.length*vector(s.frame[2], s.frame[5], s.frame[8]);
        const scalar r = 0.5*s.diameter;
        const boundBox& b = segmentBoxes_[boxStart_[f] + label(s.segment)];
        for (const point& end : {c - a, c + a})
        {
            const vector below = b.min() - (end - vector::uniform(r));
            const vector above = (end + vector::uniform(r)) - b.max();
            const scalar out = max(cmptMax(below), cmptMax(above));
            if (out > 0)
            {
                FatalErrorInFunction
                    << "contacts in a decomposed run: fibre " << f
                    << " (segment " << label(s.segment) << ") moved " << out
                    << " m beyond the box it was given for the step that"
                    << " ended at t = " << time << " (the flow's motion plus"
                    << " half the halo, " << 0.5*halo_ << " m): a contact"
                    << " with a fibre stepped by another processor could"
                    << " have been missed." << nl
                    << "    Take a shorter deltaT (or fiberDeltaT)"
                    << exit(FatalError);
            }
        }
    }
}


Foam::label Foam::fiberFoam::ContactClusters::stepperOf(const label fiber) const
{
    return fiber >= 0 && fiber < label(stepper_.size()) ? stepper_[fiber] : -1;
}


// ************************************************************************* //
