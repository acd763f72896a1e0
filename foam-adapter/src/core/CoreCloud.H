/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberFoam::CoreCloud

Description
    The fiberfoam core's cloud (Rust, C ABI in fiberfoam.h) as the adapter
    uses it: the one owner of the handle (freed with fiberfoam_cloud_free),
    and every call's status checked.

    A status other than FIBERFOAM_OK becomes an OpenFOAM error carrying the
    core's message (fiberfoam_cloud_last_error, or fiberfoam_last_error
    before a cloud exists): a FatalIOError on the dictionary while the cloud
    is being configured (the calls given a dictionary: OpenFOAM v1912 only
    warns about a plain FatalError in a function object's constructor), a
    FatalError afterwards. Before a FatalError the failure hook runs (the
    coupling flushes the time series there, so that no row already written
    is lost).

    Fibres are referred to by their index in this cloud ("local" index).

SourceFiles
    CoreCloud.C

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_CoreCloud_H
#define fiberFoam_CoreCloud_H

#include "dictionary.H"
#include "fiberfoam.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace Foam
{
namespace fiberFoam
{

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


class CoreCloud
{
    //- Deleter of the core's cloud handle
    struct Deleter
    {
        void operator()(fiberfoam_cloud* cloud) const
        {
            fiberfoam_cloud_free(cloud);
        }
    };

    // Private data

        std::unique_ptr<fiberfoam_cloud, Deleter> cloud_;

        //- Run before a failure ends the run (FatalError)
        std::function<void()> beforeFailure_;


public:

    // Constructors

        //- A new, empty cloud (a FatalIOError on dict when the core refuses
        //  the parameters)
        CoreCloud(const fiberfoam_cloud_params& params, const dictionary& dict);

        //- A new, empty cloud (a FatalError when the core refuses them)
        explicit CoreCloud(const fiberfoam_cloud_params& params);


    // Member Functions

        //- Called before a failing status ends the run
        void onFailure(std::function<void()> hook)
        {
            beforeFailure_ = std::move(hook);
        }

        //- A status of a call on this cloud: FatalIOError on dict when
        //  given, else (after the failure hook) FatalError
        void check
        (
            fiberfoam_status status,
            const char* what,
            const dictionary* dict = nullptr
        ) const;

        //- The handle, for calls not wrapped here
        const fiberfoam_cloud* get() const { return cloud_.get(); }
        fiberfoam_cloud* get() { return cloud_.get(); }


    // Fibres (local indices)

        //- A new fibre at the end; its index
        size_t addFiber
        (
            const fiberfoam_fiber_params& params,
            const char* what,
            const dictionary* dict
        );

        //- A new fibre in the place of an inactive one
        void replaceFiber
        (
            const size_t fiber,
            const fiberfoam_fiber_params& params,
            const char* what,
            const dictionary* dict
        );

        void deactivateFiber(const size_t fiber);

        //- The fibre's state from its segments' states, in segment order
        void restoreFiber
        (
            const size_t fiber,
            const std::vector<fiberfoam_segment_state>& segments,
            const char* what,
            const dictionary* dict = nullptr
        );

        fiberfoam_fiber_diagnostics diagnostics(const size_t fiber) const;

        //- Move a fibre clear of the walls it touches and reflect its
        //  velocity (fiberfoam_cloud_resolve_wall_contacts)
        void resolveWallContacts
        (
            const size_t fiber,
            const std::vector<fiberfoam_wall_contact>& contacts
        );

        //- Stick a fibre at a segment; true when it is now held by it
        bool stickFiber(const size_t fiber, const size_t segment);

        //- The size of the cells whose flow fibre samples under two-way
        //  coupling, m, for its drag (0: the whole fibre's drag)
        void setTwoWayCellSize(const size_t fiber, const double cellSize);

        fiberfoam_time_step_limits timeStepLimits(const size_t fiber) const;


    // The whole cloud

        //- Segments of the active fibres
        size_t segmentCount() const;

        //- Centres of the active fibres' segments, 3 per segment
        void segmentCentres(std::vector<double>& centres) const;

        //- States of the active fibres' segments
        void segmentStates(std::vector<fiberfoam_segment_state>& states) const;

        //- Book what each segment gives the fluid in a step (two-way)
        void bookReactions(const bool on);

        //- Contacts between fibres (fiberfoam_cloud_set_contacts), looked
        //  for in all of space (size nullptr) or a periodic box of edges
        //  size[0..3], m
        void setContacts(const fiberfoam_contact_params& params);
        void setContactBox(const double* size);

        //- Each fibre's key in the contacts' order
        //  (fiberfoam_cloud_set_contact_order): one per fibre added
        void setContactOrder(const std::vector<uint64_t>& keys);

        //- The contacts now (a search afresh): in total, with the forces of
        //  the last step, and per active fibre into fibers when it is
        //  given (active: how many there are)
        fiberfoam_contact_totals contactCensus
        (
            const size_t active = 0,
            std::vector<fiberfoam_fiber_contacts>* fibers = nullptr
        ) const;

        //- The repulsive model's largest stable step, s (0: no limit)
        double contactStepLimit() const;

        //- What the cloud remembers of its contacts from the last step
        //  (fiberfoam_cloud_contact_memory; local fibre indices)
        void contactMemory
        (
            std::vector<fiberfoam_remembered_contact>& memory
        ) const;

        //- Restore it (a restart, after setContacts): empty when done, else
        //  the core's message (the entry named as memory[k]); on failure
        //  the cloud is unchanged, and the caller names the file it read
        std::string restoreContactMemory
        (
            const std::vector<fiberfoam_remembered_contact>& memory
        );

        //- Record each fibre's stresslet and its segments' shares (the
        //  diagnostics' and the segment states' stresslet)
        void recordStresslets(const bool on);

        //- What each active segment gave the fluid in the last step, in
        //  the order of segmentStates
        void reactions(std::vector<fiberfoam_segment_reaction>& reactions) const;

        double time() const;

        void setTime(const double t);

        //- One step of dt with the flow at the segments (3 and 9 values per
        //  segment, OpenFOAM's grad(U) order)
        fiberfoam_step_report step
        (
            const double dt,
            const std::vector<double>& velocity,
            const std::vector<double>& grad
        );

        //- The polylines of the active fibres, VTK/<...>/<name>_<i>.vtp
        void writeVTK
        (
            const fileName& dir,
            const word& name,
            const double solverTime
        ) const;

        //- The same, each fibre's polyline labelled labels[fibre] (one per
        //  fibre ever added) in the field 'fiber'
        void writeVTK
        (
            const fileName& dir,
            const word& name,
            const double solverTime,
            const std::vector<size_t>& labels
        ) const;
};


} // End namespace fiberFoam
} // End namespace Foam

#endif

// ************************************************************************* //
