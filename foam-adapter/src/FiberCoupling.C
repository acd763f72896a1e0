/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "FiberCoupling.H"
#include "FiberCloudWriter.H"
#include "FlowSampler.H"
#include "Time.H"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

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


// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * * //

Foam::fiberFoam::FiberCoupling::FiberCoupling
(
    const fvMesh& mesh,
    const word& name,
    const dictionary& dict
)
:
    mesh_(mesh),
    name_(name),
    config_(mesh, dict, name),
    cloud_(),
    fiberSegments_(),
    fiberSlotStart_(),
    sampler_
    (
        new FlowSampler(mesh, config_.UName(), config_.flowFrozen())
    ),
    writer_
    (
        new FiberCloudWriter
        (
            mesh, name, config_.cloudName(), dict, config_.writeVTK(),
            config_.maxFiberFiles()
        )
    ),
    work_(),
    stepSeconds_(0),
    stepSegments_(0),
    fieldsChecked_(false),
    lastReport_(),
    lastWriteIndex_(-1)
{
    fiberfoam_cloud* raw = nullptr;
    checkStatus
    (
        fiberfoam_cloud_new(&config_.cloudParams(), &raw),
        "fiberfoam_cloud_new", nullptr, &dict
    );
    if (!raw)
    {
        FatalIOErrorInFunction(dict)
            << "fiberfoam core: fiberfoam_cloud_new returned no cloud"
            << exit(FatalIOError);
    }
    cloud_.reset(raw);

    const bool restored = build(dict);
    if (!restored)
    {
        // The initial state, in the start time folder
        writeCloud();
    }
}


Foam::fiberFoam::FiberCoupling::~FiberCoupling()
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::fiberFoam::FiberCoupling::check
(
    fiberfoam_status status,
    const char* what
) const
{
    checkStatus(status, what, cloud_.get(), nullptr);
}


bool Foam::fiberFoam::FiberCoupling::build(const dictionary& dict)
{
    const auto setupStart = std::chrono::steady_clock::now();
    const std::vector<FiberSpec>& specs = config_.fibers();
    fiberSegments_.reserve(specs.size());
    fiberSlotStart_.reserve(specs.size());
    label slot = 0;
    for (size_t i = 0; i < specs.size(); ++i)
    {
        size_t index = 0;
        const fiberfoam_status status =
            fiberfoam_cloud_add_fiber(cloud_.get(), &specs[i].params, &index);
        if (status != FIBERFOAM_OK)
        {
            const std::string what =
                "adding fibre " + std::to_string(i) + " ('" + specs[i].name
              + "')";
            checkStatus(status, what.c_str(), cloud_.get(), &dict);
        }
        if (index != i)
        {
            FatalIOErrorInFunction(dict)
                << "fiberfoam core: fibre " << label(i) << " got index "
                << label(index) << exit(FatalIOError);
        }
        fiberSegments_.push_back(label(specs[i].params.segments));
        fiberSlotStart_.push_back(slot);
        slot += label(specs[i].params.segments);
    }
    sampler_->reserveSlots(slot);
    warnExtrapolatedDrag();

    RestartState restart;
    const label nFibers = label(specs.size());
    if
    (
        FiberCloudWriter::readCloud
        (
            mesh_, config_.cloudName(), nFibers, restart
        )
    )
    {
        label nRestored = 0;
        for (label fi = 0; fi < nFibers; ++fi)
        {
            const std::vector<fiberfoam_segment_state>& segs =
                restart.fibers[size_t(fi)];
            if (label(segs.size()) == fiberSegments_[fi])
            {
                const std::string what =
                    "restoring fibre " + std::to_string(fi) + " ('"
                  + specs[fi].name + "')";
                checkStatus
                (
                    fiberfoam_cloud_restore_fiber
                    (
                        cloud_.get(), size_t(fi), segs.data(), segs.size()
                    ),
                    what.c_str(), cloud_.get(), &dict
                );
                ++nRestored;
            }
            else
            {
                if (!restart.removed.found(fi))
                {
                    // Not a fibre that had left the mesh: the cloud and the
                    // dictionary disagree
                    FatalIOErrorInFunction(dict)
                        << "Restart: field 'segmentIndex' of "
                        << mesh_.time().timeName() << "/lagrangian/"
                        << config_.cloudName() << " holds "
                        << label(segs.size()) << " segments of fibre " << fi
                        << " (" << specs[fi].name << ") but the dictionary"
                        << " gives it " << fiberSegments_[fi] << "." << nl
                        << "    The dictionary must describe the same fibres"
                        << " as the run that wrote the cloud; remove the"
                        << " folder to start from the dictionary."
                        << exit(FatalIOError);
                }
                check
                (
                    fiberfoam_cloud_deactivate_fiber(cloud_.get(), size_t(fi)),
                    "fiberfoam_cloud_deactivate_fiber"
                );
            }
        }
        check
        (
            fiberfoam_cloud_set_time(cloud_.get(), restart.fiberTime),
            "fiberfoam_cloud_set_time"
        );
        writer_->setRemoved(restart.removed);
        Info<< "fiberCloud " << name_ << ": restored " << nRestored << " of "
            << nFibers << " fibres from " << mesh_.time().timeName()
            << "/lagrangian/" << config_.cloudName() << ", fibre time "
            << restart.fiberTime << nl;
        logTimeStepLimits();
        return true;
    }

    // Transient: the fibres share the solver's clock. Steady: fibre time
    // starts at zero and advances by fiberDeltaT per iteration.
    const double t0 = config_.steady() ? 0.0 : mesh_.time().value();
    check
    (
        fiberfoam_cloud_set_time(cloud_.get(), t0),
        "fiberfoam_cloud_set_time"
    );
    checkInsideMesh(dict);
    Info<< "fiberCloud " << name_ << ": placed " << nFibers << " fibres ("
        << label(segmentCount()) << " segments) in "
        << std::chrono::duration<double>
           (
               std::chrono::steady_clock::now() - setupStart
           ).count()
        << " s" << nl;
    logTimeStepLimits();
    return false;
}


