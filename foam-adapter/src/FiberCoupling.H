/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberFoam::FiberCoupling

Description
    The coupling of one fibre cloud of the fiberfoam core (Rust, C ABI in
    fiberfoam.h) to an OpenFOAM flow.

    The orchestration of a step; each concern has a class of its own:
    the core's cloud (core/CoreCloud: the handle, every status checked),
    which fibres this processor owns (parallel/FiberOwnership), locating
    and interpolating (sampling/FlowSampler), segments on other processors
    (parallel/SegmentExchange), output (output/), the dictionary
    (dictionary/).

    Each execute(): sample U and grad(U) at the segment centres
    (FlowSampler, SegmentExchange), apply the out-of-mesh policy, hand over
    the fibres that changed owner (FiberOwnership), advance the cloud by one
    fibre time step (fiberfoam_cloud_step), add the step to the field
    averages (FiberFieldAverage, when asked for) and, at the solver's write
    times, write the cloud (FiberCloudWriter) and the fields. write(): the
    time series of each fibre.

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
    FiberCouplingLog.C (the log's reports: costs, time-step limits, warnings)
    FiberCouplingRestart.C (a restore checked against the dictionary)
    FiberCouplingSegments.C (the segments to the processors of their cells)
    FiberCouplingTwoWay.C (coupling twoWay: the force deposited)

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_FiberCoupling_H
#define fiberFoam_FiberCoupling_H

#include "fvMesh.H"
#include "dictionary.H"
#include "fiberfoam.h"

#include "CoreCloud.H"
#include "FiberDictionary.H"
#include "FiberCloudWriter.H"
#include "FiberFields.H"
#include "ExitPatches.H"
#include "PatchInteraction.H"
#include "WallContacts.H"
#include "TurbulentDispersion.H"
#include "FiberFieldAverage.H"
#include "FiberInjection.H"
#include "CloudRestart.H"
#include "FiberOwnership.H"
#include "SegmentRoutes.H"
#include "TetLocation.H"
#include "DynamicList.H"

#include <map>
#include <memory>
#include <vector>

namespace Foam
{
namespace fiberFoam
{

class FlowSampler;
class SegmentExchange;
class FiberForceDeposit;
class ContactClusters;

class FiberCoupling
{
    // Private data

        const fvMesh& mesh_;
        const word name_;
        FiberDictionary config_;
        CoreCloud cloud_;
        std::unique_ptr<FlowSampler> sampler_;
        std::unique_ptr<SegmentExchange> exchange_;
        std::unique_ptr<FiberOwnership> ownership_;
        std::unique_ptr<FiberCloudWriter> writer_;
        std::unique_ptr<FiberFields> fields_;
        ExitPatches exits_;
        PatchInteraction interaction_;
        WallContacts walls_;
        TurbulentDispersion dispersion_;

        //- Fibres stuck to a wall: fibre index -> the segment held (the
        //  same on every processor)
        std::map<label, label> stuck_;
        //- The time averages of the fields (null when not asked for)
        std::unique_ptr<FiberFieldAverage> average_;
        //- Fibres injected over time (null without 'injection')
        std::unique_ptr<FiberInjection> injection_;
        //- coupling twoWay: the segments' force on the fluid, for the
        //  fvOption fiberForceSource (null for oneWay)
        //- coupling twoWay: the warning of fibres thick against their cells
        //  given
        bool warnedThickOnMesh_ = false;

        std::unique_ptr<FiberForceDeposit> deposit_;

        //- Contacts in a decomposed run: the processor to step each fibre
        //  (null serial, or without contacts)
        std::unique_ptr<ContactClusters> clusters_;
        //- Read at a restart, restored before the first step (the fibres'
        //  dictionary indices)
        std::vector<fiberfoam_remembered_contact> pendingMemory_;
        fileName pendingMemoryFile_;
        //- Whether the first step with contacts is still to come (the
        //  pairs at the start are logged then, when each cluster is on
        //  one processor)
        bool contactsStarting_ = true;
        //- Remembered contact points sent with their fibres to another
        //  processor since the last write time
        label carriedSinceWrite_ = 0;

        //- Work lists of a step, kept so that their storage is reused
        struct StepLists
        {
            ActiveSegments segments;
            List<vector> U;
            List<tensor> gradU;
            labelList found;
            labelList holder;
            labelList sampleStart;
            std::vector<double> velocity;
            std::vector<double> grad;
            DynamicList<SeriesRow> seriesRows;
            //- With contacts: each fibre's contacts for its series row
            std::vector<fiberfoam_fiber_contacts> fiberContacts;
            //- Each segment to the processor holding it (the cloud's output)
            SegmentRoutes routes;
            //- The fibres here for the dispersion and their fluctuations
            DynamicList<TurbulentDispersion::FiberSample> dispersed;
            std::map<label, label> middleCell;
            List<vector> fluctuation;
            //- The states of the fibres here and their wall contacts
            std::vector<fiberfoam_segment_state> wallStates;
            //- Contacts in a decomposed run: the states of the segments
            //  here before the step, and the processor to step each fibre
            std::vector<fiberfoam_segment_state> clusterStates;
            labelList stepper;
            DynamicList<WallContacts::Contact> wallContacts;
            //- The states of the segments of the fibres here (their
            //  fibres' dictionary indices), and the time index they are of
            std::vector<fiberfoam_segment_state> states;
            label statesIndex = -1;
            //- The states of the segments in this processor's cells and
            //  their cells, and the time index they are of
            std::vector<fiberfoam_segment_state> here;
            DynamicList<label> hereCells;
            //- Their tetrahedra where this processor located them (cell
            //  -1 for those located elsewhere)
            DynamicList<TetLocation> hereLocations;
            label hereIndex = -1;
            //- Two-way: what the segments of the fibres here gave the
            //  fluid, and the segments in this processor's cells (their
            //  images, forces and drag coefficients)
            std::vector<fiberfoam_segment_reaction> reactions;
            DynamicList<point> depositPoints;
            DynamicList<vector> depositForces;
            DynamicList<scalar> depositCoefficients;
        };
        StepLists work_;

        //- Seconds in the core's step and segment-steps stepped, summed
        double stepSeconds_;
        label stepSegments_;

        //- Seconds in writing the time series, and the cloud after the start
        //  (the initial cloud is set-up), summed
        double seriesSeconds_;
        double cloudSeconds_;

        //- Seconds in execute()'s own bookkeeping, summed: the segment
        //  centres from the core and their periodic images, the out-of-mesh
        //  check, the hand-over between processors, the flow packed into the
        //  core's arrays
        double bookkeepingSeconds_;

        //- Seconds in the field averages' steps (segments to their cells'
        //  processors, the sums), summed
        double averageSeconds_;

        //- coupling twoWay: seconds in the deposit (the segments to the
        //  processors holding their cells, their reactions, the spreading),
        //  summed
        double depositSeconds_ = 0;
        //- Of which locating the segments where the step left them
        double depositLocateSeconds_ = 0;

        //- What the log reports at the write times, and the warnings given
        //  (each once a run)
        struct Watch
        {
            //- Fibres removed since the last write time, and in all
            label removedSinceWrite = 0;
            label removedInAll = 0;
            bool removalWarned = false;
            //- The largest fibre Courant number since the last write time
            //  (cubed: no root per segment), where
            scalar courantCubed = 0;
            point courantAt = Zero;
            label courantFibre = -1;
            bool courantWarned = false;
            bool bendWarned = false;
            bool frozenChecked = false;
            //- The time index whose write time logged the elastoviscous
            //  numbers (end() may come to the same write time again)
            label elastoviscousTimeIndex = -1;
            //- Fibres that left the mesh in this run, per patch index
            std::map<label, label> leftThrough;
            //- Segment contacts with walls (rebound and stick patches) on
            //  this processor since the last write time and in all, per
            //  patch index; fibres stuck in all
            std::map<label, label> contactsSinceWrite;
            std::map<label, label> contactsInAll;
            label stuckInAll = 0;
        };
        Watch watch_;

        bool fieldsChecked_;
        fiberfoam_step_report lastReport_;
        label lastWriteIndex_;


    // Private Member Functions

        //- Place the fibres of the dictionary, or restore them from the
        //  cloud in the start time folder; true when restored
        bool build(const dictionary& dict);

        //- Remove fibres with a segment outside the mesh (or stop, by the
        //  out-of-mesh policy); the removals are announced on every processor
        void removeOutOfMesh();

        //- After a step: the fibres that touch rebound or stick patches
        //  moved clear and rebounded, or stuck (announced on every
        //  processor). Collective
        void touchWalls();

        //- The fibres stuck to walls held again where they are owned now
        //  (a fibre handed to another processor is built from its
        //  definition)
        void holdStuck();

        //- The turbulent fluctuation of each fibre here added to the flow
        //  sampled at its segments (sampleStart: where each local fibre's
        //  samples begin). Collective
        void disperse(const scalar dt, const labelList& sampleStart);

        //- Active fibre count, over all processors
        label activeFibers() const;

        //- The states of the segments of the fibres here, with their
        //  fibres' dictionary indices, into work_.states (once a time step)
        void collectStates();

        //- Each segment (of collectStates) to the processor whose cell
        //  holds it: work_.here and work_.hereCells (once a time step).
        //  Collective
        void segmentsToHolders();

        //- At a write time, after the step: remove the fibres that left the
        //  mesh in it (a segment found on no processor), so that the cloud
        //  written (and averaged) holds whole fibres only, as a restart
        //  needs them. Collective
        void removeLeftBeforeWrite();
        // Contacts between fibres (FiberCouplingContacts.C)

            //- A 'contacts' dictionary: the core's contacts on, where they
            //  are looked for; in a decomposed run the clusters of fibres
            //  that may touch (ContactClusters)
            void startContacts(const dictionary& dict);

            //- The contacts now and the last step's forces, in the log
            //  (summed over the processors). Collective
            void logContacts();

            //- At a restart, after startContacts: what the cloud remembered
            //  of its contacts (uniform/lagrangian/<cloud>/contactMemory)
            //  read, to be restored before the first step, so that friction
            //  steps on as in the uninterrupted run; a missing file is a
            //  warning, a bad one a FatalIOError
            void restoreContacts(const dictionary& dict);

            //- Before each step, with contacts on: in a decomposed run each
            //  fibre to the processor stepping its cluster, with what the
            //  contacts remember of it; the contacts' order by the fibres'
            //  dictionary indices; at the first step the memory read at a
            //  restart restored and the pairs touching at the start logged.
            //  Collective
            void handOverWithContacts(const scalar dt, labelList& sampleStart);

            //- The remembered contacts arrived with fibres from other
            //  processors, or read at a restart (restart), restored for
            //  the fibres here (dictionary indices to local). Collective
            void restoreArrivedMemory
            (
                const std::vector<fiberfoam_remembered_contact>& arrived,
                const bool restart
            );

            //- The contacts now, summed over the processors. Collective
            fiberfoam_contact_totals reducedCensus() const;

            //- After each step in a decomposed run: every fibre stayed in
            //  the box its cluster was found with. Collective
            void checkClustersHeld();

            //- At a write time: that memory (every processor's, by the
            //  fibres' dictionary indices), beside the restart properties.
            //  Collective
            void writeContactMemory() const;

        // Two-way coupling (FiberCouplingTwoWay.C)

            //- coupling twoWay: the deposit registered (a fatal error when
            //  another cloud deposits into the same field) and the core
            //  booking the reactions
            void startTwoWay(const dictionary& dict);

            //- After a step: each segment's force on the fluid (its
            //  reaction over the step) spread into the deposit's fields
            //  from its cell on the processor holding it. Collective
            void depositForces(const scalar dt);

            //- The cell of each fibre's middle segment here
            //  (work_.middleCell), from this step's sampling
            void findMiddleCells();

            //- coupling twoWay: each fibre's drag outer radius from the size
            //  of its middle segment's cell (selfInteraction corrected)
            void setTwoWayDrag();

        //- Write the cloud (lagrangian, fields, VTK) at the current time
        //  (initial: the state before the first step; intoTimeFolder false:
        //  the VTK polylines alone)
        void writeCloud(const bool initial = false, const bool intoTimeFolder = true);

        //- A restore from the cloud of the start time: what the dictionary
        //  says against what the run that wrote it had (record); a
        //  FatalIOError for what cannot be restored, and for a changed
        //  placement under restart auto. The entries the restore overrides,
        //  for the log
        string checkRestore(const RestartRecord& record, const dictionary& dict) const;

        // The log (FiberCouplingLog.C)

            //- The largest fibre Courant number of this step: the flow's
            //  speed |U| at a fibre's centre (its middle segment, in this
            //  processor's cells) times dt over the cell size cbrt(V)
            void watchCourant(const scalar dt);

            //- The angles between neighbouring segments (states: the
            //  segments here, fibre by fibre, with the fibres' dictionary
            //  indices): one past maxResolvedBendAngle is warned about, once
            void watchBending
            (
                const std::vector<fiberfoam_segment_state>& states
            );

            //- With flow frozen: warn when the solver's first residuals show
            //  a flow that is not converged
            void checkFrozenFlow();

            //- At a write time: removals and the fibre Courant number since
            //  the last one
            void logWriteTime();

            //- The wall contacts per patch (since the last write time, or
            //  in all) and the stuck fibres. Collective
            void logWallContacts(const bool inAll);

            //- The cost of sampling, stepping and output per segment-step
            void logCosts() const;

            //- The smallest stability limit of the fibre time step
            void logTimeStepLimits() const;

            //- The elastoviscous number of each fibre property set (the
            //  fibres of one length, diameter and Young's modulus): at the
            //  start per unit strain rate (atStart), at the write times the
            //  range over the set's fibres in their strain rate
            void logElastoviscous(const bool atStart) const;

            //- Warn (once, for all fibres) about segments with an aspect
            //  ratio l/d below FIBERFOAM_COX_FIT_MIN_ASPECT_RATIO: accepted
            //  down to 2, but Cox's fit is extrapolated there
            void warnExtrapolatedDrag() const;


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

        const FiberDictionary& config() const { return config_; }
        const std::vector<FiberSpec>& fibers() const { return config_.fibers(); }
};


} // End namespace fiberFoam
} // End namespace Foam

#endif
