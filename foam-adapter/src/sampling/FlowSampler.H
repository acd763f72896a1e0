/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberFoam::FlowSampler

Description
    Locates points (the segment centres) in the mesh and interpolates U and
    grad(U) there with the cellPoint scheme (CellPointInterpolation:
    interpolationCellPoint's interpolation, with point values that are right
    at coupled points in decomposed runs).

    Each point is located once per step: its cell and the tetrahedron of the
    cell's decomposition (cell centre and a face triangle) holding it, with
    its barycentric coordinates. U and grad(U) are both interpolated from
    that one location. The search starts from the point's previous
    tetrahedron (kept per "slot", one slot per segment), then walks from its
    previous cell from face to face towards the point, and only when the
    walk meets a boundary uses a mesh-wide findCell (octree); a point outside
    the bounding box of this processor's mesh is not searched. No list is
    allocated per point.

    With translational cyclic patches (PeriodicImages) a point is located
    at its periodic image in the mesh: the fibres keep unwrapped positions,
    which may lie any number of periods outside the mesh, and the image is
    the point less whole translations. The slot's previous location refers
    to the image: when a segment crosses a cyclic patch its image jumps a
    period, and it is found by the walk from its previous cell across the
    mesh (or, beyond the walk's reach, by the octree), then from its
    previous tetrahedron again. The image is the same on every processor; a
    processor that does not hold it does not find it.

    grad(U) (fvc::grad, or a registered field grad(<U>) that is up to date
    for the current time step) and the point interpolation of U and grad(U)
    (CellPointInterpolation, mesh-wide) are built again only when U (or the
    registered gradient) has changed since they were built (regIOobject
    event number). With frozen, U is copied when the function object
    starts (freeze(): the start time's U, before the solver's first step,
    the same U as uncoupledFiberFoam's) and these structures are built from
    the copy once, at the first sample, for the whole run.

    When U has changed (pisoFoam, simpleFoam: every step) and the points'
    tetrahedra touch no boundary face, only what those tetrahedra need is
    computed (LocalCellPointInterpolation: the point values at their
    vertices and, unless a registered grad(<U>) is used, the gradient in
    the cells around them, for the scheme Gauss linear only), with the
    same results as the mesh-wide build to the last bit; otherwise (a
    point near a wall, a cyclic or a processor boundary, another gradient
    scheme, a changing mesh, points so many that the cells around them
    are more than a quarter of the mesh, or a decomposed run) the
    mesh-wide build.
    Debugging switch: the environment variable
    FIBERFOAM_MESH_WIDE_SAMPLING=1 forces the mesh-wide build.

    sample() works on this processor's cells only. In parallel, points that
    lie on another processor are sent there (SegmentExchange) and answered
    with answer(), from the location that processor gave them last time
    and with the mesh-wide structures (so a decomposed run always builds
    them: the points a processor will answer are not known when it builds).

    The time spent (location, interpolation, building the flow structures,
    combination over processors) is summed for the cost report.

SourceFiles
    FlowSampler.C
    FlowSamplerLocate.C (locating points, the slots)

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_FlowSampler_H
#define fiberFoam_FlowSampler_H

#include "fvMesh.H"
#include "volFields.H"
#include "barycentric.H"
#include "boundBox.H"
#include "CellPointInterpolation.H"
#include "tetIndices.H"
#include "PeriodicImages.H"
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
        double combine = 0;     //!< exchange with other processors
        double answer = 0;      //!< other processors' points answered here
        label builds = 0;       //!< mesh-wide builds
        label localBuilds = 0;  //!< builds for the points' tetrahedra alone
        label calls = 0;
        label sameTet = 0;      //!< found in the previous tetrahedron
        label walked = 0;       //!< found by walking from the previous cell
        label searched = 0;     //!< searched with the octree
        label samples = 0;      //!< points sampled after the first call
        label answered = 0;     //!< other processors' points answered
    };


private:

    // Private data

        const fvMesh& mesh_;
        const word UName_;
        //- grad(<U>): the registered gradient's name and its scheme's
        const word gradName_;
        const bool frozen_;

        //- The translations of the cyclic pairs; points are located at
        //  their image in the mesh
        const PeriodicImages images_;

        //- Per slot: last cell on this processor (-1: not here) and the
        //  face and point of its tetrahedron
        labelList slotCell_;
        labelList slotTetFace_;
        labelList slotTetPt_;

        //- Per slot: the geometry of its tetrahedron (cell centre, the face
        //  triangle's points and labels, cell volume), copied from the mesh
        //  when the slot's tetrahedron changes, so that a segment still in
        //  it is tested (and interpolated) without reading the mesh's lists
        struct TetGeometry
        {
            point centre;
            point a;
            point b;
            point c;
            scalar volume = 0;
            triFace tri;
            //- The tetrahedron (cell -1: none held)
            label cell = -1;
            label face = -1;
            label tetPt = -1;
        };
        List<TetGeometry> slotGeometry_;

        //- Per point of the current call (kept to reuse the storage)
        labelList cells_;
        List<tetIndices> tets_;
        List<barycentric> weights_;
        //- Its tetrahedron's face triangle
        List<triFace> tris_;

        //- This processor's mesh bounds, slightly inflated
        boundBox bounds_;
        bool boundsSet_;

        //- The sampled fields and their point interpolations
        std::unique_ptr<volVectorField> frozenU_;
        tmp<volTensorField> gradU_;
        const volTensorField* ownGrad_;
        //- The point values' weights at coupled points (mesh-wide builds)
        std::unique_ptr<CoupledPointValues> coupledPoints_;
        std::unique_ptr<CellPointInterpolation<vector>> interpU_;
        std::unique_ptr<CellPointInterpolation<tensor>> interpGradU_;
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

        //- inTet with the tetrahedron's copied geometry: the same
        //  arithmetic on the same numbers
        bool inTet
        (
            const point& p,
            const TetGeometry& g,
            barycentric& w
        ) const;

        //- Does the slot hold the geometry of its previous tetrahedron?
        bool holdsGeometry(const label slot) const;

        //- The triangle of tet, the tetrahedron just found for slot; the
        //  slot's geometry copied from the mesh unless it holds tet's
        const triFace& slotTriangle(const label slot, const tetIndices& tet);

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

        //- Cell of the image of position in the mesh (-1: not on this
        //  processor), its tetrahedron and the barycentric coordinates,
        //  searched from a previous location (hintCell -1: none)
        label locateFrom
        (
            const point& position,
            const label hintCell,
            const label hintTetFace,
            const label hintTetPt,
            tetIndices& tet,
            barycentric& w
        );



        //- fvc::grad(U) with the scheme of grad(<U>), out of the registry
        tmp<volTensorField> ownGradient
        (
            const volVectorField& U,
            const word& gradName
        );

        //- The mesh-wide point interpolations of U and of gradU_
        //  (collective)
        void buildInterpolations(const volVectorField& U);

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

        //- With frozen: copy U now (once; the copy is what every sample
        //  reads). The function object calls it when it starts, so that
        //  the copy is the start time's U, before the solver's first step
        void freeze();

        //- The time the frozen copy was taken at (empty: none taken)
        fileName frozenTime() const
        {
            return frozenU_ ? frozenU_->instance() : fileName();
        }

        //- Room for the slots 0..nSlots-1 (grown once, not per slot)
        void reserveSlots(const label nSlots);

        //- Cells (on this processor, -1 elsewhere) of the points (of their
        //  periodic images); updates the locations of the given slots
        void locate
        (
            const UList<point>& points,
            const labelUList& slots,
            labelList& cells
        );

        //- Of point i of the last locate (where its cell was found): its
        //  tetrahedron, the tetrahedron's face triangle and the point's
        //  barycentric coordinates, the ones the interpolation uses
        const tetIndices& locatedTet(const label i) const { return tets_[i]; }
        const triFace& locatedTriangle(const label i) const { return tris_[i]; }
        const barycentric& locatedWeights(const label i) const
        {
            return weights_[i];
        }

        //- Locations of the slots start..start+n-1 forgotten (a new fibre
        //  took their place)
        void resetSlots(const label start, const label n);

        //- This processor's bounds and the tetrahedron base points, once;
        //  collective (every processor calls it before it locates anything)
        void prepareSearch();

        //- Cell of p on this processor (-1: none), searched by walking from
        //  hintCell (-1: none), else with the octree when p is within this
        //  processor's bounds (after prepareSearch()); not counted in the
        //  costs. For placing fibres: each segment from its neighbour's cell
        label findCell(const point& p, const label hintCell);

        //- The cell a slot's search starts from next time
        void setSlotCell(const label slot, const label celli);

        //- U and grad(U) (OpenFOAM's component order) at the points, from
        //  this processor's cells: found[i] = 1 where point i is in one of
        //  them, else 0 and U, grad(U) zero. Collective in parallel (every
        //  processor calls it once per step, with or without points).
        void sample
        (
            const UList<point>& points,
            const labelUList& slots,
            List<vector>& U,
            List<tensor>& gradU,
            labelList& found
        );

        //- Points of other processors' fibres: located from the given
        //  cells and tetrahedra (updated; -1 where not on this processor)
        //  and U, grad(U) interpolated there. Only after sample() in the
        //  same step (which brings the flow structures up to date).
        void answer
        (
            const UList<point>& points,
            labelList& cells,
            labelList& tetFaces,
            labelList& tetPts,
            List<vector>& U,
            List<tensor>& gradU
        );

        //- Seconds of exchange with other processors, for the cost report
        //  (after the first step, like the other costs: the first builds
        //  the search structures and searches every point)
        void addExchangeTime(const double seconds)
        {
            if (costs_.calls > 1)
            {
                costs_.combine += seconds;
            }
        }

        const Costs& costs() const { return costs_; }

        //- The cell of each point of the last sample() here (-1: not here)
        const labelList& cells() const { return cells_; }

        //- The periodic images of points (locate and sample use them)
        const PeriodicImages& images() const { return images_; }

        //- The velocity the fibres are sampled in: with flow frozen the
        //  copy once it is taken, else the solver's U
        const volVectorField& velocity() const
        {
            return frozenU_
                ? *frozenU_ : mesh_.lookupObject<volVectorField>(UName_);
        }
};


} // End namespace fiberFoam
} // End namespace Foam

#endif