void Foam::fiberFoam::FiberCoupling::checkInsideMesh(const dictionary& dict)
{
    activeSegments();
    const List<point>& centres = work_.centres;
    // The same segments on every processor (all hold all fibres)
    boolList inside;
    inside.setSize(centres.size());
    forAll(centres, i)
    {
        inside[i] = mesh_.findCell(centres[i]) >= 0;
    }
    // Found on any processor
    Pstream::listCombineGather(inside, orEqOp<bool>());
    Pstream::listCombineScatter(inside);
    const std::vector<FiberSpec>& specs = config_.fibers();
    forAll(inside, i)
    {
        if (!inside[i])
        {
            const label fi = work_.fiberOf[i];
            FatalIOErrorInFunction(dict)
                << "Fibre " << fi << " ('" << specs[fi].name << "') is placed"
                << " outside the mesh: its segment " << work_.segmentOf[i]
                << " is at " << centres[i] << ", outside "
                << mesh_.bounds() << " (or in no cell)." << nl
                << "    Every segment must start inside the mesh; on a"
                << " two-dimensional mesh (an 'empty' direction) the fibre"
                << " must lie within the one cell layer." << nl
                << exit(FatalIOError);
        }
    }
}


void Foam::fiberFoam::FiberCoupling::activeSegments()
{
    const label n = label(segmentCount());
    std::vector<double>& c = work_.coordinates;
    c.resize(size_t(3*n));
    if (n > 0)
    {
        check
        (
            fiberfoam_cloud_segment_centres(cloud_.get(), c.data(), c.size()),
            "fiberfoam_cloud_segment_centres"
        );
    }

    work_.centres.setSize(n);
    work_.slots.setSize(n);
    work_.fiberOf.setSize(n);
    work_.segmentOf.setSize(n);

    label k = 0;
    const label nFibers = label(fiberSegments_.size());
    for (label fi = 0; fi < nFibers; ++fi)
    {
        if (!fiberActive(size_t(fi)))
        {
            continue;
        }
        for (label s = 0; s < fiberSegments_[fi]; ++s)
        {
            if (k >= n)
            {
                break;
            }
            work_.centres[k] = point(c[3*k], c[3*k + 1], c[3*k + 2]);
            work_.slots[k] = fiberSlotStart_[fi] + s;
            work_.fiberOf[k] = fi;
            work_.segmentOf[k] = s;
            ++k;
        }
    }
    if (k != n)
    {
        FatalErrorInFunction
            << "fiberfoam core reports " << n << " active segments, the"
            << " active fibres hold " << k << exit(FatalError);
    }
}


