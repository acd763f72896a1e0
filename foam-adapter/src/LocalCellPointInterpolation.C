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
    pointWeights_(),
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


Foam::tensor Foam::fiberFoam::LocalCellPointInterpolation::gaussLinearGrad
(
    const volVectorField& U,
    const label celli
)
{
    // gaussGrad::gradf: internal faces in face order, then the patches in
    // patch order, that is ascending face labels for one cell
    const labelList& own = mesh_.faceOwner();
    const labelList& nei = mesh_.faceNeighbour();
    const vectorField& Sf = mesh_.Sf();
    const scalarField& lambda = mesh_.weights();
    const polyBoundaryMesh& patches = mesh_.boundaryMesh();

    const cell& c = mesh_.cells()[celli];
    faceOrder_.clear();
    faceOrder_.append(c);
    std::sort(faceOrder_.begin(), faceOrder_.end());

    tensor grad = Zero;
    for (const label facei : faceOrder_)
    {
        if (facei < mesh_.nInternalFaces())
        {
            // surfaceInterpolationScheme::dotInterpolate with lambda
            const vector Uf =
                lambda[facei]*(U[own[facei]] - U[nei[facei]]) + U[nei[facei]];
            const tensor SfUf = Sf[facei]*Uf;
            if (own[facei] == celli)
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
            const label patchi = patches.whichPatch(facei);
            const fvPatchVectorField& Up = U.boundaryField()[patchi];
            // An empty patch has no fvPatch faces: no contribution
            // (coupled patches were refused by prepare)
            if (Up.size() == 0)
            {
                continue;
            }
            const label i = facei - patches[patchi].start();
            grad += mesh_.Sf().boundaryField()[patchi][i]*Up[i];
        }
    }
    grad /= mesh_.V()[celli];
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
        cellGradU_[k] = gradU ? (*gradU)[cells_[k]] : gaussLinearGrad(U, cells_[k]);
    }

    // volPointInterpolation's weights (makeInternalWeights, normalised in
    // makeWeights) and interpolateInternalField
    const labelListList& pointCells = mesh_.pointCells();
    const pointField& points = mesh_.points();
    const vectorField& C = mesh_.cellCentres();
    pointU_.setSize(points_.size());
    pointGradU_.setSize(points_.size());
    forAll(points_, k)
    {
        const label pointi = points_[k];
        const labelList& pc = pointCells[pointi];
        pointWeights_.setSize(pc.size());
        scalar sumWeights = 0;
        forAll(pc, j)
        {
            pointWeights_[j] = 1.0/mag(points[pointi] - C[pc[j]]);
            sumWeights += pointWeights_[j];
        }
        forAll(pc, j)
        {
            pointWeights_[j] /= sumWeights;
        }
        vector Up = Zero;
        tensor gradUp = Zero;
        forAll(pc, j)
        {
            Up += pointWeights_[j]*U[pc[j]];
            gradUp += pointWeights_[j]*cellGradU_[cellIndex_[pc[j]]];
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
    const triFace tri = tet.faceTriIs(mesh_);
    return
        (*U_)[tet.cell()]*coordinates[0]
      + pointU_[pointIndex_[tri[0]]]*coordinates[1]
      + pointU_[pointIndex_[tri[1]]]*coordinates[2]
      + pointU_[pointIndex_[tri[2]]]*coordinates[3];
}


Foam::tensor Foam::fiberFoam::LocalCellPointInterpolation::interpolateGradU
(
    const barycentric& coordinates,
    const tetIndices& tet
) const
{
    const triFace tri = tet.faceTriIs(mesh_);
    return
        cellGradU_[cellIndex_[tet.cell()]]*coordinates[0]
      + pointGradU_[pointIndex_[tri[0]]]*coordinates[1]
      + pointGradU_[pointIndex_[tri[1]]]*coordinates[2]
      + pointGradU_[pointIndex_[tri[2]]]*coordinates[3];
}


// ************************************************************************* //
