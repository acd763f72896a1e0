/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
    FiberCoupling's reports in the log: the cost per segment-step at the end
    of the run, the fibre time-step limits and the drag warning at the start.
\*---------------------------------------------------------------------------*/

#include "FiberCoupling.H"
#include "FlowSampler.H"
#include "SolverPerformance.H"

#include <cmath>
#include <limits>
#include <map>
#include <tuple>

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

namespace
{

//- The largest angle between neighbouring segments that still resolves the
//  fibre's shape, rad: at 1 rad the radius of curvature (l/angle) is one
//  segment length, below which the chain no longer follows a smooth fibre
const Foam::scalar maxResolvedBendAngle = 1.0;

//- Initial residuals of the solver's first step above this: not converged
const Foam::scalar convergedResidual = 1e-3;

//- Property sets listed in the log at most; the others are counted
const Foam::label maxListedPropertySets = 8;

} // End anonymous namespace


void Foam::fiberFoam::FiberCoupling::watchCourant(const scalar dt)
{
    const labelList& cells = sampler_->cells();
    const scalarField& V = mesh_.V();
    const scalar dt3 = dt*dt*dt;
    forAll(cells, i)
    {
        const label celli = cells[i];
        // The fibre's centre: its middle segment, in its owner's cells
        if
        (
            celli < 0 || i >= work_.U.size()
         || work_.segments.segmentOf[i]
         != ownership_->middleSegment(work_.segments.fiberOf[i])
        )
        {
            continue;
        }
        const scalar u = mag(work_.U[i]);
        const scalar co3 = u*u*u*dt3/V[celli];
        if (co3 > watch_.courantCubed)
        {
            watch_.courantCubed = co3;
            watch_.courantAt = work_.segments.centres[i];
            watch_.courantFibre = work_.segments.fiberOf[i];
        }
    }
}


void Foam::fiberFoam::FiberCoupling::watchBending
(
    const std::vector<fiberfoam_segment_state>& states
)
{
    if (watch_.bendWarned)
    {
        return;
    }
    // The angle between the axes (the frames' third columns) of each pair
    // of neighbouring segments
    scalar worst = 0;
    label fibre = labelMax;
    for (size_t k = 0; k + 1 < states.size(); ++k)
    {
        const fiberfoam_segment_state& a = states[k];
        const fiberfoam_segment_state& b = states[k + 1];
        if (a.fiber != b.fiber || b.segment != a.segment + 1)
        {
            continue;
        }
        const vector za(a.frame[2], a.frame[5], a.frame[8]);
        const vector zb(b.frame[2], b.frame[5], b.frame[8]);
        const scalar angle = std::acos(max(-1.0, min(1.0, za & zb)));
        if (angle > worst)
        {
            worst = angle;
            fibre = label(a.fiber);
        }
    }
    const scalar largest = returnReduce(worst, maxOp<scalar>());
    if (largest <= maxResolvedBendAngle)
    {
        return;
    }
    if (worst != largest)
    {
        fibre = labelMax;
    }
    reduce(fibre, minOp<label>());
    watch_.bendWarned = true;
    const FiberSpec& spec = config_.fibers()[fibre];
    WarningInFunction
        << "fiberCloud " << name_ << ": fibre " << fibre << " (" << spec.name
        << ") has two neighbouring segments at " << largest << " rad to each"
        << " other (time "
        << mesh_.time().timeName() << "), past " << maxResolvedBendAngle
        << " rad: it is bent more sharply than its " << spec.params.segments
        << " segments of " << spec.params.length/spec.params.segments
        << " m resolve (radius of curvature below a segment length)." << nl
        << "    Use more segments, or a shorter fiberDeltaT / deltaT if the"
        << " flow crumples it in a step. (Said once.)" << endl;
}