void Foam::fiberFoam::FiberCoupling::logCosts() const
{
    const FlowSampler::Costs& c = sampler_->costs();
    if (c.calls == 0)
    {
        return;
    }
    // Per segment-step, in microseconds; the processors' maxima
    scalar locate = c.locate;
    scalar interpolate = c.interpolate;
    scalar build = c.build;
    scalar combine = c.combine;
    scalar step = stepSeconds_;
    scalar first = c.firstCall;
    reduce(first, maxOp<scalar>());
    reduce(locate, maxOp<scalar>());
    reduce(interpolate, maxOp<scalar>());
    reduce(build, maxOp<scalar>());
    reduce(combine, maxOp<scalar>());
    reduce(step, maxOp<scalar>());
    const scalar us = c.samples > 0 ? 1e6/scalar(c.samples) : 0;
    Info<< "fiberCloud " << name_ << ": first sampling (mesh search"
        << " structures) " << 1e3*first << " ms; cost per segment-step over "
        << c.samples << " segment-steps (" << c.calls - 1
        << " steps after the first): sampling "
        << us*(locate + interpolate + build + combine) << " us (location "
        << us*locate << ", interpolation " << us*interpolate
        << ", flow structures " << us*build << " in " << c.builds
        << " mesh-wide and " << c.localBuilds << " local builds,"
        << " combination over processors " << us*combine
        << "; segments found in their previous tetrahedron " << c.sameTet
        << ", by walking " << c.walked << ", by the octree " << c.searched
        << "); core step "
        << (stepSegments_ > 0 ? 1e6*step/scalar(stepSegments_) : 0)
        << " us per segment-step" << endl;
}


void Foam::fiberFoam::FiberCoupling::logTimeStepLimits() const
{
    // The stiffest fibre sets the sub-step: say which and how small
    double binding = std::numeric_limits<double>::infinity();
    double explicitBending = std::numeric_limits<double>::infinity();
    label stiffest = -1;
    double relaxation = std::numeric_limits<double>::infinity();
    for (size_t fi = 0; fi < fiberSegments_.size(); ++fi)
    {
        if (!fiberActive(fi))
        {
            continue;
        }
        fiberfoam_time_step_limits l = fiberfoam_time_step_limits();
        check
        (
            fiberfoam_cloud_time_step_limits(cloud_.get(), fi, &l),
            "fiberfoam_cloud_time_step_limits"
        );
        if (l.binding < binding)
        {
            binding = l.binding;
            stiffest = label(fi);
        }
        relaxation = std::min(relaxation, l.inertial_relaxation);
        explicitBending = std::min(explicitBending, l.explicit_bending);
    }
    const scalar dt = config_.fiberDeltaT(mesh_.time().deltaTValue());
    const bool implicitBending =
        config_.cloudParams().bending == FIBERFOAM_BENDING_IMPLICIT;
    // Which limits bind under the selected bending scheme
    if (implicitBending)
    {
        Info<< "    bending implicit: no bending time-step limit";
        if (std::isfinite(explicitBending))
        {
            Info<< " (the explicit scheme's would be " << explicitBending
                << " s, about " << label(std::ceil(dt/explicitBending))
                << " sub-steps per step)";
        }
        Info<< "; sub-steps are set by the flow strain (|L| h <= "
            << "0.1), the connectivity forces and the joint turn" << nl;
    }
    else
    {
        Info<< "    bending explicit (the paper's scheme): its limit binds"
            << " for stiff fibres" << nl;
    }
    if (stiffest >= 0 && std::isfinite(binding))
    {
        Info<< "    stability limit of the fibre time step " << binding
            << " s (fibre " << stiffest << ", "
            << config_.fibers()[stiffest].name << "); fibre time step " << dt
            << " s, so about " << label(std::ceil(dt/binding))
            << " sub-steps per step at the limit";
        if (std::isfinite(relaxation))
        {
            Info<< "; inertial relaxation time " << relaxation << " s";
        }
        Info<< nl;
    }
    Info<< endl;
}


