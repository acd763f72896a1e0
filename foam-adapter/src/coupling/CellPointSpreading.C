/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "CellPointSpreading.H"
#include "PointValueRule.H"
#include "globalMeshData.H"
#include "pointConstraints.H"
#include "pointFields.H"
#include "syncTools.H"

// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * * //

Foam::fiberFoam::CellPointSpreading::CellPointSpreading(const fvMesh& mesh)
:
    mesh_(mesh),
    start_(mesh.nPoints() + 1, 0),
    cells_(),
    weights_(),
    coupledPoints_(mesh.globalData().coupledPatch().meshPoints()),
    sync_(false)
{
    const pointField& points = mesh.points();
    const labelList& owner = mesh.faceOwner();

    // Which points take face values (sampling/PointValueRule: the rule of
    // volPointInterpolation, which the sampling's coupled point values
    // follow, over every copy of a coupled point)
    const boolList fromFaces = pointsFromFaces(mesh, identity(mesh.nPoints()));

    // The weights of each point and their sums (this copy's)
    DynamicList<label> cells(8*mesh.nPoints());
    DynamicList<scalar> weights(8*mesh.nPoints());
    scalarField sumWeights(mesh.nPoints(), Zero);
    forAll(points, pointi)
    {
        start_[pointi] = cells.size();
        visitPointSources
        (
            mesh, pointi, fromFaces[pointi],
            [&](const label source, const scalar w)
            {
                cells.append(fromFaces[pointi] ? owner[source] : source);
                weights.append(w);
                sumWeights[pointi] += w;
            }
        );
    }
    start_[mesh.nPoints()] = cells.size();

    // Coupled points: the sum over every copy
    scalarList coupledSums(coupledPoints_.size());
    forAll(coupledPoints_, i)
    {
        coupledSums[i] = sumWeights[coupledPoints_[i]];
    }
    syncTools::syncPointList
    (
        mesh, coupledPoints_, coupledSums, plusEqOp<scalar>(), scalar(0)
    );
    forAll(coupledPoints_, i)
    {
        sumWeights[coupledPoints_[i]] = coupledSums[i];
    }

    forAll(points, pointi)
    {
        for (label k = start_[pointi]; k < start_[pointi + 1]; ++k)
        {
            weights[k] /= sumWeights[pointi];
        }
    }
    cells_.transfer(cells);
    weights_.transfer(weights);
    sync_ = returnReduce(coupledPoints_.size() > 0, orOp<bool>());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fiberFoam::CellPointSpreading::locate
(
    const point& p,
    const label celli,
    TetLocation& at
) const
{
    // The tetrahedra of polyMeshTetDecomposition::cellTetIndices, visited
    // without building their list
    scalar best = -GREAT;
    const faceList& faces = mesh_.faces();
    for (const label facei : mesh_.cells()[celli])
    {
        const label nTets = faces[facei].size() - 2;
        for (label tetPti = 1; tetPti <= nTets; ++tetPti)
        {
            const tetIndices candidate(celli, facei, tetPti);
            barycentric b;
            candidate.tet(mesh_).pointToBarycentric(p, b);
            const scalar least = min(min(b[0], b[1]), min(b[2], b[3]));
            if (least > best)
            {
                best = least;
                at.tet = candidate;
                at.w = b;
            }
            if (least >= 0)
            {
                at.tri = at.tet.faceTriIs(mesh_);
                return;
            }
        }
    }
    at.tri = at.tet.faceTriIs(mesh_);
}


template<class Type>
void Foam::fiberFoam::CellPointSpreading::spread
(
    const UList<TetLocation>& located,
    const UList<Type>& values,
    Field<Type>& sums
) const
{
    // To the tetrahedra's cells and points
    const pointMesh& pMesh = pointMesh::New(mesh_);
    GeometricField<Type, pointPatchField, pointMesh> atPoints
    (
        IOobject
        (
            "fiberSpreading",
            mesh_.time().timeName(),
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        pMesh,
        dimensioned<Type>(dimless, Zero)
    );
    Field<Type>& pv = atPoints.primitiveFieldRef();
    forAll(values, i)
    {
        const triFace& tri = located[i].tri;
        const barycentric& b = located[i].w;
        sums[located[i].tet.cell()] += b[0]*values[i];
        pv[tri[0]] += b[1]*values[i];
        pv[tri[1]] += b[2]*values[i];
        pv[tri[2]] += b[3]*values[i];
    }

    // Every copy of a coupled point holds the sum over the copies
    if (sync_)
    {
        List<Type> coupled(coupledPoints_.size());
        forAll(coupledPoints_, i)
        {
            coupled[i] = pv[coupledPoints_[i]];
        }
        syncTools::syncPointList
        (
            mesh_, coupledPoints_, coupled, plusEqOp<Type>(), Type(Zero)
        );
        forAll(coupledPoints_, i)
        {
            pv[coupledPoints_[i]] = coupled[i];
        }
    }

    // The point constraints (symmetric projections), as the interpolation
    // applies them
    pointConstraints::New(pMesh).constrain(atPoints, false);

    // From the points to the cells around them
    forAll(pv, pointi)
    {
        const Type& v = pv[pointi];
        if (v == Type(Zero))
        {
            continue;
        }
        for (label k = start_[pointi]; k < start_[pointi + 1]; ++k)
        {
            sums[cells_[k]] += weights_[k]*v;
        }
    }
}


// * * * * * * * * * * * * * Explicit instantiations * * * * * * * * * * * * //

template void Foam::fiberFoam::CellPointSpreading::spread<Foam::scalar>
(
    const UList<TetLocation>&, const UList<scalar>&, Field<scalar>&
) const;

template void Foam::fiberFoam::CellPointSpreading::spread<Foam::vector>
(
    const UList<TetLocation>&, const UList<vector>&, Field<vector>&
) const;

// ************************************************************************* //
