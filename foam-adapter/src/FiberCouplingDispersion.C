/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
    FiberCoupling: the cell of each fibre's middle segment (for the
    turbulent dispersion and the two-way drag's cell size) and the turbulent
    fluctuation added to the flow sampled at the fibres' segments.
\*---------------------------------------------------------------------------*/

#include "FiberCoupling.H"
#include "FlowSampler.H"
#include "Time.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::fiberFoam::FiberCoupling::findMiddleCells()
{
    // The cell of each fibre's middle segment as this step's sampling located
    // it here (the owner holds that cell: a fibre whose middle segment moved
    // was handed to the processor holding it, which searches for it)
    std::map<label, label>& middleCell = work_.middleCell;
    middleCell.clear();
    const labelList& cells = sampler_->cells();
    const ActiveSegments& segs = work_.segments;
    forAll(cells, i)
    {
        const label fi = segs.fiberOf[i];
        if
        (
            cells[i] >= 0
         && segs.segmentOf[i] == label(config_.fibers()[fi].params.segments)/2
        )
        {
            middleCell[fi] = cells[i];
        }
    }
}


void Foam::fiberFoam::FiberCoupling::disperse
(
    const scalar dt,
    const labelList& sampleStart
)
{
    if (!dispersion_.active())
    {
        return;
    }
    const std::map<label, label>& middleCell = work_.middleCell;

    std::vector<fiberfoam_segment_state>& states = work_.wallStates;
    cloud_.segmentStates(states);
    DynamicList<TurbulentDispersion::FiberSample>& fibres = work_.dispersed;
    fibres.clear();
    DynamicList<label> locals;
    size_t first = 0;
    while (first < states.size())
    {
        const size_t lf = states[first].fiber;
        size_t end = first;
        while (end < states.size() && states[end].fiber == lf)
        {
            ++end;
        }
        const label n = label(end - first);
        const fiberfoam_segment_state& mid = states[first + size_t(n/2)];
        const label fi = ownership_->globalOf(label(lf));
        const auto known = middleCell.find(fi);
        fibres.append
        (
            TurbulentDispersion::FiberSample
            {
                fi,
                point(mid.position[0], mid.position[1], mid.position[2]),
                vector(mid.velocity[0], mid.velocity[1], mid.velocity[2]),
                work_.U[sampleStart[label(lf)] + n/2],
                known == middleCell.end() ? -1 : known->second
            }
        );
        locals.append(label(lf));
        first = end;
    }
    dispersion_.update
    (
        dt, label(config_.fibers().size()), fibres, work_.fluctuation
    );
    forAll(locals, i)
    {
        const label lf = locals[i];
        for (label s = 0; s < ownership_->segmentsOf(lf); ++s)
        {
            work_.U[sampleStart[lf] + s] += work_.fluctuation[i];
        }
    }
}

// ************************************************************************* //
