/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberFoam::SegmentExchange

Description
    The processor-to-processor part of sampling in a decomposed run.

    Each processor owns and steps its own fibres (FiberCoupling). Their
    segments mostly lie in its own cells and are sampled there
    (FlowSampler::sample); the few that lie in another processor's cells
    (a fibre cut by a processor boundary) are sent to that processor, which
    locates and interpolates them (FlowSampler::answer) and sends U and
    grad(U) back. Nothing else is communicated per step: no list of the
    whole cloud, no search of points a processor does not hold.

    Where to send a point: to the processor that held the segment last time
    (with the cell and tetrahedron it was found in there, so that the search
    there starts from it), or, for a segment that has not been on another
    processor before, to every processor whose mesh bounds contain it
    (usually one). A point found by more than one processor (on a processor
    face) gets the mean of their values (they agree: the point interpolation
    is continuous across processors).

    The same exchange locates segments for output: each processor writes
    the segments in its own cells into its processorN/<time>/lagrangian
    folder, so segments of its fibres that lie elsewhere are sent there.

    All calls are collective in parallel; in a serial run nothing is sent.

SourceFiles
    SegmentExchange.C

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_SegmentExchange_H
#define fiberFoam_SegmentExchange_H

#include "fvMesh.H"
#include "boundBox.H"
#include "SegmentRoutes.H"

namespace Foam
{
namespace fiberFoam
{

class FlowSampler;

class SegmentExchange
{
    // Private data

        const fvMesh& mesh_;

        //- Every processor's mesh bounds, slightly inflated
        List<boundBox> procBounds_;

        //- Per slot (one per segment, as in FlowSampler): the other
        //  processor that held it last (-1: none) and its location there
        labelList slotProc_;
        labelList slotCell_;
        labelList slotTetFace_;
        labelList slotTetPt_;

        //- Work lists, kept to reuse their storage
        List<DynamicList<label>> sendIndex_;

        //- The questions' route, answered along it
        SegmentRoutes routes_;


    // Private Member Functions

        //- Processor bounds, once (collective)
        void prepare();

        //- Ask the other processors about the points with found[i] == 0;
        //  with sampled, U and grad(U) come back with the locations.
        //  holder[i]: processor that holds point i (-1: none); remoteCell[i]
        //  its cell there
        void ask
        (
            FlowSampler& sampler,
            const UList<point>& points,
            const labelUList& slots,
            const bool sampled,
            List<vector>& U,
            List<tensor>& gradU,
            labelList& found,
            labelList& holder,
            labelList& remoteCell
        );


public:

    // Constructors

        explicit SegmentExchange(const fvMesh& mesh);


    // Member Functions

        //- Room for the slots 0..nSlots-1
        void reserveSlots(const label nSlots);

        //- Locations of the slots start..start+n-1 forgotten
        void resetSlots(const label start, const label n);

        //- Complete the local samples (FlowSampler::sample) with those of the
        //  points that lie on other processors: found[i] becomes the number
        //  of processors holding point i (0: outside the mesh), holder[i] the
        //  lowest of them (-1: none)
        void complete
        (
            FlowSampler& sampler,
            const UList<point>& points,
            const labelUList& slots,
            List<vector>& U,
            List<tensor>& gradU,
            labelList& found,
            labelList& holder
        );

        //- Processor (-1: none) and cell there of every point, from the local
        //  cells (FlowSampler::locate; -1 where not here)
        void holders
        (
            FlowSampler& sampler,
            const UList<point>& points,
            const labelUList& slots,
            const labelUList& localCells,
            labelList& holder,
            labelList& holderCell
        );
};


} // End namespace fiberFoam
} // End namespace Foam

#endif
