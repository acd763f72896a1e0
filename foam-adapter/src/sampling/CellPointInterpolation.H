/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberFoam::CoupledPointValues
    Foam::fiberFoam::CellPointInterpolation

Description
    interpolationCellPoint, with point values that are right at the points
    of coupled patches in decomposed runs.

    interpolationCellPoint interpolates in a tetrahedron of a cell's
    decomposition (the cell centre and a face triangle) from the cell value
    and volPointInterpolation's values at the triangle's three points.
    volPointInterpolation (v1912) combines the copies of a point on coupled
    patches in two passes: it sums the copies on processor patches, then
    adds, patch by patch, the copy across each cyclic patch. A point that
    lies on a cyclic patch and on a processor boundary (a cyclic pair split
    between processors, or a staircase processor boundary meeting a cyclic
    patch) is then counted twice on some processors and not at all on
    others: in a simple shear, grad(U) there came out 5/6 or 4/3 of the
    shear rate, and decomposed runs differed from serial. Nor does it mark
    a processor's copy of a wall point as a wall point when that processor
    holds no wall face there, and it misses the diagonal copy of a point on
    two cyclic pairs (a corner of a doubly periodic box).

    CoupledPointValues sets the value of every point of a coupled patch
    (processor, processorCyclic, cyclic) from all its copies at once, with
    volPointInterpolation's own weights and syncTools::syncPointList, which
    combines every copy of a point exactly once, on every processor and
    across every translation:
    - a point on a non-coupled, non-empty patch face at any copy (a wall):
      the inverse-distance weighted mean of those faces' boundary values;
    - any other coupled point: the inverse-distance weighted mean of the
      values of the cells around all its copies.
    All other points keep volPointInterpolation's values, bit for bit, and
    the point constraints (empty, symmetry) are applied again to the result.
    The weights depend on the mesh alone and are computed once.
    Debugging switch: the environment variable
    FIBERFOAM_OPENFOAM_POINT_VALUES=1 keeps volPointInterpolation's values
    at the coupled points too (tests/e2e/test_parallel_decompositions.sh
    checks that the comparison with serial then fails).

    CellPointInterpolation<Type> is interpolationCellPoint<Type>::interpolate
    (coordinates, tetIndices) with these point values, the same arithmetic
    in the same order.

SourceFiles
    CellPointInterpolation.C

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_CellPointInterpolation_H
#define fiberFoam_CellPointInterpolation_H

#include "fvMesh.H"
#include "volFields.H"
#include "pointFields.H"
#include "barycentric.H"
#include "tetIndices.H"

namespace Foam
{
namespace fiberFoam
{

class CoupledPointValues
{
    // Private data

        const fvMesh& mesh_;

        //- The points of the coupled patches (globalMeshData::coupledPatch)
        labelList meshPoints_;

        //- Per coupled point: its value comes from boundary faces (a
        //  non-coupled, non-empty patch touches some copy of it)
        boolList fromFaces_;

        //- Per coupled point: the cells, or the boundary faces (patch and
        //  face of the patch), around this copy, with their weights
        labelListList cells_;
        labelListList facePatches_;
        labelListList patchFaces_;
        List<scalarList> weights_;

        //- Per coupled point: the sum of the weights over all its copies
        scalarList sumWeights_;

        //- FIBERFOAM_OPENFOAM_POINT_VALUES set: volPointInterpolation's
        //  values unchanged (debugging; the tests show what they get wrong)
        const bool uncorrected_;

        //- Some processor holds coupled points and they are corrected:
        //  decided once, so that every processor skips or syncs alike
        //  without a reduction per field
        bool correct_;


public:

    // Constructors

        //- Collective in parallel
        explicit CoupledPointValues(const fvMesh& mesh);


    // Member Functions

        //- The point values of vf (volPointInterpolation's, the coupled
        //  points set from all their copies). Collective in parallel
        template<class Type>
        tmp<GeometricField<Type, pointPatchField, pointMesh>> interpolate
        (
            const GeometricField<Type, fvPatchField, volMesh>& vf
        ) const;
};


template<class Type>
class CellPointInterpolation
{
    // Private data

        const GeometricField<Type, fvPatchField, volMesh>& psi_;
        const tmp<GeometricField<Type, pointPatchField, pointMesh>> psip_;


public:

    // Constructors

        //- Collective in parallel
        CellPointInterpolation
        (
            const GeometricField<Type, fvPatchField, volMesh>& psi,
            const CoupledPointValues& points
        );


    // Member Functions

        //- The value at the point of barycentric coordinates w in the
        //  tetrahedron tet
        inline Type interpolate
        (
            const barycentric& w,
            const tetIndices& tet
        ) const
        {
            const triFace tri = tet.faceTriIs(psi_.mesh());
            const Field<Type>& psip = psip_().primitiveField();
            return
                psi_[tet.cell()]*w[0]
              + psip[tri[0]]*w[1]
              + psip[tri[1]]*w[2]
              + psip[tri[2]]*w[3];
        }

        //- The point values
        const Field<Type>& pointValues() const
        {
            return psip_().primitiveField();
        }
};


} // End namespace fiberFoam
} // End namespace Foam

#endif

// ************************************************************************* //
