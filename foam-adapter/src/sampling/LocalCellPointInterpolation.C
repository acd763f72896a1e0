/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "LocalCellPointInterpolation.H"
#include "surfaceFields.H"

#include <algorithm>

// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * * //

Foam::fiberFoam::LocalCellPointInterpolation::LocalCellPointInterpolation
(
    const fvMesh& mesh
)
:
    mesh_(mesh),
    onBoundary_(),
    pointIndex_(),
    cellIndex_(),
    points_(),
    cells_(),
    pointU_(),
    pointGradU_(),
    cellGradU_(),
    faceOrder_(),
    pointStart_(),
    weightCell_(),
    weightCellIndex_(),
    weight_(),
    cellStart_(),
    gradFaces_(),
    cellVolume_(),
    plannedTets_(),
    plannedU_(nullptr),
    plannedOwnGradient_(false),
    planned_(false),
    U_(nullptr)
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::fiberFoam::LocalCellPointInterpolation::reset()
{
    if (pointIndex_.size() != mesh_.nPoints())
    {
        pointIndex_.setSize(mesh_.nPoints());
        pointIndex_ = -1;
        cellIndex_.setSize(mesh_.nCells());
        cellIndex_ = -1;
        onBoundary_.setSize(mesh_.nPoints());
        onBoundary_ = false;
        const faceList& faces = mesh_.faces();
        for (label facei = mesh_.nInternalFaces(); facei < mesh_.nFaces(); ++facei)
        {
            for (const label pointi : faces[facei])
            {
                onBoundary_[pointi] = true;
            }
        }
    }
    else
    {
        for (const label pointi : points_)
        {
            pointIndex_[pointi] = -1;
        }
        for (const label celli : cells_)
        {
            cellIndex_[celli] = -1;
        }
    }
    points_.clear();
    cells_.clear();
}


bool Foam::fiberFoam::LocalCellPointInterpolation::samePlan
(
    const volVectorField& U,
    const bool ownGradient,
    const labelUList& cells,
    const UList<tetIndices>& tets
) const
{
    if
    (
        !planned_
     || plannedU_ != &U
     || plannedOwnGradient_ != ownGradient
     || pointIndex_.size() != mesh_.nPoints()
     || cellIndex_.size() != mesh_.nCells()
    )
    {
        return false;
    }
    label k = 0;
    forAll(cells, samplei)
    {
        if (cells[samplei] < 0)
        {
            continue;
        }
        const tetIndices& t = tets[samplei];
        if
        (
            k + 3 > plannedTets_.size()
         || plannedTets_[k] != t.cell()
         || plannedTets_[k + 1] != t.face()
         || plannedTets_[k + 2] != t.tetPt()
        )
        {
            return false;
        }
        k += 3;
    }
    return k == plannedTets_.size();
}


