/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "CellPointInterpolation.H"
#include "DebugSwitch.H"
#include "PointValueRule.H"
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

    // Which coupled points take face values, over every copy
    // (sampling/PointValueRule: volPointInterpolation's rule)
    fromFaces_ = pointsFromFaces(mesh, meshPoints_);
    forAll(meshPoints_, i)
    {
        DynamicList<label> facePatch;
        DynamicList<label> patchFace;
        DynamicList<label> cells;
        DynamicList<scalar> w;
        visitPointSources
        (
            mesh, meshPoints_[i], fromFaces_[i],
            [&](const label source, const scalar wk)
            {
                if (fromFaces_[i])
                {
                    const label patchi = patches.whichPatch(source);
                    facePatch.append(patchi);
                    patchFace.append(source - patches[patchi].start());
                }
                else
                {
                    cells.append(source);
                }
                w.append(wk);
                sumWeights_[i] += wk;
            }
        );
        facePatches_[i].transfer(facePatch);
        patchFaces_[i].transfer(patchFace);
        cells_[i].transfer(cells);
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
