/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberFoam::FiberOwnership

Description
    Which fibres this processor owns and steps, and where they are in its
    core cloud.

    Each processor owns the fibres whose middle segment (segment N/2) lies
    in its cells and holds them in its own core cloud (CoreCloud), at a
    "local" index. A fibre whose middle segment has moved to another
    processor is handed to it with its state and its samples of the step
    (handOver), and is built there in the place of a fibre of the same
    segment count that processor gave away (fiberfoam_cloud_replace_fiber),
    so that a processor's memory and work follow its own fibres.

    Each local fibre has one "slot" per segment: the memory of the
    segment's last location, kept by the sampling (FlowSampler) and the
    exchange (SegmentExchange); a fibre built in a freed place reuses its
    slots, with their memory reset.

    In a serial run every fibre is owned here and nothing is handed over.

SourceFiles
    FiberOwnership.C

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_FiberOwnership_H
#define fiberFoam_FiberOwnership_H

#include "fvMesh.H"
#include "CoreCloud.H"
#include "FiberDictionary.H"

#include <map>
#include <vector>

namespace Foam
{
namespace fiberFoam
{

class FlowSampler;
class SegmentExchange;
class PeriodicImages;

//- The active segments of the fibres held here, fibre by fibre in local
//  index order (the core's order), with what each belongs to
struct ActiveSegments
{
    //- The centres as the fibres carry them (unwrapped), 3 per segment
    std::vector<double> coordinates;
    //- Their periodic images in the mesh (the points sampled)
    List<point> centres;
    labelList slots;
    //- Per segment: fibre (dictionary index), local fibre, segment index
    labelList fiberOf;
    labelList localOf;
    labelList segmentOf;
};


class FiberOwnership
{
    // Private data

        const fvMesh& mesh_;
        CoreCloud& cloud_;
        const std::vector<FiberSpec>& specs_;
        FlowSampler& sampler_;
        SegmentExchange& exchange_;

        //- Per local fibre: its dictionary index (-1: a free place, the
        //  fibre was handed on or removed), its segment count and its first
        //  slot
        std::vector<label> globalOf_;
        std::vector<label> localSegments_;
        std::vector<label> localSlotStart_;
        label nextSlot_;
        label slotCapacity_;

        //- Free places of the core's cloud, by segment count
        std::map<label, std::vector<label>> freePlaces_;

        //- Per fibre (dictionary index, or an injected fibre's index after
        //  them): its local index here (-1: not here); grows with the
        //  fibres injected
        std::vector<label> localOf_;

        //- Fibres handed to other processors, summed
        label handedOn_;


public:

    // Constructors

        FiberOwnership
        (
            const fvMesh& mesh,
            CoreCloud& cloud,
            const std::vector<FiberSpec>& specs,
            FlowSampler& sampler,
            SegmentExchange& exchange
        );


    // Member Functions

        //- Middle segment of a dictionary fibre: its owner holds it
        label middleSegment(const label fiber) const;

        //- Put dictionary fibre fiber into the core's cloud here (a free
        //  place of its segment count, else a new one); its local index.
        //  A failure is a FatalIOError on dict when given
        label place(const label fiber, const dictionary* dict);

        //- Take a fibre out of the core's cloud here (handed on or removed)
        void release(const label local);

        //- The dictionary's fibres that this processor owns at the start
        //  (FatalIOError naming the first fibre with a segment outside the
        //  mesh); in batches, so that no processor builds every fibre at
        //  once. Collective
        void placeOwn(const fiberfoam_cloud_params& params, const dictionary& dict);

        //- The same for the fibres first to last - 1 (fibres injected
        //  during the run, appended to the fibres' list). Collective
        void placeRange
        (
            const label first,
            const label last,
            const fiberfoam_cloud_params& params,
            const dictionary& dict
        );

        //- The active segments here
        void activeSegments(ActiveSegments& segments) const;

        //- Hand the fibres whose middle segment lies on another processor
        //  (holder: per active segment the processor holding it) to it, or
        //  with stepper (per local fibre) to that processor, with their
        //  samples of this step; take the others'. Appends the received
        //  samples to U and gradU and gives, per local fibre, the index of
        //  its first sample (-1: none). Collective
        void handOver
        (
            const ActiveSegments& segments,
            const labelUList& holder,
            List<vector>& U,
            List<tensor>& gradU,
            labelList& sampleStart,
            const labelList* stepper = nullptr
        );

        //- The dictionary indices as the contacts' order
        //  (fiberfoam_cloud_set_contact_order), free places after them
        void orderContacts() const;


    // Access

        //- Local fibres (active or free places)
        label size() const { return label(globalOf_.size()); }

        //- Dictionary index of a local fibre (-1: a free place)
        label globalOf(const label local) const { return globalOf_[local]; }

        label segmentsOf(const label local) const { return localSegments_[local]; }

        label slotStart(const label local) const { return localSlotStart_[local]; }

        //- Local index of a dictionary fibre (-1: not here)
        label localOf(const label fiber) const
        {
            return fiber < label(localOf_.size()) ? localOf_[fiber] : -1;
        }

        //- Fibres held here
        label activeHere() const;

        //- Their segments (the core's active segments here)
        label segmentsHere() const;

        //- Fibres handed to other processors so far
        label handedOn() const { return handedOn_; }
};


} // End namespace fiberFoam
} // End namespace Foam

#endif

// ************************************************************************* //