void Foam::fiberFoam::FiberCoupling::checkFrozenFlow()
{
    if (watch_.frozenChecked || !config_.flowFrozen())
    {
        return;
    }
    watch_.frozenChecked = true;
    // The solver's residuals of this time step: its first, which say how far
    // from converged the frozen copy (the start time's U) was
    const dictionary& performance = mesh_.solverPerformanceDict();
    scalar worst = 0;
    word field;
    for (const entry& e : performance)
    {
        scalar r = 0;
        if (e.keyword() == config_.UName())
        {
            const List<SolverPerformance<vector>> sp(e.stream());
            r = sp.size() ? cmptMax(sp.first().initialResidual()) : 0;
        }
        else if (e.keyword() == "p" || e.keyword() == "p_rgh")
        {
            const List<SolverPerformance<scalar>> sp(e.stream());
            r = sp.size() ? sp.first().initialResidual() : 0;
        }
        if (r > worst)
        {
            worst = r;
            field = e.keyword();
        }
    }
    if (worst > convergedResidual)
    {
        WarningInFunction
            << "fiberCloud " << name_ << ": flow frozen, but the solver's first"
            << " step starts from a flow that is not converged (initial"
            << " residual of " << field << " " << worst << ", above "
            << convergedResidual << "): the fibres follow the flow of time "
            << sampler_->frozenTime() << " for the whole run." << nl
            << "    Converge the flow first (or use flow live;)." << endl;
    }
}


void Foam::fiberFoam::FiberCoupling::logWriteTime()
{
    // The largest fibre Courant number since the last write time, where
    const scalar co = std::cbrt(returnReduce(watch_.courantCubed, maxOp<scalar>()));
    if (co > 0)
    {
        label fibre =
            (std::cbrt(watch_.courantCubed) == co) ? watch_.courantFibre : labelMax;
        reduce(fibre, minOp<label>());
        vector at = (fibre == watch_.courantFibre) ? watch_.courantAt : vector::zero;
        reduce(at, sumOp<vector>());
        Info<< "fiberCloud " << name_ << ": fibre Courant number (flow speed"
            << " at a fibre centre x fibre time step / cell size) up to " << co
            << " since the last write time, fibre " << fibre << " at " << at
            << nl;
        if (co > 1 && !watch_.courantWarned)
        {
            watch_.courantWarned = true;
            WarningInFunction
                << "fiberCloud " << name_ << ": fibre centres move up to " << co
                << " cells per fibre time step (fibre " << fibre << " near "
                << at << "): the flow is sampled only where they are at the"
                << " start of each step, so they skip over what lies between."
                << nl << "    Use a shorter deltaT (or fiberDeltaT with"
                << " simpleFoam) so that they move less than a cell a step."
                << " (Said once; the log gives the largest at each write"
                << " time.)" << endl;
        }
    }
    watch_.courantCubed = 0;
    watch_.courantFibre = -1;

    if (watch_.removedSinceWrite > 0)
    {
        Info<< "fiberCloud " << name_ << ": " << watch_.removedSinceWrite
            << " fibres left the mesh since the last write time ("
            << watch_.removedInAll << " in all; each in escaped.dat)"
            << nl;
    }
    watch_.removedSinceWrite = 0;
    if (watch_.elastoviscousTimeIndex != mesh_.time().timeIndex())
    {
        watch_.elastoviscousTimeIndex = mesh_.time().timeIndex();
        logElastoviscous(false);
        logWallContacts(false);
    }
}


void Foam::fiberFoam::FiberCoupling::logWallContacts(const bool inAll)
{
    if (!interaction_.anyWalls())
    {
        return;
    }
    if (!inAll)
    {
        for (const auto& pc : watch_.contactsSinceWrite)
        {
            watch_.contactsInAll[pc.first] += pc.second;
        }
    }
    const std::map<label, label>& counts =
        inAll ? watch_.contactsInAll : watch_.contactsSinceWrite;
    // Over the patches every processor has alike (processor patches, which
    // rebound nothing, come after them and differ between processors)
    const polyBoundaryMesh& patches = mesh_.boundaryMesh();
    labelList perPatch(patches.nNonProcessor(), 0);
    for (const auto& pc : counts)
    {
        perPatch[pc.first] += pc.second;
    }
    Pstream::listCombineGather(perPatch, plusEqOp<label>());
    Pstream::listCombineScatter(perPatch);
    const label total = sum(perPatch);
    Info<< "fiberCloud " << name_ << ": " << total << " segment contacts with"
        << " walls " << (inAll ? "in this run" : "since the last write time");
    if (total > 0)
    {
        Info<< " (";
        bool first = true;
        forAll(perPatch, patchi)
        {
            if (perPatch[patchi] > 0)
            {
                Info<< (first ? "" : ", ") << patches[patchi].name() << ' '
                    << perPatch[patchi];
                first = false;
            }
        }
        Info<< ")";
    }
    Info<< "; " << label(stuck_.size()) << " fibres stuck to walls" << nl;
    if (!inAll)
    {
        watch_.contactsSinceWrite.clear();
    }
}


