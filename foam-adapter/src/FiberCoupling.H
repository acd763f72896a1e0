/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberFoam::FiberCoupling

Description
    The coupling of one fibre cloud of the fiberfoam core (Rust, C ABI in
    fiberfoam.h) to an OpenFOAM flow.

    Owns the core's cloud handle (std::unique_ptr whose deleter calls
    fiberfoam_cloud_free) and turns every status other than FIBERFOAM_OK into
    an OpenFOAM error carrying the core's message (fiberfoam_cloud_last_error):
    a FatalIOError on the dictionary while the cloud is being configured (so
    that the run stops), a FatalError afterwards.

    Each execute(): sample U and grad(U) at the segment centres
    (FlowSampler), apply the out-of-mesh policy, advance the cloud by one fibre
    time step (fiberfoam_cloud_step). write(): the time series of each fibre
    and, at the solver's write times, the cloud (FiberCloudWriter).

    Decomposed runs: each processor owns and steps only its own fibres,
    those whose middle segment (segment N/2) lies in its cells, in its own
    core cloud. The segments of a fibre that lie on another processor are
    sampled there (SegmentExchange); a fibre whose middle segment has moved
    to another processor is handed to it with its state and its samples of
    the step, and the core builds it there in the place of a fibre it gave
    away (fiberfoam_cloud_replace_fiber), so a processor's memory and work
    follow its own fibres. Per step only the samples of the segments that
    lie on another processor and the fibres that change owner are sent.
    Output: each processor writes the segments in its own cells
    (processorN/<time>/lagrangian/<cloud>/, reconstructed by reconstructPar);
    the master writes the time series and the VTK polylines, whole, from
    the fibres every processor sends it at those times.

SourceFiles
    FiberCoupling.C

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_FiberCoupling_H
#define fiberFoam_FiberCoupling_H

#include "fvMesh.H"
#include "dictionary.H"
#include "fiberfoam.h"