void Foam::fiberFoam::LocalCellPointInterpolation::plan(const bool ownGradient)
{
    // volPointInterpolation's weights (makeInternalWeights, normalised in
    // makeWeights), in the order of pointCells
    const labelListList& pointCells = mesh_.pointCells();
    const pointField& points = mesh_.points();
    const vectorField& C = mesh_.cellCentres();
    pointStart_.clear();
    weightCell_.clear();
    weightCellIndex_.clear();
    weight_.clear();
    for (const label pointi : points_)
    {
        const labelList& pc = pointCells[pointi];
        const label first = weight_.size();
        pointStart_.append(first);
        scalar sumWeights = 0;
        for (const label celli : pc)
        {
            const scalar w = 1.0/mag(points[pointi] - C[celli]);
            weight_.append(w);
            weightCell_.append(celli);
            weightCellIndex_.append(cellIndex_[celli]);
            sumWeights += w;
        }
        for (label j = first; j < weight_.size(); ++j)
        {
            weight_[j] /= sumWeights;
        }
    }
    pointStart_.append(weight_.size());

    // gaussGrad::gradf: internal faces in face order, then the patches in
    // patch order, that is ascending face labels for one cell
    cellStart_.clear();
    gradFaces_.clear();
    cellVolume_.clear();
    if (!ownGradient)
    {
        return;
    }
    const labelList& own = mesh_.faceOwner();
    const labelList& nei = mesh_.faceNeighbour();
    const vectorField& Sf = mesh_.Sf();
    const scalarField& lambda = mesh_.weights();
    const polyBoundaryMesh& patches = mesh_.boundaryMesh();
    for (const label celli : cells_)
    {
        cellStart_.append(gradFaces_.size());
        cellVolume_.append(mesh_.V()[celli]);
        faceOrder_.clear();
        faceOrder_.append(mesh_.cells()[celli]);
        std::sort(faceOrder_.begin(), faceOrder_.end());
        for (const label facei : faceOrder_)
        {
            GradFace f;
            if (facei < mesh_.nInternalFaces())
            {
                f.Sf = Sf[facei];
                f.lambda = lambda[facei];
                f.own = own[facei];
                f.nei = nei[facei];
                f.patch = -1;
                f.patchFace = -1;
                f.owner = (own[facei] == celli);
            }
            else
            {
                const label patchi = patches.whichPatch(facei);
                const label i = facei - patches[patchi].start();
                // An empty patch has no fvPatch faces (and no area vector
                // here): its face adds nothing
                const fvsPatchVectorField& Sfp = mesh_.Sf().boundaryField()[patchi];
                f.Sf = i < Sfp.size() ? Sfp[i] : vector(Zero);
                f.lambda = 0;
                f.own = -1;
                f.nei = -1;
                f.patch = patchi;
                f.patchFace = i;
                f.owner = true;
            }
            gradFaces_.append(f);
        }
    }
    cellStart_.append(gradFaces_.size());
}