void Foam::fiberFoam::FiberCoupling::logElastoviscous(const bool atStart) const
{
    // The property sets, in the order of their first fibre (the same on
    // every processor: from the dictionary)
    const std::vector<FiberSpec>& specs = config_.fibers();
    std::map<std::tuple<double, double, double>, label> setOf;
    labelList setOfFiber(label(specs.size()), -1);
    DynamicList<label> firstFiber;
    for (size_t fi = 0; fi < specs.size(); ++fi)
    {
        const fiberfoam_fiber_params& p = specs[fi].params;
        const auto key = std::make_tuple(p.length, p.diameter, p.youngs_modulus);
        auto it = setOf.find(key);
        if (it == setOf.end())
        {
            it = setOf.emplace(key, firstFiber.size()).first;
            firstFiber.append(label(fi));
        }
        setOfFiber[label(fi)] = it->second;
    }
    const label nSets = firstFiber.size();

    // Over the active fibres of every processor: the range and the count
    scalarList lo(nSets, std::numeric_limits<scalar>::infinity());
    scalarList hi(nSets, -std::numeric_limits<scalar>::infinity());
    labelList count(nSets, 0);
    for (label lf = 0; lf < ownership_->size(); ++lf)
    {
        const label fi = ownership_->globalOf(lf);
        if (fi < 0)
        {
            continue;
        }
        const label s = setOfFiber[fi];
        ++count[s];
        if (!atStart)
        {
            const scalar mu = cloud_.diagnostics(lf).elastoviscous_number;
            lo[s] = min(lo[s], mu);
            hi[s] = max(hi[s], mu);
        }
    }
    Pstream::listCombineGather(lo, minEqOp<scalar>());
    Pstream::listCombineGather(hi, maxEqOp<scalar>());
    Pstream::listCombineGather(count, plusEqOp<label>());

    const scalar viscosity = config_.cloudParams().viscosity;
    label listed = 0;
    label unlisted = 0;
    forAll(count, s)
    {
        if (count[s] == 0)
        {
            continue;
        }
        if (listed == maxListedPropertySets)
        {
            ++unlisted;
            continue;
        }
        ++listed;
        const fiberfoam_fiber_params& p = specs[firstFiber[s]].params;
        Info<< "fiberCloud " << name_ << ": elastoviscous number of the "
            << count[s] << " fibres of length " << p.length << " m, diameter "
            << p.diameter << " m, Young's modulus " << p.youngs_modulus
            << " Pa: ";
        if (atStart)
        {
            double perRate = 0;
            checkStatus
            (
                fiberfoam_fiber_params_elastoviscous_number
                (
                    &p, viscosity, 1.0, &perRate
                ),
                "fiberfoam_fiber_params_elastoviscous_number",
                nullptr
            );
            Info<< perRate << " s times the strain rate";
        }
        else if (lo[s] == hi[s])
        {
            Info<< lo[s];
        }
        else
        {
            Info<< lo[s] << " to " << hi[s];
        }
        Info<< nl;
    }
    if (unlisted > 0)
    {
        Info<< "    (and " << unlisted << " more property sets)" << nl;
    }
    if (listed > 0 && atStart)
    {
        Info<< "    (8 pi mu gamma L^4 / (E I c), c = -ln(eps^2 e),"
            << " eps = d / 2L, gamma the largest strain rate sqrt(2 E:E) at"
            << " the fibre; in shear a fibre buckles above about 306)" << nl;
    }
}


