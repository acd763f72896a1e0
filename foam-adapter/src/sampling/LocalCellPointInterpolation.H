/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberFoam::LocalCellPointInterpolation

Description
    interpolationCellPoint of U and grad(U) at a few tetrahedra, computed
    from the cells around those tetrahedra alone instead of the whole mesh.

    interpolationCellPoint interpolates in a tetrahedron of a cell's
    decomposition (the cell centre and a face triangle) from the cell value
    and the point values at the triangle's three points; the point values
    come from volPointInterpolation, a mesh-wide pass over every point. When
    the sample points are few this pass (and the mesh-wide fvc::grad(U)
    under it) is nearly all of the sampling's cost. Here only the values
    the tetrahedra need are computed, with the same arithmetic in the same
    order, so the results are those of the mesh-wide path to the last bit:

    - the value at a mesh point: volPointInterpolation's inverse-distance
      weights of the point's cells (pointCells), normalised by their sum,
      summed in the order of pointCells. That is volPointInterpolation's
      whole work for a point on no boundary face; a point on a boundary
      face (wall, empty, cyclic, processor) has boundary weights, coupled
      sums and constraints, and is not done here;
    - grad(U) in a cell (when it is not taken from a registered grad(U)):
      gaussGrad with linear interpolation (the scheme "Gauss linear"): the
      face values lambda (U_P - U_N) + U_N on internal faces and U's
      boundary values on non-coupled patches, times the face area vector,
      added (owner) or subtracted (neighbour) in ascending face order, then
      divided by the cell volume; a cell with a face on a coupled patch
      (cyclic, processor) is not done here.

    prepare() says whether every tetrahedron can be done (without touching
    a field value) and whether it is worth it: when the cells needed are
    more than a quarter of the mesh's, the mesh-wide build costs less (the
    work here per cell and per point is a few times the mesh-wide pass's,
    which shares each face between two cells and has its point weights
    computed once). build() computes the values, interpolateU() and
    interpolateGradU() interpolate at a sample. The work lists are sized
    once and reused; the per-point and per-cell markers are mesh-sized and
    reset after each call by walking the lists.

    What depends on the mesh alone is kept from prepare() to build(): per
    point its normalised weights and cells, per cell its faces in ascending
    order with their interpolation weight, area vector and cells (or patch
    face), and its volume, copied from the mesh. When the samples lie in the
    same tetrahedra as at the last prepare() (most steps: a segment moves a
    small part of a cell per step), prepare() keeps all of it and build()
    reads only the field values, with the same arithmetic on the same
    numbers. forget() drops it (the mesh has moved or changed).

SourceFiles
    LocalCellPointInterpolation.C

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_LocalCellPointInterpolation_H
#define fiberFoam_LocalCellPointInterpolation_H

#include "fvMesh.H"
#include "volFields.H"
#include "barycentric.H"
#include "tetIndices.H"
#include "DynamicList.H"

namespace Foam
{
namespace fiberFoam
{

class LocalCellPointInterpolation
{
    // Private data

        const fvMesh& mesh_;

        //- Per mesh point: on a boundary face of any patch (built once)
        boolList onBoundary_;

        //- Per mesh point / cell: index into points_ / cells_, -1: not used
        labelList pointIndex_;
        labelList cellIndex_;

        //- The points of the tetrahedra and the cells around them
        DynamicList<label> points_;
        DynamicList<label> cells_;

        //- The values at points_ and the gradient in cells_
        DynamicList<vector> pointU_;
        DynamicList<tensor> pointGradU_;
        DynamicList<tensor> cellGradU_;

        //- Scratch: a cell's faces in ascending order
        DynamicList<label> faceOrder_;

        //- Per point of points_ (from pointStart_[k] to pointStart_[k+1]):
        //  its cells (pointCells) with their normalised weights and their
        //  index into cells_
        DynamicList<label> pointStart_;
        DynamicList<label> weightCell_;
        DynamicList<label> weightCellIndex_;
        DynamicList<scalar> weight_;

        //- A face of a cell's Gauss linear gradient: an internal face
        //  (patch -1) with its weight lambda, its owner and neighbour and
        //  whether the cell owns it, or a patch face; its area vector
        struct GradFace
        {
            vector Sf;
            scalar lambda;
            label own;
            label nei;
            label patch;
            label patchFace;
            bool owner;
        };

        //- Per cell of cells_ (from cellStart_[k] to cellStart_[k+1]): the
        //  faces of its gradient in ascending order, and its volume
        DynamicList<label> cellStart_;
        DynamicList<GradFace> gradFaces_;
        DynamicList<scalar> cellVolume_;

        //- The located samples' tetrahedra (cell, face, point) of the last
        //  prepare() that succeeded, with its field and gradient choice;
        //  planned_: the lists above are those of these tetrahedra
        DynamicList<label> plannedTets_;
        const volVectorField* plannedU_;
        bool plannedOwnGradient_;
        bool planned_;

        //- The field of the last build()
        const volVectorField* U_;


    // Private Member Functions

        //- Clear the markers of the previous call
        void reset();

        //- Are the located samples' tetrahedra those of the plan?
        bool samePlan
        (
            const volVectorField& U,
            const bool ownGradient,
            const labelUList& cells,
            const UList<tetIndices>& tets
        ) const;

        //- The weights and gradient faces of points_ and cells_
        void plan(const bool ownGradient);

        //- Gauss linear gradient of U in the cell k of cells_
        tensor gaussLinearGrad(const volVectorField& U, const label k) const;


public:

    // Constructors

        explicit LocalCellPointInterpolation(const fvMesh& mesh);


    // Member Functions

        //- Is the scheme exactly "Gauss linear" (the one computed here)?
        static bool isGaussLinear(ITstream& scheme);

        //- Can the tetrahedra of the located samples (cells[i] >= 0) be
        //  done here: no tetrahedron point on a boundary face, with
        //  ownGradient no cell around them with a face on a coupled patch
        //  of U, and at most a quarter of the mesh's cells around them.
        //  Collects the points and cells; reads no field value.
        bool prepare
        (
            const volVectorField& U,
            const bool ownGradient,
            const labelUList& cells,
            const UList<tetIndices>& tets
        );

        //- The point values (and the Gauss linear gradient, or gradU's
        //  values when given) for the points and cells of prepare()
        void build(const volVectorField& U, const volTensorField* gradU);

        //- Drop what was kept of the mesh (it has moved or changed)
        void forget()
        {
            planned_ = false;
        }

        //- interpolationCellPoint::interpolate(coordinates, tet) of U and
        //  of grad(U), for a tetrahedron of the last prepare()
        vector interpolateU
        (
            const barycentric& coordinates,
            const tetIndices& tet
        ) const;

        tensor interpolateGradU
        (
            const barycentric& coordinates,
            const tetIndices& tet
        ) const;

        //- The same, given the tetrahedron's cell and face triangle
        //  (tetIndices::faceTriIs)
        vector interpolateU
        (
            const barycentric& coordinates,
            const label celli,
            const triFace& tri
        ) const;

        tensor interpolateGradU
        (
            const barycentric& coordinates,
            const label celli,
            const triFace& tri
        ) const;
};


} // End namespace fiberFoam
} // End namespace Foam

#endif
