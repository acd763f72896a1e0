/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "ExitPatches.H"
#include "coupledPolyPatch.H"
#include "emptyPolyPatch.H"
#include "treeBoundBox.H"
#include "Random.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fiberFoam::ExitPatches::ExitPatches(const fvMesh& mesh)
:
    mesh_(mesh),
    faces_(),
    tree_()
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
    faces_.transfer(faces);

    // As meshSearch builds its boundary tree: the mesh's bounding box,
    // slightly enlarged and extended so that no point is on its faces
    Random rndGen(123456);
    treeBoundBox overall(mesh_.points());
    overall = overall.extend(rndGen, 1e-4);
    overall.min() -= point::uniform(ROOTVSMALL);
    overall.max() += point::uniform(ROOTVSMALL);
    // A cube: a two-dimensional mesh's box is flat, and its boundary faces,
    // which span the thin direction, would be copied into both halves of
    // every split across it, stopping the refinement (duplicity) at a few
    // hundred faces a leaf
    const point mid = overall.midpoint();
    const scalar half = 0.5*cmptMax(overall.span());
    overall = treeBoundBox(mid - point::uniform(half), mid + point::uniform(half));
    tree_.reset
    (
        new indexedOctree<treeDataFace>
        (
            treeDataFace(false, mesh_, faces_),
            overall,
            8,      // maximum levels
            10,     // faces per leaf before it is split
            3.0     // duplicity
        )
    );
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::labelList Foam::fiberFoam::ExitPatches::patchesOf
(
    const UList<point>& points
)
{
    if (!tree_)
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
        if (faces_.empty())
        {
            continue;
        }
        const pointIndexHit hit = tree_->findNearest(points[i], sqr(far));
        if (hit.hit())
        {
            distance[i] = mag(hit.hitPoint() - points[i]);
            patch[i] = mesh_.boundaryMesh().whichPatch(faces_[hit.index()]);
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
