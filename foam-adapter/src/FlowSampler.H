/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberFoam::FlowSampler

Description
    Locates points (the segment centres) in the mesh and interpolates U and
    grad(U) there with interpolationCellPoint.

    Each point is located once per step: its cell and the tetrahedron of the
    cell's decomposition (cell centre and a face triangle) holding it, with
    its barycentric coordinates. U and grad(U) are both interpolated from
    that one location. The search starts from the point's previous
    tetrahedron (kept per "slot", one slot per segment), then walks from its
    previous cell from face to face towards the point, and only when the
    walk meets a boundary uses a mesh-wide findCell (octree); a point outside
    the bounding box of this processor's mesh is not searched. No list is
    allocated per point.

    grad(U) (fvc::grad, or a registered field grad(<U>) that is up to date
    for the current time step) and the point interpolation of U and grad(U)
    (interpolationCellPoint, mesh-wide) are built again only when U (or the
    registered gradient) has changed since they were built (regIOobject
    event number). With frozen, U is copied at the first sample and these
    structures are built once for the whole run.

    When U has changed (pisoFoam, simpleFoam: every step) and the points'
    tetrahedra touch no boundary face, only what those tetrahedra need is
    computed (LocalCellPointInterpolation: the point values at their
    vertices and, unless a registered grad(<U>) is used, the gradient in
    the cells around them, for the scheme Gauss linear only), with the
    same results as the mesh-wide build to the last bit; otherwise (a
    point near a wall, a cyclic or a processor boundary on any processor,
    another gradient scheme, a changing mesh, or points so many that the
    cells around them are more than a quarter of the mesh) the mesh-wide
    build.
    Debugging switch: the environment variable
    FIBERFOAM_MESH_WIDE_SAMPLING=1 forces the mesh-wide build.

    In parallel every processor interpolates at the points it holds; the
    values are summed over the processors with a count of the processors
    that found each point (a point on a processor boundary may be found
    twice), so every processor ends with the same lists. A count of zero
    marks a point outside the mesh.

    The time spent (location, interpolation, building the flow structures,
    combination over processors) is summed for the cost report.

SourceFiles
    FlowSampler.C

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_FlowSampler_H
#define fiberFoam_FlowSampler_H

#include "fvMesh.H"
#include "volFields.H"
#include "barycentric.H"
#include "boundBox.H"
#include "interpolationCellPoint.H"
#include "tetIndices.H"
#include "LocalCellPointInterpolation.H"

#include <memory>

namespace Foam
{
namespace fiberFoam
{

class FlowSampler
{
public:

    //- Seconds spent, summed over the calls of sample() after the first
    //  (the first builds the mesh's search structures: firstCall)
    struct Costs
    {
        double firstCall = 0;
        double locate = 0;
        double interpolate = 0;
        double build = 0;
        double combine = 0;
        label builds = 0;       //!< mesh-wide builds
        label localBuilds = 0;  //!< builds for the points' tetrahedra alone
        label calls = 0;
        label sameTet = 0;      //!< found in the previous tetrahedron
        label walked = 0;       //!< found by walking from the previous cell
        label searched = 0;     //!< searched with the octree
        label samples = 0;      //!< points sampled after the first call
    };


private:

    // Private data

        const fvMesh& mesh_;
        const word UName_;
        const bool frozen_;

        //- Per slot: last cell on this processor (-1: not here) and the
        //  face and point of its tetrahedron
        labelList slotCell_;
        labelList slotTetFace_;
        labelList slotTetPt_;

        //- Per point of the current call (kept to reuse the storage)
        labelList cells_;
        List<tetIndices> tets_;
        List<barycentric> weights_;

        //- This processor's mesh bounds, slightly inflated
        boundBox bounds_;
        bool boundsSet_;

        //- The sampled fields and their point interpolations
        std::unique_ptr<volVectorField> frozenU_;
        tmp<volTensorField> gradU_;
        const volTensorField* ownGrad_;
        std::unique_ptr<interpolationCellPoint<vector>> interpU_;
        std::unique_ptr<interpolationCellPoint<tensor>> interpGradU_;
        const volVectorField* builtFrom_;
        label builtFromEvent_;
        const volTensorField* builtGrad_;
        label builtGradEvent_;

        //- U and grad(U) for the points' tetrahedra alone, in use for the
        //  current call when useLocal_
        LocalCellPointInterpolation local_;
        bool useLocal_;

        //- FIBERFOAM_MESH_WIDE_SAMPLING set: never local_ (debugging)
        const bool forceMeshWide_;

        Costs costs_;


    // Private Member Functions

        //- Point in the tetrahedron (the acceptance of cellPointWeight);
        //  its barycentric coordinates in w
        bool inTet
        (
            const point& p,
            const tetIndices& tet,
            barycentric& w
        ) const;

        //- Cell of p reached by walking from start (-1: not reached), its
        //  tetrahedron and barycentric coordinates
        label walk
        (
            const point& p,
            const label start,
            tetIndices& tet,
            barycentric& w
        ) const;

        //- Point in a tetrahedron of celli: its tetrahedron and barycentric
        //  coordinates (the acceptance of cellPointWeight)
        bool inCell
        (
            const point& p,
            const label celli,
            const label tetFaceHint,
            const label tetPtHint,
            tetIndices& tet,
            barycentric& w
        ) const;

        //- The tetrahedron of celli nearest to p (p found in celli by the
        //  octree, but on none of its tetrahedra to rounding)
        void nearestTet
        (
            const point& p,
            const label celli,
            tetIndices& tet,
            barycentric& w
        ) const;

        //- Cell of p (-1: not on this processor), its tetrahedron and the
        //  barycentric coordinates, from the slot's previous location
        label locateOne
        (
            const point& p,
            const label slot,
            tetIndices& tet,
            barycentric& w
        );

        //- fvc::grad(U) with the scheme of grad(<U>), out of the registry
        tmp<volTensorField> ownGradient
        (
            const volVectorField& U,
            const word& gradName
        );

        //- Build (again) grad(U) and the interpolations when U has changed:
        //  for the located points' tetrahedra alone when they allow it
        //  (useLocal_), else mesh-wide
        void update();


public:

    // Constructors

        FlowSampler(const fvMesh& mesh, const word& UName, const bool frozen);


    // Member Functions

        //- Fatal error unless the velocity field exists
        void checkFields() const;

        //- Room for the slots 0..nSlots-1 (grown once, not per slot)
        void reserveSlots(const label nSlots);

        //- Cells (on this processor, -1 elsewhere) of the points;
        //  updates the locations of the given slots
        void locate
        (
            const UList<point>& points,
            const labelUList& slots,
            labelList& cells
        );

        //- U and grad(U) (OpenFOAM's component order) at the points, the same
        //  on every processor; found[i] = number of processors holding point i
        void sample
        (
            const UList<point>& points,
            const labelUList& slots,
            List<vector>& U,
            List<tensor>& gradU,
            labelList& found
        );

        const Costs& costs() const { return costs_; }
};


} // End namespace fiberFoam
} // End namespace Foam

#endif