void Foam::fiberFoam::FiberCoupling::logCosts() const
{
    const FlowSampler::Costs& c = sampler_->costs();
    label calls = c.calls;
    reduce(calls, maxOp<label>());
    if (calls == 0)
    {
        return;
    }
    // Per segment-step, in microseconds: the processors' maxima of the
    // seconds over the segment-steps of all processors
    scalar locate = c.locate;
    scalar interpolate = c.interpolate;
    scalar build = c.build;
    scalar combine = c.combine;
    scalar step = stepSeconds_;
    scalar series = seriesSeconds_;
    scalar cloud = cloudSeconds_;
    scalar output = series + cloud;
    scalar bookkeeping = bookkeepingSeconds_;
    scalar first = c.firstCall;
    reduce(first, maxOp<scalar>());
    reduce(locate, maxOp<scalar>());
    reduce(interpolate, maxOp<scalar>());
    reduce(build, maxOp<scalar>());
    reduce(combine, maxOp<scalar>());
    reduce(step, maxOp<scalar>());
    reduce(output, maxOp<scalar>());
    reduce(series, maxOp<scalar>());
    reduce(cloud, maxOp<scalar>());
    reduce(bookkeeping, maxOp<scalar>());
    const label samples = returnReduce(c.samples, sumOp<label>());
    const label answered = returnReduce(c.answered, sumOp<label>());
    const label stepped = returnReduce(stepSegments_, sumOp<label>());
    const label handedOn = returnReduce(ownership_->handedOn(), sumOp<label>());
    const label sameTet = returnReduce(c.sameTet, sumOp<label>());
    const label walked = returnReduce(c.walked, sumOp<label>());
    const label searched = returnReduce(c.searched, sumOp<label>());
    const scalar us = samples > 0 ? 1e6/scalar(samples) : 0;
    const scalar perStepped = stepped > 0 ? 1e6/scalar(stepped) : 0;
    Info<< "fiberCloud " << name_ << ": first sampling (mesh search"
        << " structures) " << 1e3*first << " ms; cost per segment-step over "
        << samples << " segment-steps (" << calls - 1
        << " steps after the first): sampling "
        << us*(locate + interpolate + build + combine) << " us (location "
        << us*locate << ", interpolation " << us*interpolate
        << ", flow structures " << us*build << " in " << c.builds
        << " mesh-wide and " << c.localBuilds << " local builds,"
        << " combination over processors " << us*combine
        << "; segments found in their previous tetrahedron " << sameTet
        << ", by walking " << walked << ", by the octree " << searched
        << "); core step " << perStepped*step
        << " us per segment-step; output (time series and cloud) "
        << perStepped*output << " us per segment-step (time series "
        << perStepped*series << ", cloud " << perStepped*cloud
        << "); bookkeeping (segment centres, hand-over, flow arrays) "
        << perStepped*bookkeeping << " us per segment-step";
    if (Pstream::parRun())
    {
        Info<< "; segments sampled for other processors " << answered
            << ", fibres handed to another processor " << handedOn;
    }
    if (deposit_)
    {
        const scalar deposits = returnReduce(depositSeconds_, maxOp<scalar>());
        const scalar locating =
            returnReduce(depositLocateSeconds_, maxOp<scalar>());
        Info<< "; two-way deposit " << perStepped*deposits
            << " us per segment-step (the segments located where the step"
            << " left them, which spares the next sampling's search, and"
            << " their states " << perStepped*locating
            << "; their reactions and the spreading "
            << perStepped*(deposits - locating) << ")";
    }
    if (average_)
    {
        const scalar averages = returnReduce(averageSeconds_, maxOp<scalar>());
        Info<< "; field averages (segments to their cells, sums) "
            << perStepped*averages << " us per segment-step over "
            << average_->steps() << " steps averaged";
    }
    Info<< endl;
}




