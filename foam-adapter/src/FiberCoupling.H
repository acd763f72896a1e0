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

    Every processor holds the same fibre state; the sampled values are combined
    over the processors, so every processor passes the same input to the core.

SourceFiles
    FiberCoupling.C

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_FiberCoupling_H
#define fiberFoam_FiberCoupling_H

#include "fvMesh.H"
#include "dictionary.H"
#include "fiberfoam.h"

#include "FiberDictionary.H"

#include <memory>
#include <string>
#include <vector>

namespace Foam
{
namespace fiberFoam
{

class FlowSampler;
class FiberCloudWriter;
class PeriodicImages;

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


class FiberCoupling
{
    // Private data

        const fvMesh& mesh_;
        const word name_;
        FiberDictionary config_;
        std::unique_ptr<fiberfoam_cloud, CloudDeleter> cloud_;

        //- Number of segments of each fibre, and the index of its first
        //  segment among all segments of all fibres ever added (a fixed
        //  "slot" per segment, used for the cell search hints)
        std::vector<label> fiberSegments_;
        std::vector<label> fiberSlotStart_;

        std::unique_ptr<FlowSampler> sampler_;
        std::unique_ptr<FiberCloudWriter> writer_;

        //- Work lists of a step, kept so that their storage is reused
        struct StepLists
        {
            std::vector<double> coordinates;
            List<point> centres;
            labelList slots;
            labelList fiberOf;
            labelList segmentOf;
            List<vector> U;
            List<tensor> gradU;
            labelList found;
            std::vector<double> velocity;
            std::vector<double> grad;
        };
        StepLists work_;

        //- Seconds in the core's step and segment-steps stepped, summed
        double stepSeconds_;
        label stepSegments_;

        bool fieldsChecked_;
        fiberfoam_step_report lastReport_;
        label lastWriteIndex_;


    // Private Member Functions

        void check(fiberfoam_status status, const char* what) const;

        //- Place the fibres of the dictionary, or restore them from the
        //  cloud in the start time folder; true when restored
        bool build(const dictionary& dict);

        //- FatalIOError naming the first fibre with a segment outside the mesh
        void checkInsideMesh(const dictionary& dict);

        //- Active segments (fibre by fibre) into work_: centres, slots,
        //  fibre and segment of each
        void activeSegments();

        //- Log the cost of sampling and stepping per segment-step
        void logCosts() const;

        //- Active fibre count
        label activeFibers() const;

        //- Log the smallest stability limit of the fibre time step
        void logTimeStepLimits() const;

        //- Warn (once, for all fibres) about segments with an aspect ratio
        //  l/d below FIBERFOAM_COX_FIT_MIN_ASPECT_RATIO: accepted down to 2,
        //  but Cox's fit is extrapolated there
        void warnExtrapolatedDrag() const;

        //- Write the cloud (lagrangian, VTK) at the current time
        void writeCloud();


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


    // Core access (each status checked)

        size_t fiberCount() const;
        size_t segmentCount() const;
        bool fiberActive(size_t fiber) const;
        double cloudTime() const;
        void segmentStates(std::vector<fiberfoam_segment_state>& states) const;
        fiberfoam_fiber_diagnostics diagnostics(size_t fiber) const;
        void writeVTK
        (
            const fileName& dir,
            const word& name,
            double time
        ) const;

        //- The translations of the mesh's cyclic pairs (the sampler's)
        const PeriodicImages& periodicImages() const;

        const FiberDictionary& config() const { return config_; }
        const std::vector<FiberSpec>& fibers() const { return config_.fibers(); }
};


} // End namespace fiberFoam
} // End namespace Foam

#endif
