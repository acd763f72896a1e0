/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
    FiberCoupling: whether a restore from the start time's cloud agrees with
    the dictionary (restart auto | yes | no).
\*---------------------------------------------------------------------------*/

#include "FiberCoupling.H"
#include "OStringStream.H"
#include "cloud.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::string Foam::fiberFoam::FiberCoupling::checkRestore
(
    const RestartRecord& record,
    const dictionary& dict
) const
{
    // The dictionary's fibres (injected ones are restored by FiberInjection)
    const std::vector<FiberSpec>& specs = config_.fibers();
    const label nFibers = config_.dictionaryFibers();
    const fileName time(mesh_.time().timeName());
    const fileName cloudDir(time/cloud::prefix/config_.cloudName());
    const fileName propsDir(time/restartProperties(config_.cloudName()).path());
    const std::string fix =
        "    To place the fibres from the dictionary instead: restart no; (or"
        " remove " + cloudDir + " and " + propsDir + "). To continue the run"
        " that wrote the cloud: give the dictionary its fibres back.";
    if (record.fibers >= 0 && record.fibers != nFibers)
    {
        FatalIOErrorInFunction(dict)
            << "Restart from " << cloudDir << ": the run that wrote it had "
            << record.fibers << " fibres; the dictionary defines " << nFibers
            << "." << nl << fix.c_str() << exit(FatalIOError);
    }
    if (record.definitions.size() != fiberRecordValues*nFibers)
    {
        // Written before the record was kept: nothing to compare
        return string();
    }
    label moved = 0;
    label firstMoved = -1;
    scalar firstDistance = 0;
    for (label fi = 0; fi < nFibers; ++fi)
    {
        const scalar* r = &record.definitions[fiberRecordValues*fi];
        const fiberfoam_fiber_params& p = specs[fi].params;
        const char* entry = nullptr;
        scalar was = 0;
        scalar is = 0;
        if (label(r[0]) != label(p.segments))
        {
            entry = "segments";
            was = r[0];
            is = p.segments;
        }
        else if (mag(r[1] - p.length) > 1e-9*p.length)
        {
            entry = "length";
            was = r[1];
            is = p.length;
        }
        if (entry)
        {
            FatalIOErrorInFunction(dict)
                << "Restart from " << cloudDir << ": fibre " << fi << " ("
                << specs[fi].name << ") had " << entry << " " << was
                << " in the run that wrote it; the dictionary gives " << is
                << ": it cannot be restored." << nl << fix.c_str()
                << exit(FatalIOError);
        }
        // The placement: a centre moved by more than a segment, or another
        // direction
        const vector c0(r[2], r[3], r[4]);
        const vector c1(p.centre[0], p.centre[1], p.centre[2]);
        vector d0(r[5], r[6], r[7]);
        vector d1(p.direction[0], p.direction[1], p.direction[2]);
        d0 /= max(mag(d0), VSMALL);
        d1 /= max(mag(d1), VSMALL);
        const scalar segment = p.length/max(label(p.segments), label(1));
        if (mag(c1 - c0) > segment || mag(d1 - d0) > 1e-6)
        {
            if (firstMoved < 0)
            {
                firstMoved = fi;
                firstDistance = mag(c1 - c0);
            }
            ++moved;
        }
    }
    if (moved == 0)
    {
        return string();
    }
    OStringStream what;
    what<< "the dictionary places " << moved << " of the " << nFibers
        << " fibres elsewhere than the run that wrote " << cloudDir
        << " (the first: fibre " << firstMoved << ", "
        << specs[firstMoved].name << ", its centre moved by " << firstDistance
        << " m or its direction changed)";
    if (config_.restart() != RestartPolicy::always)
    {
        FatalIOErrorInFunction(dict)
            << "Restart from " << cloudDir << ": " << what.str().c_str()
            << "; restoring would ignore the new placement." << nl
            << "    To place the fibres from the dictionary: restart no; (or"
            << " remove " << cloudDir << " and " << propsDir << "). To"
            << " continue from the cloud, its fibres where they are:"
            << " restart yes;" << exit(FatalIOError);
    }
    return "restart yes: the cloud's fibres override the placement of the"
        " dictionary: " + what.str();
}


// ************************************************************************* //
