/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "ExitPatches.H"
#include "coupledPolyPatch.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fiberFoam::ExitPatches::ExitPatches(const fvMesh& mesh)
:
    mesh_(mesh),
    search_()
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::fiberFoam::ExitPatches::build()
{
    DynamicList<label> faces;
    for (const polyPatch& pp : mesh_.boundaryMesh())
    {
        if (isA<coupledPolyPatch>(pp))
        {
            continue;
        }
        forAll(pp, i)
        {
            faces.append(pp.start() + i);
        }
    }
    search_.reset(new BoundaryFaceSearch(mesh_, faces));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::labelList Foam::fiberFoam::ExitPatches::patchesOf
(
    const UList<point>& points
)
{
    if (!search_)
    {
        build();
    }
    // This processor's nearest face of each point: its distance and patch;
    // the nearest over every processor wins
    const scalar far = GREAT;
    scalarList distance(points.size(), far);
    labelList patch(points.size(), -1);
    forAll(points, i)
    {
        point where;
        const label facei = search_->nearest(points[i], far, where);
        if (facei >= 0)
        {
            distance[i] = mag(where - points[i]);
            patch[i] = mesh_.boundaryMesh().whichPatch(facei);
        }
    }
    scalarList nearest(distance);
    Pstream::listCombineGather(nearest, minEqOp<scalar>());
    Pstream::listCombineScatter(nearest);
    // Of the processors at that distance, the lowest patch index
    forAll(patch, i)
    {
        if (distance[i] != nearest[i])
        {
            patch[i] = labelMax;
        }
        else if (patch[i] < 0)
        {
            patch[i] = labelMax;
        }
    }
    Pstream::listCombineGather(patch, minEqOp<label>());
    Pstream::listCombineScatter(patch);
    forAll(patch, i)
    {
        if (patch[i] == labelMax)
        {
            patch[i] = -1;
        }
    }
    return patch;
}


Foam::word Foam::fiberFoam::ExitPatches::name(const label patchi) const
{
    return patchi < 0 ? word("none") : mesh_.boundaryMesh()[patchi].name();
}


// ************************************************************************* //