void Foam::fiberFoam::FiberCoupling::warnExtrapolatedDrag() const
{
    // One message for the whole cloud (a generated cloud has many fibres
    // alike): how many fibres, and the first of them
    label nFibres = 0;
    label first = -1;
    fiberfoam_fiber_diagnostics firstDiagnostics = fiberfoam_fiber_diagnostics();
    double smallest = std::numeric_limits<double>::infinity();
    for (size_t fi = 0; fi < fiberSegments_.size(); ++fi)
    {
        const fiberfoam_fiber_diagnostics d = diagnostics(fi);
        if (d.extrapolated_drag_segments == 0)
        {
            continue;
        }
        if (first < 0)
        {
            first = label(fi);
            firstDiagnostics = d;
        }
        ++nFibres;
        smallest = std::min(smallest, d.min_segment_aspect_ratio);
    }
    if (nFibres > 0 && Pstream::master())
    {
        WarningInFunction
            << "fiberCloud " << name_ << ": " << nFibres << " of "
            << label(fiberSegments_.size()) << " fibres have segments with an"
            << " aspect ratio l/d below " << FIBERFOAM_COX_FIT_MIN_ASPECT_RATIO
            << " (fibre " << first << ", " << config_.fibers()[first].name
            << ": " << label(firstDiagnostics.extrapolated_drag_segments)
            << " of " << fiberSegments_[first] << " segments, l/d "
            << firstDiagnostics.min_segment_aspect_ratio
            << "; smallest of all " << smallest << "). Cox's equivalent"
            << " aspect ratio is extrapolated there, so their drag is less"
            << " certain; use fewer segments." << endl;
    }
}


Foam::label Foam::fiberFoam::FiberCoupling::activeFibers() const
{
    label n = 0;
    for (size_t fi = 0; fi < fiberSegments_.size(); ++fi)
    {
        if (fiberActive(fi))
        {
            ++n;
        }
    }
    return n;
}


