/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
    FiberCoupling: contacts between fibres (a 'contacts' dictionary; the
    core's contacts/, docs/contacts.md). The core finds and resolves them in
    its step; here they are switched on, told where to look (all of space, or
    a periodic box whose edges are the cyclic patches' translations),
    reported at the start and at the write times, and what the core
    remembers of them between steps written with the cloud and restored at
    a restart.
\*---------------------------------------------------------------------------*/

#include "FiberCoupling.H"
#include "CloudRestart.H"
#include "FlowSampler.H"
#include "PeriodicImages.H"
#include "Time.H"

#include <cmath>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::fiberFoam::FiberCoupling::startContacts(const dictionary& dict)
{
    if (!config_.contactsOn())
    {
        return;
    }
    if (Pstream::parRun())
    {
        FatalIOErrorInFunction(dict)
            << "fiberCloud " << name_ << ": contacts between fibres are not"
            << " yet solved in decomposed runs (the segments of the other"
            << " processors near a processor boundary are not exchanged)."
            << nl << "    Run the case serial, or leave out 'contacts'"
            << exit(FatalIOError);
    }

    // Where to look: all of space without cyclic patches; else a periodic
    // box, each cyclic translation an edge. Along a direction without one
    // (walls) the edge is three times the mesh's span: two segments in the
    // mesh are then nearer than any image of each other, and no image comes
    // within reach (docs/contacts.md)
    const PeriodicImages& images = sampler_->images();
    if (!images.periodic())
    {
        cloud_.setContactBox(nullptr);
        Info<< "fiberCloud " << name_ << ": contacts looked for in all of"
            << " space (no cyclic patches)" << nl;
    }
    else
    {
        const vector span = mesh_.bounds().span();
        double size[3] = {3*span.x(), 3*span.y(), 3*span.z()};
        bool along[3] = {false, false, false};
        forAll(images.translations(), i)
        {
            const vector& t = images.translations()[i];
            label axis = -1;
            for (direction k = 0; k < vector::nComponents; ++k)
            {
                if (std::abs(t[k]) > (1 - 1e-9)*mag(t))
                {
                    axis = k;
                }
            }
            if (axis < 0 || along[axis])
            {
                FatalIOErrorInFunction(dict)
                    << "fiberCloud " << name_ << ": contacts across cyclic"
                    << " patches need translations along the coordinate"
                    << " axes, one per axis; cyclic pair "
                    << images.pairs()[i] << " translates by " << t << nl
                    << "    Align the periodic directions with x, y and z,"
                    << " or leave out 'contacts'" << exit(FatalIOError);
            }
            along[axis] = true;
            size[axis] = mag(t);
        }
        cloud_.setContactBox(size);
        Info<< "fiberCloud " << name_ << ": contacts looked for in a periodic"
            << " box of " << vector(size[0], size[1], size[2]) << " m (";
        images.writeTranslations(Info);
        Info<< "; a direction without a cyclic pair has three times the"
            << " mesh's span, so that no image comes near)" << nl;
    }
    cloud_.setContacts(config_.contacts());
    writer_->writeContacts(true);

    const fiberfoam_contact_params& c = config_.contacts();
    const scalar limit = cloud_.contactStepLimit();
    const scalar dt = config_.fiberDeltaT(mesh_.time().deltaTValue());
    if (c.model == FIBERFOAM_CONTACTS_REPULSIVE)
    {
        Info<< "fiberCloud " << name_ << ": repulsive contacts are stable for"
            << " fibre time steps up to " << limit << " s" << nl;
        if (dt > limit)
        {
            const dictionary& cd = dict.subDict("contacts");
            FatalIOErrorInFunction(cd)
                << "fiberCloud " << name_ << ": the fibre time step " << dt
                << " s is above the repulsive model's limit " << limit
                << " s (2 zeta_eff / k: the contact stiffness), where it"
                << " blows up." << nl << "    Take a deltaT (or fiberDeltaT)"
                << " below it, or model constraint;, whose step is set by"
                << " geometry" << exit(FatalIOError);
        }
    }
    const fiberfoam_contact_totals start = cloud_.contactCensus();
    Info<< "fiberCloud " << name_ << ": at the start " << start.touching
        << " segment pairs touch and " << start.overlapping << " overlap";
    if (start.overlapping > 0)
    {
        Info<< " (pushed apart over the first steps: the constraint halves"
            << " an overlap each step)";
    }
    Info<< nl;
}


void Foam::fiberFoam::FiberCoupling::restoreContacts(const dictionary& dict)
{
    if (!config_.contactsOn())
    {
        return;
    }
    std::vector<fiberfoam_remembered_contact> memory;
    fileName file;
    if (!readContactMemory(mesh_, config_.cloudName(), memory, file))
    {
        // A warning, not an error: a cloud written by a run without
        // contacts, or before the memory was written, is a restart that
        // steps as before (every contact starts afresh)
        WarningInFunction
            << "fiberCloud " << name_ << ": restart without " << file
            << ": the contacts start afresh (no remembered forces, every"
            << " contact sticking at first). With friction the run then"
            << " differs from one that was not interrupted." << nl;
        return;
    }
    // The file holds the dictionary's fibre indices; the core's are local
    const label nFibers = label(config_.fibers().size());
    for (size_t k = 0; k < memory.size(); ++k)
    {
        fiberfoam_remembered_contact& m = memory[k];
        for (size_t* f : {&m.first_fiber, &m.second_fiber})
        {
            const label global = label(*f);
            const label local =
                global < nFibers ? ownership_->localOf(global) : label(-1);
            if (local < 0)
            {
                FatalIOErrorInFunction(dict)
                    << "Restart: " << file << ", contact point " << label(k)
                    << ": fibre " << global << " is not a fibre of this run ("
                    << nFibers << " fibres)." << nl << "    Remove " << file
                    << " to start the contacts afresh."
                    << exit(FatalIOError);
            }
            *f = size_t(local);
        }
    }
    const std::string refused = cloud_.restoreContactMemory(memory);
    if (!refused.empty())
    {
        FatalIOErrorInFunction(dict)
            << "Restart: " << file << " cannot be restored (memory[k] is"
            << " its contact point k): " << refused.c_str() << nl
            << "    Remove " << file << " to start the contacts afresh."
            << exit(FatalIOError);
    }
    label sliding = 0;
    for (const fiberfoam_remembered_contact& m : memory)
    {
        sliding += m.sliding;
    }
    Info<< "fiberCloud " << name_ << ": restored " << label(memory.size())
        << " remembered contact points (" << sliding << " sliding) from "
        << file << nl;
}


void Foam::fiberFoam::FiberCoupling::writeContactMemory() const
{
    if (!config_.contactsOn())
    {
        return;
    }
    std::vector<fiberfoam_remembered_contact> memory;
    cloud_.contactMemory(memory);
    for (fiberfoam_remembered_contact& m : memory)
    {
        m.first_fiber = size_t(ownership_->globalOf(label(m.first_fiber)));
        m.second_fiber = size_t(ownership_->globalOf(label(m.second_fiber)));
    }
    Foam::fiberFoam::writeContactMemory(mesh_, config_.cloudName(), memory);
}


void Foam::fiberFoam::FiberCoupling::logContacts() const
{
    if (!config_.contactsOn())
    {
        return;
    }
    const fiberfoam_contact_totals t = cloud_.contactCensus();
    Info<< "fiberCloud " << name_ << ": contacts: " << t.touching
        << " segment pairs touch, " << t.overlapping << " overlap, smallest"
        << " gap ";
    if (std::isfinite(t.min_gap))
    {
        Info<< t.min_gap << " m";
    }
    else
    {
        Info<< "(no pair within a diameter)";
    }
    Info<< "; in the last step " << label(t.forced_points) << " contact points"
        << " with force, normal forces " << t.normal_force << " N, friction "
        << t.friction_force << " N";
    if (config_.contacts().model == FIBERFOAM_CONTACTS_CONSTRAINT)
    {
        Info<< ", " << label(t.passes) << " passes of the solve";
    }
    Info<< nl;
}


// ************************************************************************* //
