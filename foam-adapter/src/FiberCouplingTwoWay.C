/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
    FiberCoupling: coupling twoWay. The core books what each segment gives
    the fluid over a step (its impulse, minus the time integral of the drag,
    with the fibre's drag torques carried as forces at the segment centres,
    and the time integral of the drag's resistance); after each step these,
    over the step, go with the segments to the processors whose cells hold
    them and are spread into the deposit's fields there
    (coupling/FiberForceDeposit), which the fvOption fiberForceSource adds
    to the momentum equation of the solver's next time step.
\*---------------------------------------------------------------------------*/

#include "FiberCoupling.H"
#include "FiberForceDeposit.H"
#include "FlowSampler.H"
#include "PeriodicImages.H"
#include "Time.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::fiberFoam::FiberCoupling::startTwoWay(const dictionary& dict)
{
    const word& field = config_.forceField();
    const FiberForceDeposit* other = FiberForceDeposit::find(mesh_, field);
    if (other || mesh_.foundObject<regIOobject>(field))
    {
        FatalIOErrorInFunction(dict)
            << "fiberCloud " << name_ << ": coupling twoWay deposits the force"
            << " into '" << field << "', which "
            << (other ? "fiberCloud " + other->cloudName() + " deposits into" : std::string("the mesh already holds")).c_str()
            << ": two clouds cannot write one field." << nl
            << "    Give this cloud its own field (forceField " << field
            << "2;) and add a fiberForceSource with 'field " << field
            << "2;' to fvOptions beside the first" << exit(FatalIOError);
    }
    if
    (
        config_.selfInteractionCorrected()
     && config_.cloudParams().hydrodynamics != FIBERFOAM_HYDRODYNAMICS_SLENDER_BODY
    )
    {
        FatalIOErrorInFunction(dict)
            << "fiberCloud " << name_ << ": coupling twoWay corrects the"
            << " fibres' drag for their own disturbance on the mesh, which"
            << " needs hydrodynamics slenderBody (each segment of the paper's"
            << " model is an isolated spheroid, whose drag has no outer"
            << " radius)." << nl
            << "    Use hydrodynamics slenderBody, or selfInteraction"
            << " uncorrected; to couple the paper's model as it is"
            << exit(FatalIOError);
    }
    deposit_.reset
    (
        new FiberForceDeposit
        (
            mesh_, name_, field, config_.cloudParams().fluid_density
        )
    );
    cloud_.bookReactions(true);
    Info<< "fiberCloud " << name_ << ": coupling twoWay: the fibres' force on"
        << " the fluid goes into " << field << " (N/m3) and " << field
        << "Coeff, for the fvOption fiberForceSource (the force of step n"
        << " enters the momentum equation of step n+1)" << nl;
    if (config_.selfInteractionCorrected())
    {
        double across = 0, along = 0;
        fiberfoam_two_way_radius_per_cell(&across, &along);
        Info<< "fiberCloud " << name_ << ": selfInteraction corrected: each"
            << " segment's drag is slender-body theory's out to the"
            << " spreading's radius, " << across << " dx across and " << along
            << " dx along (dx of the fibre's middle cell); the mesh flow"
            << " carries the fibre's own disturbance beyond it" << nl;
    }
}


void Foam::fiberFoam::FiberCoupling::setTwoWayDrag()
{
    if (!config_.selfInteractionCorrected())
    {
        return;
    }
    // The mesh flow the segments sample holds the fibre's own disturbance
    // beyond the spreading's radius, a fraction of the cell size dx (the
    // core's drag_two_way.rs), dx the cube root of the volume of the fibre's
    // middle cell
    double across = 0, along = 0;
    fiberfoam_two_way_radius_per_cell(&across, &along);
    const scalar perCell = min(across, along);
    const scalarField& V = mesh_.V();
    label clamped = 0;
    scalar finest = GREAT;
    for (label lf = 0; lf < ownership_->size(); ++lf)
    {
        const label fi = ownership_->globalOf(lf);
        if (fi < 0)
        {
            continue;
        }
        const auto known = work_.middleCell.find(fi);
        if (known == work_.middleCell.end())
        {
            continue;   // not located this step: the size stays
        }
        scalar dx = Foam::cbrt(V[known->second]);
        // Below outer radii of e d/2 the fibre is not slender on the mesh's
        // scale: the drag is taken at that limit, and the log says so once
        const scalar least = constant::mathematical::e*0.5
            *config_.fibers()[fi].params.diameter/perCell;
        if (dx < least)
        {
            finest = min(finest, dx/least);
            dx = least;
            ++clamped;
        }
        cloud_.setTwoWayCellSize(size_t(lf), dx);
    }
    reduce(clamped, sumOp<label>());
    if (clamped && !warnedThickOnMesh_)
    {
        reduce(finest, minOp<scalar>());
        warnedThickOnMesh_ = true;
        WarningInFunction
            << "fiberCloud " << name_ << ": " << clamped << " fibres are thick"
            << " against their cells (cells down to " << finest << " of the"
            << " size at which the spreading's radius is e d/2): their"
            << " two-way drag takes that size, and the mesh resolves scales"
            << " near the fibre's own radius, where the correction for its"
            << " self-interaction does not hold (docs/two-way.md). Coarser"
            << " cells near the fibres keep d well below dx" << endl;
    }
}


void Foam::fiberFoam::FiberCoupling::depositForces(const scalar dt)
{
    // Did a fiberForceSource read what the last deposit gave?
    deposit_->checkRead();

    // The segments after the step, each to the processor holding it
    segmentsToHolders();
    std::vector<fiberfoam_segment_reaction>& reactions = work_.reactions;
    cloud_.reactions(reactions);

    // Per segment: its force on the fluid and the drag's isotropic
    // coefficient, averaged over the step
    const auto force = [&](const fiberfoam_segment_reaction& r)
    {
        // The impulse with the fibre's drag torques carried as forces: spread
        // without them a torque-free fibre gives the fluid a rotlet
        return vector
        (
            r.spread_impulse[0], r.spread_impulse[1], r.spread_impulse[2]
        )/dt;
    };
    const auto coefficient = [&](const fiberfoam_segment_reaction& r)
    {
        return (r.coefficient[0] + r.coefficient[4] + r.coefficient[8])/(3*dt);
    };
    const label me = Pstream::myProcNo();
    const label width = 4;
    const List<scalarList> arrived = work_.routes.send
    (
        width,
        [&](const label q, const label k, DynamicList<scalar>& out)
        {
            if (q != me)
            {
                const vector f = force(reactions[k]);
                out.append(f.x());
                out.append(f.y());
                out.append(f.z());
                out.append(coefficient(reactions[k]));
            }
        }
    );

    // In the order of work_.here: this processor's own first (not packed),
    // then the others' in processor order (segmentsToHolders)
    DynamicList<point>& points = work_.depositPoints;
    DynamicList<vector>& forces = work_.depositForces;
    DynamicList<scalar>& coefficients = work_.depositCoefficients;
    points.clear();
    forces.clear();
    coefficients.clear();
    for (const label k : work_.routes.to(me))
    {
        forces.append(force(reactions[k]));
        coefficients.append(coefficient(reactions[k]));
    }
    for (label q = 0; q < Pstream::nProcs(); ++q)
    {
        if (q == me)
        {
            continue;
        }
        const scalarList& in = arrived[q];
        for (label k = 0; k + width <= in.size(); k += width)
        {
            forces.append(vector(in[k], in[k + 1], in[k + 2]));
            coefficients.append(in[k + 3]);
        }
    }
    const PeriodicImages& images = sampler_->images();
    for (const fiberfoam_segment_state& s : work_.here)
    {
        points.append
        (
            images.image(point(s.position[0], s.position[1], s.position[2]))
        );
    }
    if (points.size() != forces.size())
    {
        FatalErrorInFunction
            << "fiberCloud " << name_ << ": " << forces.size()
            << " reactions arrived for " << points.size() << " segments"
            << abort(FatalError);
    }
    deposit_->deposit
    (
        points, work_.hereCells, work_.hereLocations, forces, coefficients
    );
}


// ************************************************************************* //
