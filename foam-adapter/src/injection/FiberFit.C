/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "FiberFit.H"
#include "CoreCloud.H"
#include "PeriodicImages.H"
#include "CellSearch.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::boolList Foam::fiberFoam::whollyInside
(
    CellSearch& cells,
    const PeriodicImages& images,
    const fiberfoam_cloud_params& cloudParams,
    const std::vector<fiberfoam_fiber_params>& candidates,
    const std::function<std::string(const label)>& what,
    const dictionary& dict
)
{
    const label n = label(candidates.size());
    boolList fits(n, true);
    if (n == 0)
    {
        return fits;
    }
    // Each candidate built by the core, one at a time in the place of the
    // last; its segment centres and ends at their periodic images
    CoreCloud scratch(cloudParams);
    std::vector<fiberfoam_segment_state> states;
    DynamicList<point> points;
    labelList start(n + 1, 0);
    for (label i = 0; i < n; ++i)
    {
        const std::string name = what(i);
        if (i > 0)
        {
            scratch.deactivateFiber(0);
            scratch.replaceFiber(0, candidates[size_t(i)], name.c_str(), &dict);
        }
        else
        {
            scratch.addFiber(candidates[0], name.c_str(), &dict);
        }
        scratch.segmentStates(states);
        for (const fiberfoam_segment_state& st : states)
        {
            const vector axis(st.frame[2], st.frame[5], st.frame[8]);
            const point centre(st.position[0], st.position[1], st.position[2]);
            points.append(images.image(centre));
            points.append(images.image(centre - 0.5*st.length*axis));
            points.append(images.image(centre + 0.5*st.length*axis));
        }
        start[i + 1] = points.size();
    }
    labelList found(points.size(), 0);
    forAll(points, j)
    {
        found[j] = cells.findCell(points[j]) >= 0 ? 1 : 0;
    }
    Pstream::listCombineGather(found, maxEqOp<label>());
    Pstream::listCombineScatter(found);
    for (label i = 0; i < n; ++i)
    {
        for (label j = start[i]; j < start[i + 1]; ++j)
        {
            if (!found[j])
            {
                fits[i] = false;
                break;
            }
        }
    }
    return fits;
}


Foam::fiberFoam::PointProbe Foam::fiberFoam::probePoints
(
    CellSearch& search,
    const PeriodicImages& images,
    const UList<point>& points,
    const volVectorField* U,
    const std::function<bool(const label)>& inZone
)
{
    const label n = points.size();
    const label me = Pstream::myProcNo();
    labelList cells(n, -1);
    labelList finder(n, labelMax);
    forAll(points, i)
    {
        cells[i] = search.findCell(images.image(points[i]));
        if (cells[i] >= 0)
        {
            finder[i] = me;
        }
    }
    Pstream::listCombineGather(finder, minEqOp<label>());
    Pstream::listCombineScatter(finder);

    PointProbe probe;
    probe.found.setSize(n, false);
    probe.U.setSize(n, Zero);
    probe.inZone.setSize(n, false);
    labelList zone(n, 0);
    forAll(points, i)
    {
        probe.found[i] = finder[i] != labelMax;
        if (finder[i] == me)
        {
            if (U)
            {
                probe.U[i] = (*U)[cells[i]];
            }
            if (inZone && inZone(cells[i]))
            {
                zone[i] = 1;
            }
        }
    }
    // From the one processor that holds each point: sums of zeros and one
    // value, exact
    Pstream::listCombineGather(probe.U, plusEqOp<vector>());
    Pstream::listCombineScatter(probe.U);
    Pstream::listCombineGather(zone, maxEqOp<label>());
    Pstream::listCombineScatter(zone);
    forAll(zone, i)
    {
        probe.inZone[i] = zone[i] != 0;
    }
    return probe;
}


// ************************************************************************* //
