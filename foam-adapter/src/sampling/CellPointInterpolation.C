/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "CellPointInterpolation.H"
#include "DebugSwitch.H"
#include "emptyPolyPatch.H"
#include "globalMeshData.H"
#include "pointConstraints.H"
#include "syncTools.H"
#include "volPointInterpolation.H"

// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * * //

Foam::fiberFoam::CoupledPointValues::CoupledPointValues(const fvMesh& mesh)
:
    mesh_(mesh),
    meshPoints_(mesh.globalData().coupledPatch().meshPoints()),
    fromFaces_(meshPoints_.size(), false),
    cells_(meshPoints_.size()),
    facePatches_(meshPoints_.size()),
    patchFaces_(meshPoints_.size()),
    weights_(meshPoints_.size()),
    sumWeights_(meshPoints_.size(), Zero),
    uncorrected_(debugSwitch("FIBERFOAM_OPENFOAM_POINT_VALUES")),
    correct_(false)
{
    if (uncorrected_)
    {
        Info<< "fiberCloud: FIBERFOAM_OPENFOAM_POINT_VALUES is set: the point"
            << " values are volPointInterpolation's, also at coupled points"
            << " (debugging: wrong where a cyclic patch meets a processor"
            << " boundary)" << endl;
        return;
    }
    const polyBoundaryMesh& patches = mesh.boundaryMesh();
    const pointField& points = mesh.points();
    const vectorField& Cf = mesh.faceCentres();
    const vectorField& C = mesh.cellCentres();
    const labelListList& pointFaces = mesh.pointFaces();
    const labelListList& pointCells = mesh.pointCells();

    // The faces that set point values (volPointInterpolation's "proper
    // patch" faces: neither coupled nor empty)
    auto setsValues = [&](const label patchi)
    {
        const polyPatch& pp = patches[patchi];
        return !pp.coupled() && !isA<emptyPolyPatch>(pp);
    };

    labelList onFaces(meshPoints_.size(), 0);
    forAll(meshPoints_, i)
    {
        for (const label facei : pointFaces[meshPoints_[i]])
        {
            if (!mesh.isInternalFace(facei) && setsValues(patches.whichPatch(facei)))
            {
                onFaces[i] = 1;
                break;
            }
        }
    }
    syncTools::syncPointList(mesh, meshPoints_, onFaces, maxEqOp<label>(), label(0));

    forAll(meshPoints_, i)
    {
        const label pointi = meshPoints_[i];
        const point& p = points[pointi];
        fromFaces_[i] = onFaces[i] > 0;
        DynamicList<scalar> w;
        if (fromFaces_[i])
        {
            DynamicList<label> facePatch;
            DynamicList<label> patchFace;
            for (const label facei : pointFaces[pointi])
            {
                if (mesh.isInternalFace(facei))
                {
                    continue;
                }
                const label patchi = patches.whichPatch(facei);
                if (setsValues(patchi))
                {
                    facePatch.append(patchi);
                    patchFace.append(facei - patches[patchi].start());
                    w.append(1.0/mag(p - Cf[facei]));
                }
            }
            facePatches_[i].transfer(facePatch);
            patchFaces_[i].transfer(patchFace);
        }
        else
        {
            cells_[i] = pointCells[pointi];
            for (const label celli : cells_[i])
            {
                w.append(1.0/mag(p - C[celli]));
            }
        }
        for (const scalar wk : w)
        {
            sumWeights_[i] += wk;
        }
        weights_[i].transfer(w);
    }
    syncTools::syncPointList
    (
        mesh, meshPoints_, sumWeights_, plusEqOp<scalar>(), scalar(0)
    );
    correct_ = returnReduce(meshPoints_.size() > 0, orOp<bool>());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Type>
Foam::tmp<Foam::GeometricField<Type, Foam::pointPatchField, Foam::pointMesh>>
Foam::fiberFoam::CoupledPointValues::interpolate
(
    const GeometricField<Type, fvPatchField, volMesh>& vf
) const
{
    tmp<GeometricField<Type, pointPatchField, pointMesh>> tpf =
        volPointInterpolation::New(mesh_).interpolate(vf);
    if (!correct_)
    {
        return tpf;
    }

    // This copy's weighted sums, then the sums over all copies
    List<Type> sums(meshPoints_.size(), Zero);
    forAll(meshPoints_, i)
    {
        const scalarList& w = weights_[i];
        Type& s = sums[i];
        if (fromFaces_[i])
        {
            forAll(w, k)
            {
                s += w[k]*vf.boundaryField()[facePatches_[i][k]][patchFaces_[i][k]];
            }
        }
        else
        {
            forAll(w, k)
            {
                s += w[k]*vf[cells_[i][k]];
            }
        }
    }
    syncTools::syncPointList
    (
        mesh_, meshPoints_, sums, plusEqOp<Type>(), Type(Zero)
    );

    GeometricField<Type, pointPatchField, pointMesh>& pf = tpf.ref();
    Field<Type>& values = pf.primitiveFieldRef();
    forAll(meshPoints_, i)
    {
        values[meshPoints_[i]] = sums[i]/sumWeights_[i];
    }
    pointConstraints::New(pf.mesh()).constrain(pf, false);
    return tpf;
}


template<class Type>
Foam::fiberFoam::CellPointInterpolation<Type>::CellPointInterpolation
(
    const GeometricField<Type, fvPatchField, volMesh>& psi,
    const CoupledPointValues& points
)
:
    psi_(psi),
    psip_(points.interpolate(psi))
{
    // The tetrahedron decomposition, as interpolationCellPoint builds it
    (void)psi.mesh().tetBasePtIs();
}


// * * * * * * * * * * * * * Explicit instantiations * * * * * * * * * * * * //

template class Foam::fiberFoam::CellPointInterpolation<Foam::vector>;
template class Foam::fiberFoam::CellPointInterpolation<Foam::tensor>;

// ************************************************************************* //
