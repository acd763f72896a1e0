/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "PointValueRule.H"
#include "emptyPolyPatch.H"
#include "syncTools.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

bool Foam::fiberFoam::setsPointValues(const fvMesh& mesh, const label facei)
{
    if (mesh.isInternalFace(facei))
    {
        return false;
    }
    const polyBoundaryMesh& patches = mesh.boundaryMesh();
    const polyPatch& pp = patches[patches.whichPatch(facei)];
    return !pp.coupled() && !isA<emptyPolyPatch>(pp);
}


Foam::boolList Foam::fiberFoam::pointsFromFaces
(
    const fvMesh& mesh,
    const labelList& points
)
{
    const labelListList& pointFaces = mesh.pointFaces();
    labelList onFaces(points.size(), 0);
    forAll(points, i)
    {
        for (const label facei : pointFaces[points[i]])
        {
            if (setsPointValues(mesh, facei))
            {
                onFaces[i] = 1;
                break;
            }
        }
    }
    syncTools::syncPointList(mesh, points, onFaces, maxEqOp<label>(), label(0));
    boolList fromFaces(points.size());
    forAll(points, i)
    {
        fromFaces[i] = onFaces[i] > 0;
    }
    return fromFaces;
}


// ************************************************************************* //
