/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "CoreCloud.H"
#include "error.H"

#include <algorithm>
#include <string>

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

void Foam::fiberFoam::checkStatus
(
    fiberfoam_status status,
    const char* what,
    const fiberfoam_cloud* cloud,
    const dictionary* dict
)
{
    if (status == FIBERFOAM_OK)
    {
        return;
    }

    char buf[4096];
    size_t written = 0;
    const fiberfoam_status got =
        cloud
      ? fiberfoam_cloud_last_error(cloud, buf, sizeof(buf), &written)
      : fiberfoam_last_error(buf, sizeof(buf), &written);
    const std::string message =
        (got == FIBERFOAM_OK && written > 0)
      ? std::string(buf, std::min(written, sizeof(buf) - 1))
      : std::string("(no message from the core)");
    const char* desc = fiberfoam_status_description(status);

    if (dict)
    {
        FatalIOErrorInFunction(*dict)
            << "fiberfoam core: " << what << " failed with status "
            << int(status) << " (" << (desc ? desc : "unknown status")
            << "):" << nl << "    " << message.c_str() << nl
            << exit(FatalIOError);
    }
    else
    {
        FatalErrorInFunction
            << "fiberfoam core: " << what << " failed with status "
            << int(status) << " (" << (desc ? desc : "unknown status")
            << "):" << nl << "    " << message.c_str() << nl
            << exit(FatalError);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fiberFoam::CoreCloud::CoreCloud
(
    const fiberfoam_cloud_params& params,
    const dictionary& dict
)
:
    cloud_(),
    beforeFailure_()
{
    fiberfoam_cloud* raw = nullptr;
    checkStatus
    (
        fiberfoam_cloud_new(&params, &raw), "fiberfoam_cloud_new", nullptr,
        &dict
    );
    if (!raw)
    {
        FatalIOErrorInFunction(dict)
            << "fiberfoam core: fiberfoam_cloud_new returned no cloud"
            << exit(FatalIOError);
    }
    cloud_.reset(raw);
}


Foam::fiberFoam::CoreCloud::CoreCloud(const fiberfoam_cloud_params& params)
:
    cloud_(),
    beforeFailure_()
{
    fiberfoam_cloud* raw = nullptr;
    checkStatus
    (
        fiberfoam_cloud_new(&params, &raw), "fiberfoam_cloud_new", nullptr
    );
    if (!raw)
    {
        FatalErrorInFunction
            << "fiberfoam core: fiberfoam_cloud_new returned no cloud"
            << exit(FatalError);
    }
    cloud_.reset(raw);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fiberFoam::CoreCloud::check
(
    fiberfoam_status status,
    const char* what,
    const dictionary* dict
) const
{
    if (status != FIBERFOAM_OK && !dict && beforeFailure_)
    {
        // The run ends here: what is due before it ends (the rows written
        // since the last write time) goes first
        beforeFailure_();
    }
    checkStatus(status, what, cloud_.get(), dict);
}


size_t Foam::fiberFoam::CoreCloud::addFiber
(
    const fiberfoam_fiber_params& params,
    const char* what,
    const dictionary* dict
)
{
    size_t index = 0;
    check(fiberfoam_cloud_add_fiber(cloud_.get(), &params, &index), what, dict);
    return index;
}


void Foam::fiberFoam::CoreCloud::replaceFiber
(
    const size_t fiber,
    const fiberfoam_fiber_params& params,
    const char* what,
    const dictionary* dict
)
{
    check
    (
        fiberfoam_cloud_replace_fiber(cloud_.get(), fiber, &params), what, dict
    );
}


void Foam::fiberFoam::CoreCloud::deactivateFiber(const size_t fiber)
{
    check
    (
        fiberfoam_cloud_deactivate_fiber(cloud_.get(), fiber),
        "fiberfoam_cloud_deactivate_fiber"
    );
}


void Foam::fiberFoam::CoreCloud::restoreFiber
(
    const size_t fiber,
    const std::vector<fiberfoam_segment_state>& segments,
    const char* what,
    const dictionary* dict
)
{
    check
    (
        fiberfoam_cloud_restore_fiber
        (
            cloud_.get(), fiber, segments.data(), segments.size()
        ),
        what, dict
    );
}


::fiberfoam_fiber_diagnostics Foam::fiberFoam::CoreCloud::diagnostics
(
    const size_t fiber
) const
{
    fiberfoam_fiber_diagnostics d = fiberfoam_fiber_diagnostics();
    check
    (
        fiberfoam_cloud_fiber_diagnostics(cloud_.get(), fiber, &d),
        "fiberfoam_cloud_fiber_diagnostics"
    );
    return d;
}


::fiberfoam_time_step_limits Foam::fiberFoam::CoreCloud::timeStepLimits
(
    const size_t fiber
) const
{
    fiberfoam_time_step_limits l = fiberfoam_time_step_limits();
    check
    (
        fiberfoam_cloud_time_step_limits(cloud_.get(), fiber, &l),
        "fiberfoam_cloud_time_step_limits"
    );
    return l;
}


size_t Foam::fiberFoam::CoreCloud::segmentCount() const
{
    size_t n = 0;
    check
    (
        fiberfoam_cloud_segment_count(cloud_.get(), &n),
        "fiberfoam_cloud_segment_count"
    );
    return n;
}


void Foam::fiberFoam::CoreCloud::segmentCentres
(
    std::vector<double>& centres
) const
{
    // The caller sizes the buffer: the core checks that it holds as many
    // segments
    if (!centres.empty())
    {
        check
        (
            fiberfoam_cloud_segment_centres
            (
                cloud_.get(), centres.data(), centres.size()
            ),
            "fiberfoam_cloud_segment_centres"
        );
    }
}


void Foam::fiberFoam::CoreCloud::resolveWallContacts
(
    const size_t fiber,
    const std::vector<fiberfoam_wall_contact>& contacts
)
{
    check
    (
        fiberfoam_cloud_resolve_wall_contacts
        (
            cloud_.get(), fiber, contacts.data(), contacts.size(), nullptr
        ),
        "fiberfoam_cloud_resolve_wall_contacts"
    );
}


bool Foam::fiberFoam::CoreCloud::stickFiber
(
    const size_t fiber,
    const size_t segment
)
{
    int32_t stuck = 0;
    check
    (
        fiberfoam_cloud_stick_fiber(cloud_.get(), fiber, segment, &stuck),
        "fiberfoam_cloud_stick_fiber"
    );
    return stuck != 0;
}


void Foam::fiberFoam::CoreCloud::setTwoWayCellSize
(
    const size_t fiber,
    const double cellSize
)
{
    check
    (
        fiberfoam_cloud_set_two_way_cell_size(cloud_.get(), fiber, cellSize),
        "fiberfoam_cloud_set_two_way_cell_size"
    );
}


void Foam::fiberFoam::CoreCloud::segmentStates
(
    std::vector<fiberfoam_segment_state>& states
) const
{
    states.assign(segmentCount(), fiberfoam_segment_state());
    if (!states.empty())
    {
        check
        (
            fiberfoam_cloud_segment_states
            (
                cloud_.get(), states.data(), states.size()
            ),
            "fiberfoam_cloud_segment_states"
        );
    }
}


void Foam::fiberFoam::CoreCloud::bookReactions(const bool on)
{
    check
    (
        fiberfoam_cloud_book_reactions(cloud_.get(), on ? 1 : 0),
        "fiberfoam_cloud_book_reactions"
    );
}


void Foam::fiberFoam::CoreCloud::setContacts
(
    const fiberfoam_contact_params& params
)
{
    check
    (
        fiberfoam_cloud_set_contacts(cloud_.get(), &params),
        "fiberfoam_cloud_set_contacts"
    );
}


void Foam::fiberFoam::CoreCloud::setContactBox(const double* size)
{
    check
    (
        fiberfoam_cloud_set_contact_box(cloud_.get(), size, 0),
        "fiberfoam_cloud_set_contact_box"
    );
}


void Foam::fiberFoam::CoreCloud::setContactOrder
(
    const std::vector<uint64_t>& keys
)
{
    check
    (
        fiberfoam_cloud_set_contact_order(cloud_.get(), keys.data(), keys.size()),
        "fiberfoam_cloud_set_contact_order"
    );
}


fiberfoam_contact_totals Foam::fiberFoam::CoreCloud::contactCensus
(
    const size_t active,
    std::vector<fiberfoam_fiber_contacts>* fibers
) const
{
    if (fibers)
    {
        fibers->resize(active);
    }
    fiberfoam_contact_totals totals = fiberfoam_contact_totals();
    check
    (
        fiberfoam_cloud_contact_census
        (
            cloud_.get(), fibers ? fibers->data() : nullptr,
            fibers ? fibers->size() : 0, &totals
        ),
        "fiberfoam_cloud_contact_census"
    );
    return totals;
}


double Foam::fiberFoam::CoreCloud::contactStepLimit() const
{
    double limit = 0;
    check
    (
        fiberfoam_cloud_contact_step_limit(cloud_.get(), &limit),
        "fiberfoam_cloud_contact_step_limit"
    );
    return limit;
}


void Foam::fiberFoam::CoreCloud::contactMemory
(
    std::vector<fiberfoam_remembered_contact>& memory
) const
{
    size_t n = 0;
    check
    (
        fiberfoam_cloud_contact_memory_len(cloud_.get(), &n),
        "fiberfoam_cloud_contact_memory_len"
    );
    memory.resize(n);
    check
    (
        fiberfoam_cloud_contact_memory(cloud_.get(), memory.data(), n),
        "fiberfoam_cloud_contact_memory"
    );
}


std::string Foam::fiberFoam::CoreCloud::restoreContactMemory
(
    const std::vector<fiberfoam_remembered_contact>& memory
)
{
    const fiberfoam_status status = fiberfoam_cloud_restore_contact_memory
    (
        cloud_.get(), memory.data(), memory.size()
    );
    if (status == FIBERFOAM_OK)
    {
        return std::string();
    }
    char buf[4096];
    size_t written = 0;
    const fiberfoam_status got =
        fiberfoam_cloud_last_error(cloud_.get(), buf, sizeof(buf), &written);
    return (got == FIBERFOAM_OK && written > 0)
        ? std::string(buf, std::min(written, sizeof(buf) - 1))
        : std::string("(no message from the core)");
}


void Foam::fiberFoam::CoreCloud::recordStresslets(const bool on)
{
    check
    (
        fiberfoam_cloud_record_stresslets(cloud_.get(), on ? 1 : 0),
        "fiberfoam_cloud_record_stresslets"
    );
}


void Foam::fiberFoam::CoreCloud::reactions
(
    std::vector<fiberfoam_segment_reaction>& reactions
) const
{
    reactions.assign(segmentCount(), fiberfoam_segment_reaction());
    if (!reactions.empty())
    {
        check
        (
            fiberfoam_cloud_reactions
            (
                cloud_.get(), reactions.data(), reactions.size()
            ),
            "fiberfoam_cloud_reactions"
        );
    }
}


double Foam::fiberFoam::CoreCloud::time() const
{
    double t = 0;
    check(fiberfoam_cloud_time(cloud_.get(), &t), "fiberfoam_cloud_time");
    return t;
}


void Foam::fiberFoam::CoreCloud::setTime(const double t)
{
    check(fiberfoam_cloud_set_time(cloud_.get(), t), "fiberfoam_cloud_set_time");
}


::fiberfoam_step_report Foam::fiberFoam::CoreCloud::step
(
    const double dt,
    const std::vector<double>& velocity,
    const std::vector<double>& grad
)
{
    fiberfoam_step_report report = fiberfoam_step_report();
    check
    (
        fiberfoam_cloud_step
        (
            cloud_.get(), dt, velocity.data(), velocity.size(), grad.data(),
            grad.size(), &report
        ),
        "fiberfoam_cloud_step"
    );
    return report;
}


void Foam::fiberFoam::CoreCloud::writeVTK
(
    const fileName& dir,
    const word& name,
    const double solverTime
) const
{
    check
    (
        fiberfoam_cloud_write_vtk
        (
            cloud_.get(), dir.c_str(), name.c_str(), solverTime
        ),
        "fiberfoam_cloud_write_vtk"
    );
}


void Foam::fiberFoam::CoreCloud::writeVTK
(
    const fileName& dir,
    const word& name,
    const double solverTime,
    const std::vector<size_t>& labels
) const
{
    check
    (
        fiberfoam_cloud_write_vtk_labelled
        (
            cloud_.get(), dir.c_str(), name.c_str(), solverTime,
            labels.data(), labels.size()
        ),
        "fiberfoam_cloud_write_vtk_labelled"
    );
}


// ************************************************************************* //
