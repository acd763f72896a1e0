/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "BoundaryFaceSearch.H"
#include "CellSearch.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fiberFoam::BoundaryFaceSearch::BoundaryFaceSearch
(
    const polyMesh& mesh,
    const labelList& faces
)
:
    faces_(faces),
    tree_
    (
        treeDataFace(false, mesh, faces_),
        searchCube(mesh),
        8,      // maximum levels
        10,     // faces per leaf before it is split
        3.0     // duplicity
    )
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::fiberFoam::BoundaryFaceSearch::nearest
(
    const point& p,
    const scalar reach,
    point& where
) const
{
    if (faces_.empty())
    {
        return -1;
    }
    const pointIndexHit hit = tree_.findNearest(p, sqr(reach));
    if (!hit.hit())
    {
        return -1;
    }
    where = hit.hitPoint();
    return faces_[hit.index()];
}


// ************************************************************************* //