void Foam::fiberFoam::FiberCoupling::writeCloud()
{
    if (lastWriteIndex_ == mesh_.time().timeIndex())
    {
        return;
    }
    lastWriteIndex_ = mesh_.time().timeIndex();

    activeSegments();

    std::vector<fiberfoam_segment_state> states;
    segmentStates(states);

    labelList cells;
    sampler_->locate(work_.centres, work_.slots, cells);
    writer_->writeCloud(*this, states, cells);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fiberFoam::FiberCoupling::read(const dictionary&)
{
    // The fibres, their material and the physics are set when the run
    // starts; a changed dictionary takes effect at the next (re)start.
    Info<< "fiberCloud " << name_ << ": the dictionary changed; the changes"
        << " take effect when the run is restarted" << endl;
}


void Foam::fiberFoam::FiberCoupling::execute(const bool log)
{
    if (!fieldsChecked_)
    {
        sampler_->checkFields();
        fieldsChecked_ = true;
    }

    const scalar dt = config_.fiberDeltaT(mesh_.time().deltaTValue());

    activeSegments();
    const List<point>& centres = work_.centres;
    const labelList& fiberOf = work_.fiberOf;
    const labelList& segmentOf = work_.segmentOf;
    const List<vector>& U = work_.U;
    const List<tensor>& gradU = work_.gradU;
    const labelList& found = work_.found;
    sampler_->sample(centres, work_.slots, work_.U, work_.gradU, work_.found);

    // Segments outside the mesh (not found on any processor)
    const std::vector<FiberSpec>& specs = config_.fibers();
    std::vector<bool> remove(fiberSegments_.size(), false);
    forAll(found, i)
    {
        if (found[i] > 0)
        {
            continue;
        }
        const label fi = fiberOf[i];
        if (config_.outOfMeshPolicy() == OutOfMeshPolicy::fatal)
        {
            FatalErrorInFunction
                << "fiberCloud " << name_ << ": segment " << segmentOf[i]
                << " of fibre " << fi << " (" << specs[fi].name << ") is"
                << " outside the mesh at position " << centres[i]
                << ", time " << mesh_.time().timeName() << nl
                << "    (outOfMeshPolicy fatal; with 'remove' the fibre is"
                << " removed and the run goes on)" << exit(FatalError);
        }
        if (!remove[fi])
        {
            remove[fi] = true;
            if (Pstream::master())
            {
                WarningInFunction
                    << "fiberCloud " << name_ << ": fibre " << fi << " ("
                    << specs[fi].name << ") left the mesh (segment "
                    << segmentOf[i] << " at " << centres[i] << ", time "
                    << mesh_.time().timeName() << "): removed" << endl;
            }
            writer_->recordRemoval(fi, specs[fi].name, segmentOf[i], centres[i]);
            check
            (
                fiberfoam_cloud_deactivate_fiber(cloud_.get(), size_t(fi)),
                "fiberfoam_cloud_deactivate_fiber"
            );
        }
    }

    // Flow at the segments of the fibres that remain
    std::vector<double>& velocity = work_.velocity;
    std::vector<double>& grad = work_.grad;
    velocity.clear();
    grad.clear();
    velocity.reserve(size_t(3*U.size()));
    grad.reserve(size_t(9*U.size()));
    forAll(U, i)
    {
        if (remove[fiberOf[i]])
        {
            continue;
        }
        for (direction c = 0; c < vector::nComponents; ++c)
        {
            velocity.push_back(U[i][c]);
        }
        // OpenFOAM's order: grad(U)_ij = dU_j/dx_i, row-major
        for (direction c = 0; c < tensor::nComponents; ++c)
        {
            grad.push_back(gradU[i][c]);
        }
    }

    fiberfoam_step_report report = fiberfoam_step_report();
    if (velocity.empty())
    {
        check
        (
            fiberfoam_cloud_set_time(cloud_.get(), cloudTime() + dt),
            "fiberfoam_cloud_set_time"
        );
        report.time = cloudTime();
    }
    else
    {
        const auto t0 = std::chrono::steady_clock::now();
        check
        (
            fiberfoam_cloud_step
            (
                cloud_.get(), dt,
                velocity.data(), velocity.size(),
                grad.data(), grad.size(),
                &report
            ),
            "fiberfoam_cloud_step"
        );
        stepSeconds_ += std::chrono::duration<double>
        (
            std::chrono::steady_clock::now() - t0
        ).count();
        stepSegments_ += label(velocity.size()/3);
    }
    lastReport_ = report;

    if (log)
    {
        Info<< "fiberCloud " << name_ << ": " << activeFibers() << " fibres, "
            << label(segmentCount()) << " segments, substeps "
            << report.max_substeps << nl << endl;
    }

    // The cloud goes into every time folder the solver writes
    if (mesh_.time().writeTime())
    {
        writeCloud();
    }
}


void Foam::fiberFoam::FiberCoupling::write()
{
    const label interval = config_.seriesInterval();
    const bool due =
        interval > 0
      ? mesh_.time().timeIndex() % interval == 0
      : mesh_.time().writeTime();
    if (!due)
    {
        return;
    }

    std::vector<word> names;
    names.reserve(config_.fibers().size());
    for (const FiberSpec& s : config_.fibers())
    {
        names.push_back(s.name);
    }
    writer_->writeSeries(*this, names);
}


void Foam::fiberFoam::FiberCoupling::end()
{
    logCosts();
    if (mesh_.time().writeTime())
    {
        writeCloud();
    }
}


// * * * * * * * * * * * * * * * * Core access * * * * * * * * * * * * * * * //

size_t Foam::fiberFoam::FiberCoupling::fiberCount() const
{
    size_t n = 0;
    check
    (
        fiberfoam_cloud_fiber_count(cloud_.get(), &n),
        "fiberfoam_cloud_fiber_count"
    );
    return n;
}


size_t Foam::fiberFoam::FiberCoupling::segmentCount() const
{
    size_t n = 0;
    check
    (
        fiberfoam_cloud_segment_count(cloud_.get(), &n),
        "fiberfoam_cloud_segment_count"
    );
    return n;
}


bool Foam::fiberFoam::FiberCoupling::fiberActive(size_t fiber) const
{
    int32_t active = 0;
    check
    (
        fiberfoam_cloud_fiber_active(cloud_.get(), fiber, &active),
        "fiberfoam_cloud_fiber_active"
    );
    return active != 0;
}


double Foam::fiberFoam::FiberCoupling::cloudTime() const
{
    double t = 0;
    check(fiberfoam_cloud_time(cloud_.get(), &t), "fiberfoam_cloud_time");
    return t;
}


void Foam::fiberFoam::FiberCoupling::segmentStates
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


::fiberfoam_fiber_diagnostics Foam::fiberFoam::FiberCoupling::diagnostics
(
    size_t fiber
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


void Foam::fiberFoam::FiberCoupling::writeVTK
(
    const fileName& dir,
    const word& name,
    double time
) const
{
    check
    (
        fiberfoam_cloud_write_vtk(cloud_.get(), dir.c_str(), name.c_str(), time),
        "fiberfoam_cloud_write_vtk"
    );
}


// ************************************************************************* //
