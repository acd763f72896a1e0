/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberFoam::CellPointSpreading

Description
    The exact transpose of the cellPoint interpolation the fibres sample U
    with (sampling/CellPointInterpolation): what a segment gives the fluid
    at a point of a tetrahedron (cell centre and a face triangle) is spread
    to the tetrahedron's cell and its three points with the interpolation's
    barycentric weights, and from each point to the cells around it with
    the weights the point's value is interpolated from. So, for every cell
    field u and segment values F,

        sum_segments F . interpolate(u) = sum_cells u . spread(F)

    and the cell sums add up to the segment sum (the weights of a point sum
    to one). The point weights are those of CoupledPointValues and
    volPointInterpolation:
    - an interior point: the inverse-distance weights of the cells around
      it, normalised;
    - a point on a face of a non-coupled, non-empty patch (a wall, an inlet,
      a symmetry plane): the inverse-distance weights of those boundary
      faces, each face's share going to the cell it belongs to;
    - a point of a coupled patch (processor, cyclic): the weights around
      every copy of it, normalised by their sum over all copies; what the
      segments of every processor put at the point is summed over its
      copies first (syncTools::syncPointList), and each copy spreads the
      sum to its own cells. So the transpose holds decomposed and across
      cyclic patches, and a point on a cyclic and a processor boundary is
      counted once.
    The point constraints (empty, symmetry) are the interpolation's last
    step, a symmetric projection per point: the spreading applies them
    (pointConstraints) to the point sums first.

    At walls: the interpolation takes a wall point's value from the
    boundary values of the faces around it, which for a fixed value (no
    slip) do not depend on the cell values; the exact transpose would then
    lose what is spread there. The spreading gives each face's share to
    the face's cell instead: it is the transpose of the interpolation with
    boundary values equal to the adjacent cell values (zeroGradient,
    calculated), and it conserves the total, which the fluid's momentum
    needs. Adjointness therefore holds for fields whose boundary values are
    their cells' (the test's), and conservation everywhere.

    The weights depend on the mesh alone and are computed once (a changing
    mesh is not supported by the two-way coupling).

SourceFiles
    CellPointSpreading.C

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_CellPointSpreading_H
#define fiberFoam_CellPointSpreading_H

#include "fvMesh.H"
#include "TetLocation.H"

namespace Foam
{
namespace fiberFoam
{

class CellPointSpreading
{
    // Private data

        const fvMesh& mesh_;

        //- Per mesh point: its cells and weights, in [start_[p], start_[p+1])
        labelList start_;
        labelList cells_;
        scalarList weights_;

        //- The points of the coupled patches (their sums are synchronised)
        labelList coupledPoints_;

        //- Any coupled point on any processor (decided once: every
        //  processor syncs alike)
        bool sync_;


public:

    // Constructors

        //- Collective in parallel
        explicit CellPointSpreading(const fvMesh& mesh);


    // Member Functions

        //- The tetrahedron of celli's decomposition holding p and its
        //  barycentric coordinates (the one p is least outside of, when
        //  rounding puts it on none)
        void locate
        (
            const point& p,
            const label celli,
            TetLocation& at
        ) const;

        //- values[i] at located[i] spread to the cells: added to sums
        //  (sized to the cells). Collective in parallel (every processor
        //  calls it, with or without values)
        template<class Type>
        void spread
        (
            const UList<TetLocation>& located,
            const UList<Type>& values,
            Field<Type>& sums
        ) const;
};


} // End namespace fiberFoam
} // End namespace Foam

#endif

// ************************************************************************* //
