/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
    FiberCoupling: coupling twoWay. The core books what each segment gives
    the fluid over a step (its impulse, minus the time integral of the drag,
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
    const label width = 4;
    const List<scalarList> arrived = work_.routes.send
    (
        width,
        [&](const label, const label k, DynamicList<scalar>& out)
        {
            const fiberfoam_segment_reaction& r = reactions[k];
            out.append(r.impulse[0]/dt);
            out.append(r.impulse[1]/dt);
            out.append(r.impulse[2]/dt);
            out.append
            (
                (r.coefficient[0] + r.coefficient[4] + r.coefficient[8])/(3*dt)
            );
        }
    );

    // In the order of work_.here: this processor's own first, then the
    // others' in processor order (segmentsToHolders)
    DynamicList<point>& points = work_.depositPoints;
    DynamicList<vector>& forces = work_.depositForces;
    DynamicList<scalar>& coefficients = work_.depositCoefficients;
    points.clear();
    forces.clear();
    coefficients.clear();
    const label me = Pstream::myProcNo();
    for (label n = -1; n < Pstream::nProcs(); ++n)
    {
        const label q = n < 0 ? me : n;
        if (n == me)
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
    deposit_->deposit(points, work_.hereCells, forces, coefficients);
}


// ************************************************************************* //