#include "FiberDictionary.H"
#include "FiberCloudWriter.H"
#include "DynamicList.H"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace Foam
{
namespace fiberFoam
{

class FlowSampler;
class FiberCloudWriter;

//- Check a status of the core. On failure: the core's message (from cloud, or
//  the thread's last error when cloud is null), as a FatalIOError on dict when
//  dict is given, else as a FatalError. what names the call.
void checkStatus
(
    fiberfoam_status status,
    const char* what,
    const fiberfoam_cloud* cloud,
    const dictionary* dict = nullptr
);

//- Deleter of the core's cloud handle
struct CloudDeleter
{
    void operator()(fiberfoam_cloud* cloud) const
    {
        fiberfoam_cloud_free(cloud);
    }
};


class SegmentExchange;

class FiberCoupling
{
    // Private data

        const fvMesh& mesh_;
        const word name_;
        FiberDictionary config_;
        std::unique_ptr<fiberfoam_cloud, CloudDeleter> cloud_;

        //- Per fibre of the core's cloud on this processor ("local" index):
        //  the fibre's index in the dictionary (-1: a free place, the fibre
        //  was handed on or removed), its segment count and the first of its
        //  slots (one slot per segment: the cell search's memory)
        std::vector<label> globalOf_;
        std::vector<label> localSegments_;
        std::vector<label> localSlotStart_;
        label nextSlot_;
        label slotCapacity_;

        //- Free places of the core's cloud, by segment count
        std::map<label, std::vector<label>> freePlaces_;

        //- Per dictionary fibre: its local index here (-1: not here)
        std::vector<label> localOf_;

        std::unique_ptr<FlowSampler> sampler_;
        std::unique_ptr<SegmentExchange> exchange_;
        std::unique_ptr<FiberCloudWriter> writer_;

        //- Work lists of a step, kept so that their storage is reused
        struct StepLists
        {
            std::vector<double> coordinates;
            List<point> centres;
            labelList slots;
            labelList fiberOf;
            labelList localOf;
            labelList segmentOf;
            List<vector> U;
            List<tensor> gradU;
            labelList found;
            labelList holder;
            labelList sampleStart;
            std::vector<double> velocity;
            std::vector<double> grad;
            DynamicList<scalar> seriesValues;
            DynamicList<SeriesRow> seriesRows;
        };
        StepLists work_;

        //- Seconds in the core's step and segment-steps stepped, summed
        double stepSeconds_;
        label stepSegments_;
        //- Fibres handed to other processors, summed
        label handedOn_;

        //- Seconds in writing the time series, and the cloud after the start
        //  (the initial cloud is set-up), summed
        double seriesSeconds_;
        double cloudSeconds_;

        //- Seconds in execute()'s own bookkeeping, summed: the segment
        //  centres from the core and their periodic images, the out-of-mesh
        //  check, the hand-over between processors, the flow packed into the
        //  core's arrays
        double bookkeepingSeconds_;

        bool fieldsChecked_;
        fiberfoam_step_report lastReport_;
        label lastWriteIndex_;


    // Private Member Functions

        void check(fiberfoam_status status, const char* what) const;

        //- Middle segment of a dictionary fibre: its owner holds it
        label middleSegment(const label fiber) const;

        //- Put dictionary fibre fiber into the core's cloud here (a free
        //  place of its segment count, else a new one); its local index
        label placeFiber(const label fiber, const dictionary* dict);

        //- Take a fibre out of the core's cloud here (handed on or removed)
        void releaseFiber(const label local);

        //- Place the fibres of the dictionary, or restore them from the
        //  cloud in the start time folder; true when restored
        bool build(const dictionary& dict);

        //- The dictionary's fibres that this processor owns at the start
        //  (FatalIOError naming the first fibre with a segment outside the
        //  mesh); in batches, so that no processor builds every fibre at once
        void placeOwnFibers(const dictionary& dict);

        //- Active segments (fibre by fibre) into work_: centres, slots,
        //  fibre (dictionary and local index) and segment of each
        void activeSegments();

        //- Remove fibres with a segment outside the mesh (or stop, by the
        //  out-of-mesh policy); the removals are announced on every processor
        void removeOutOfMesh();

        //- Hand fibres whose middle segment lies on another processor to it,
        //  with their samples of this step; receive the others'. Appends the
        //  received samples to work_ and gives, per local fibre, the index of
        //  its first sample (-1: none)
        void handOver(labelList& sampleStart);

        //- Log the cost of sampling, stepping and output per segment-step
        void logCosts() const;

        //- Active fibre count, over all processors
        label activeFibers() const;

        //- Fibres this processor holds
        label activeHere() const;

        //- Their segments (the core's active segments here)
        label segmentsHere() const;

        //- Log the smallest stability limit of the fibre time step
        void logTimeStepLimits() const;

        //- Warn (once, for all fibres) about segments with an aspect ratio
        //  l/d below FIBERFOAM_COX_FIT_MIN_ASPECT_RATIO: accepted down to 2,
        //  but Cox's fit is extrapolated there
        void warnExtrapolatedDrag() const;

        //- Write the cloud (lagrangian, VTK) at the current time
        void writeCloud();

        //- The VTK polylines of every processor's fibres, written whole by
        //  the master
        void writeVTK();


public:

    // Constructors

        FiberCoupling
        (
            const fvMesh& mesh,
            const word& name,
            const dictionary& dict
        );

        ~FiberCoupling();


    // Member Functions

        //- Change of the dictionary during a run
        void read(const dictionary& dict);

        //- Advance the fibres by one solver time step
        void execute(const bool log);

        //- Write the time series; the cloud at the solver's write times
        void write();

        //- End of the run
        void end();


    // Core access (each status checked; local fibre indices)

        size_t segmentCount() const;
        double cloudTime() const;
        void segmentStates(std::vector<fiberfoam_segment_state>& states) const;
        fiberfoam_fiber_diagnostics diagnostics(size_t fiber) const;

        const FiberDictionary& config() const { return config_; }
        const std::vector<FiberSpec>& fibers() const { return config_.fibers(); }
};


} // End namespace fiberFoam
} // End namespace Foam

#endif