void Foam::fiberFoam::FiberCoupling::logTimeStepLimits() const
{
    // The stiffest fibre sets the sub-step: say which and how small
    double binding = std::numeric_limits<double>::infinity();
    double explicitBending = std::numeric_limits<double>::infinity();
    label stiffest = labelMax;
    double relaxation = std::numeric_limits<double>::infinity();
    for (label lf = 0; lf < ownership_->size(); ++lf)
    {
        if (ownership_->globalOf(lf) < 0)
        {
            continue;
        }
        const fiberfoam_time_step_limits l = cloud_.timeStepLimits(lf);
        if (l.binding < binding)
        {
            binding = l.binding;
            stiffest = ownership_->globalOf(lf);
        }
        relaxation = std::min(relaxation, l.inertial_relaxation);
        explicitBending = std::min(explicitBending, l.explicit_bending);
    }
    // Over all processors: the smallest limit, and the lowest fibre index
    // among the fibres that have it
    const double localBinding = binding;
    reduce(binding, minOp<double>());
    if (localBinding != binding)
    {
        stiffest = labelMax;
    }
    reduce(stiffest, minOp<label>());
    reduce(relaxation, minOp<double>());
    reduce(explicitBending, minOp<double>());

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
            << "0.1), the connectivity forces in compression (a tension is"
            << " implicit) and the joint turn" << nl;
    }
    else
    {
        Info<< "    bending explicit (the paper's scheme): its limit binds"
            << " for stiff fibres" << nl;
    }
    if
    (
        config_.cloudParams().time_integration
     == FIBERFOAM_TIME_INTEGRATION_EXTRAPOLATED
    )
    {
        Info<< "    time integration extrapolated (Richardson, second order):"
            << " three solves per sub-step" << nl;
    }
    else
    {
        Info<< "    time integration Euler: one solve per sub-step" << nl;
    }
    if (stiffest != labelMax && std::isfinite(binding))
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
    logElastoviscous(true);
    Info<< endl;
}




void Foam::fiberFoam::FiberCoupling::warnExtrapolatedDrag() const
{
    // One message for the whole cloud (a generated cloud has many fibres
    // alike): how many fibres, and the first of them
    label nFibres = 0;
    label first = labelMax;
    label firstSegments = 0;
    scalar firstRatio = 0;
    double smallest = std::numeric_limits<double>::infinity();
    for (label lf = 0; lf < ownership_->size(); ++lf)
    {
        if (ownership_->globalOf(lf) < 0)
        {
            continue;
        }
        const fiberfoam_fiber_diagnostics d = cloud_.diagnostics(lf);
        if (d.extrapolated_drag_segments == 0)
        {
            continue;
        }
        if (ownership_->globalOf(lf) < first)
        {
            first = ownership_->globalOf(lf);
            firstSegments = label(d.extrapolated_drag_segments);
            firstRatio = d.min_segment_aspect_ratio;
        }
        ++nFibres;
        smallest = std::min(smallest, d.min_segment_aspect_ratio);
    }
    reduce(nFibres, sumOp<label>());
    if (nFibres == 0)
    {
        return;
    }
    const label localFirst = first;
    reduce(first, minOp<label>());
    if (localFirst != first)
    {
        firstSegments = 0;
        firstRatio = 0;
    }
    reduce(firstSegments, sumOp<label>());
    reduce(firstRatio, sumOp<scalar>());
    reduce(smallest, minOp<double>());
    if (Pstream::master())
    {
        WarningInFunction
            << "fiberCloud " << name_ << ": " << nFibres << " of "
            << label(config_.fibers().size()) << " fibres have segments with"
            << " an aspect ratio l/d below "
            << FIBERFOAM_COX_FIT_MIN_ASPECT_RATIO << " (fibre " << first
            << ", " << config_.fibers()[first].name << ": " << firstSegments
            << " of " << label(config_.fibers()[first].params.segments)
            << " segments, l/d " << firstRatio << "; smallest of all "
            << smallest << "). Cox's equivalent aspect ratio is extrapolated"
            << " there, so their drag is less certain; use fewer segments."
            << endl;
    }
}




// ************************************************************************* //