Foam::tensor Foam::fiberFoam::LocalCellPointInterpolation::gaussLinearGrad
(
    const volVectorField& U,
    const label k
) const
{
    // The faces of plan(), in ascending order: internal faces with
    // surfaceInterpolationScheme::dotInterpolate's lambda, patch faces with
    // U's boundary values
    tensor grad = Zero;
    for (label j = cellStart_[k]; j < cellStart_[k + 1]; ++j)
    {
        const GradFace& f = gradFaces_[j];
        if (f.patch < 0)
        {
            const vector Uf = f.lambda*(U[f.own] - U[f.nei]) + U[f.nei];
            const tensor SfUf = f.Sf*Uf;
            if (f.owner)
            {
                grad += SfUf;
            }
            else
            {
                grad -= SfUf;
            }
        }
        else
        {
            const fvPatchVectorField& Up = U.boundaryField()[f.patch];
            // An empty patch has no fvPatch faces: no contribution
            // (coupled patches were refused by prepare)
            if (Up.size() == 0)
            {
                continue;
            }
            grad += f.Sf*Up[f.patchFace];
        }
    }
    grad /= cellVolume_[k];
    return grad;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::fiberFoam::LocalCellPointInterpolation::isGaussLinear
(
    ITstream& scheme
)
{
    return
        scheme.size() == 2
     && scheme[0].isWord() && scheme[0].wordToken() == "Gauss"
     && scheme[1].isWord() && scheme[1].wordToken() == "linear";
}


bool Foam::fiberFoam::LocalCellPointInterpolation::prepare
(
    const volVectorField& U,
    const bool ownGradient,
    const labelUList& cells,
    const UList<tetIndices>& tets
)
{
    if (samePlan(U, ownGradient, cells, tets))
    {
        // The samples' tetrahedra of the last call: its points, cells and
        // plan hold
        return true;
    }
    planned_ = false;
    reset();
    const labelListList& pointCells = mesh_.pointCells();
    const polyBoundaryMesh& patches = mesh_.boundaryMesh();

    forAll(cells, samplei)
    {
        if (cells[samplei] < 0)
        {
            continue;
        }
        const triFace tri = tets[samplei].faceTriIs(mesh_);
        for (const label pointi : tri)
        {
            if (onBoundary_[pointi])
            {
                return false;
            }
            if (pointIndex_[pointi] >= 0)
            {
                continue;
            }
            pointIndex_[pointi] = points_.size();
            points_.append(pointi);
            for (const label celli : pointCells[pointi])
            {
                if (cellIndex_[celli] >= 0)
                {
                    continue;
                }
                if (ownGradient)
                {
                    for (const label facei : mesh_.cells()[celli])
                    {
                        if (facei < mesh_.nInternalFaces())
                        {
                            continue;
                        }
                        const label patchi = patches.whichPatch(facei);
                        if
                        (
                            patches[patchi].coupled()
                         || U.boundaryField()[patchi].coupled()
                        )
                        {
                            return false;
                        }
                    }
                }
                cellIndex_[celli] = cells_.size();
                cells_.append(celli);
            }
            if (4*cells_.size() > mesh_.nCells())
            {
                // A good part of the mesh: the mesh-wide build costs less
                return false;
            }
        }
        // The tetrahedron's own cell is one of its points' cells
        if (cellIndex_[tets[samplei].cell()] < 0)
        {
            return false;
        }
    }

    plan(ownGradient);
    plannedTets_.clear();
    forAll(cells, samplei)
    {
        if (cells[samplei] >= 0)
        {
            plannedTets_.append(tets[samplei].cell());
            plannedTets_.append(tets[samplei].face());
            plannedTets_.append(tets[samplei].tetPt());
        }
    }
    plannedU_ = &U;
    plannedOwnGradient_ = ownGradient;
    planned_ = true;
    return true;
}


void Foam::fiberFoam::LocalCellPointInterpolation::build
(
    const volVectorField& U,
    const volTensorField* gradU
)
{
    U_ = &U;
    cellGradU_.setSize(cells_.size());
    forAll(cells_, k)
    {
        cellGradU_[k] = gradU ? (*gradU)[cells_[k]] : gaussLinearGrad(U, k);
    }

    // volPointInterpolation's interpolateInternalField with the weights of
    // plan()
    pointU_.setSize(points_.size());
    pointGradU_.setSize(points_.size());
    forAll(points_, k)
    {
        vector Up = Zero;
        tensor gradUp = Zero;
        for (label j = pointStart_[k]; j < pointStart_[k + 1]; ++j)
        {
            Up += weight_[j]*U[weightCell_[j]];
            gradUp += weight_[j]*cellGradU_[weightCellIndex_[j]];
        }
        pointU_[k] = Up;
        pointGradU_[k] = gradUp;
    }
}


Foam::vector Foam::fiberFoam::LocalCellPointInterpolation::interpolateU
(
    const barycentric& coordinates,
    const tetIndices& tet
) const
{
    return interpolateU(coordinates, tet.cell(), tet.faceTriIs(mesh_));
}


Foam::tensor Foam::fiberFoam::LocalCellPointInterpolation::interpolateGradU
(
    const barycentric& coordinates,
    const tetIndices& tet
) const
{
    return interpolateGradU(coordinates, tet.cell(), tet.faceTriIs(mesh_));
}


Foam::vector Foam::fiberFoam::LocalCellPointInterpolation::interpolateU
(
    const barycentric& coordinates,
    const label celli,
    const triFace& tri
) const
{
    return
        (*U_)[celli]*coordinates[0]
      + pointU_[pointIndex_[tri[0]]]*coordinates[1]
      + pointU_[pointIndex_[tri[1]]]*coordinates[2]
      + pointU_[pointIndex_[tri[2]]]*coordinates[3];
}


Foam::tensor Foam::fiberFoam::LocalCellPointInterpolation::interpolateGradU
(
    const barycentric& coordinates,
    const label celli,
    const triFace& tri
) const
{
    return
        cellGradU_[cellIndex_[celli]]*coordinates[0]
      + pointGradU_[pointIndex_[tri[0]]]*coordinates[1]
      + pointGradU_[pointIndex_[tri[1]]]*coordinates[2]
      + pointGradU_[pointIndex_[tri[2]]]*coordinates[3];
}


// ************************************************************************* //
