/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "CloudRestart.H"
#include "SegmentStateTransfer.H"
#include "ProcessorLists.H"
#include "IOField.H"
#include "IOdictionary.H"
#include "passiveParticleCloud.H"

#include <algorithm>
#include <cmath>

// * * * * * * * * * * * * * * * Local helpers * * * * * * * * * * * * * * * //

const Foam::word Foam::fiberFoam::restartPropertiesName("fiberCloudProperties");
const Foam::word Foam::fiberFoam::contactMemoryName("contactMemory");

namespace
{

using namespace Foam;

// A restart that cannot be read is a FatalIOError naming the file: OpenFOAM
// v1912 turns a FatalError thrown while it loads a function object into a
// warning and runs on without it (functionObjectList::read), while a
// FatalIOError stops the solver with exit status 1.
#define FatalRestartErrorIn(file)                                             \
    ::Foam::FatalIOError(FUNCTION_NAME, __FILE__, __LINE__, (file))

//- Read one per-segment field of the cloud on this processor (empty if none)
template<class Type>
tmp<Field<Type>> readCloudField
(
    const passiveParticleCloud& cloud,
    const word& fieldName
)
{
    IOobject io(cloud.fieldIOobject(fieldName, IOobject::MUST_READ));
    if (!io.typeHeaderOk<IOField<Type>>(true))
    {
        if (cloud.size())
        {
            FatalRestartErrorIn(io.objectPath())
                << "Restart: the cloud in " << io.path() << " has "
                << cloud.size() << " particles but no field '" << fieldName
                << "'. Remove the folder to start from the dictionary."
                << exit(FatalIOError);
        }
        return tmp<Field<Type>>(new Field<Type>());
    }
    IOField<Type> fld(io);
    if (fld.size() != cloud.size())
    {
        FatalRestartErrorIn(io.objectPath())
            << "Restart: field '" << fieldName << "' (" << io.objectPath()
            << ") has " << fld.size() << " values for " << cloud.size()
            << " particles (truncated or from another run)."
            << exit(FatalIOError);
    }
    return tmp<Field<Type>>(new Field<Type>(std::move(fld)));
}

//- An IOobject of a per-segment field of the cloud in the current time
IOobject cloudFieldIO
(
    const fvMesh& mesh,
    const word& cloudName,
    const word& field
)
{
    return IOobject
    (
        field,
        mesh.time().timeName(),
        cloud::prefix/cloudName,
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
}

//- An IOobject of a file in the cloud's restart properties' folder (read,
//  or written with NO_READ)
IOobject propertiesIO
(
    const fvMesh& mesh,
    const word& cloudName,
    const word& name,
    const IOobject::readOption read = IOobject::MUST_READ
)
{
    return IOobject
    (
        name,
        mesh.time().timeName(),
        fiberFoam::restartPropertiesLocal(cloudName),
        mesh,
        read,
        IOobject::NO_WRITE,
        false
    );
}

//- A cloud folder without this function object's fields (deleted, or
//  never written) is not a restart the fibres could be read from: a
//  FatalIOError when some processor has one. Collective
void refuseCloudWithoutFields
(
    const fvMesh& mesh,
    const word& cloudName,
    const IOobject& probe
)
{
    const fileName dir(mesh.time().timePath()/cloud::prefix/cloudName);
    if (returnReduce(isDir(dir), orOp<bool>()))
    {
        FatalRestartErrorIn(probe.objectPath())
            << "Restart: " << dir << " exists but has no field 'fiberId'"
            << " (nor "
            << fiberFoam::restartPropertiesLocal(cloudName)
              /fiberFoam::restartPropertiesName
            << "): the cloud's fields are missing." << nl
            << "    Remove the folder to start the fibres from the"
            << " dictionary (or use restart no;)." << exit(FatalIOError);
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

Foam::fileName Foam::fiberFoam::restartPropertiesLocal(const word& cloudName)
{
    return fileName("uniform")/cloud::prefix/cloudName;
}


Foam::fileName Foam::fiberFoam::restartProperties(const word& cloudName)
{
    return restartPropertiesLocal(cloudName)/restartPropertiesName;
}


void Foam::fiberFoam::writeEveryDigit(const regIOobject& object)
{
    const unsigned int precision = IOstream::defaultPrecision(17);
    object.regIOobject::writeObject
    (
        IOstream::ASCII,
        IOstream::currentVersion,
        IOstream::UNCOMPRESSED,
        true
    );
    IOstream::defaultPrecision(precision);
}


void Foam::fiberFoam::writeFiberRecord
(
    const fvMesh& mesh,
    const word& cloudName,
    const std::vector<FiberSpec>& specs
)
{
    IOField<scalar> record
    (
        propertiesIO(mesh, cloudName, "fiberRecord", IOobject::NO_READ),
        label(fiberRecordValues*specs.size())
    );
    label k = 0;
    for (const FiberSpec& spec : specs)
    {
        const fiberfoam_fiber_params& p = spec.params;
        record[k++] = p.segments;
        record[k++] = p.length;
        for (int c = 0; c < 3; ++c)
        {
            record[k++] = p.centre[c];
        }
        for (int c = 0; c < 3; ++c)
        {
            record[k++] = p.direction[c];
        }
    }
    record.write();
}


void Foam::fiberFoam::packRememberedContact
(
    const fiberfoam_remembered_contact& m,
    DynamicList<scalar>& out
)
{
    out.append(scalar(m.first_fiber));
    out.append(scalar(m.first_segment));
    out.append(scalar(m.second_fiber));
    out.append(scalar(m.second_segment));
    out.append(scalar(m.point));
    out.append(m.normal_force);
    for (int c = 0; c < 3; ++c)
    {
        out.append(m.friction[c]);
    }
    out.append(scalar(m.sliding));
}


void Foam::fiberFoam::unpackRememberedContacts
(
    const UList<scalar>& values,
    std::vector<fiberfoam_remembered_contact>& memory
)
{
    for (label k = 0; k + contactMemoryValues <= values.size(); k += contactMemoryValues)
    {
        const scalar* v = &values[k];
        fiberfoam_remembered_contact m = fiberfoam_remembered_contact();
        m.first_fiber = size_t(v[0]);
        m.first_segment = size_t(v[1]);
        m.second_fiber = size_t(v[2]);
        m.second_segment = size_t(v[3]);
        // Out of range is refused by the core, with the entry named
        m.point = uint32_t(std::min(v[4], scalar(1e9)));
        m.normal_force = v[5];
        for (int c = 0; c < 3; ++c)
        {
            m.friction[c] = v[6 + c];
        }
        m.sliding = int32_t(v[9]);
        memory.push_back(m);
    }
}


void Foam::fiberFoam::writeContactMemory
(
    const fvMesh& mesh,
    const word& cloudName,
    const std::vector<fiberfoam_remembered_contact>& memory
)
{
    DynamicList<scalar> packed(label(contactMemoryValues*memory.size()));
    for (const fiberfoam_remembered_contact& m : memory)
    {
        packRememberedContact(m, packed);
    }
    IOField<scalar> values
    (
        propertiesIO(mesh, cloudName, contactMemoryName, IOobject::NO_READ),
        scalarList(packed)
    );
    // The friction state and the solve's warm start read back bit for bit:
    // a restart then steps as the uninterrupted run
    writeEveryDigit(values);
}


bool Foam::fiberFoam::readContactMemory
(
    const fvMesh& mesh,
    const word& cloudName,
    std::vector<fiberfoam_remembered_contact>& memory,
    fileName& file
)
{
    memory.clear();
    IOobject io(propertiesIO(mesh, cloudName, contactMemoryName));
    file = io.objectPath();
    if (!io.typeHeaderOk<IOField<scalar>>(true))
    {
        if (isFile(file))
        {
            FatalRestartErrorIn(file)
                << "Restart: " << file << " is not a contact memory (a"
                << " scalarField, " << contactMemoryValues << " numbers per"
                << " contact point)." << exit(FatalIOError);
        }
        return false;
    }
    const IOField<scalar> values(io);
    if (values.size() % contactMemoryValues != 0)
    {
        FatalRestartErrorIn(file)
            << "Restart: " << file << " holds " << values.size()
            << " numbers, not " << contactMemoryValues << " per contact point"
            << " (truncated or not written by fiberfoam)." << exit(FatalIOError);
    }
    const label n = values.size()/contactMemoryValues;
    for (label i = 0; i < n; ++i)
    {
        const scalar* v = &values[contactMemoryValues*i];
        for (label c = 0; c < contactMemoryValues; ++c)
        {
            if (!std::isfinite(v[c]))
            {
                FatalRestartErrorIn(file)
                    << "Restart: " << file << ", contact point " << i
                    << ": value " << c << " is " << v[c] << ", not finite."
                    << exit(FatalIOError);
            }
        }
        // The indices, the point and the sliding flag are whole numbers
        const char* names[] =
            {"first fibre", "first segment", "second fibre", "second segment",
             "point"};
        for (label c = 0; c < 5; ++c)
        {
            if (v[c] < 0 || v[c] > 1e15 || v[c] != std::floor(v[c]))
            {
                FatalRestartErrorIn(file)
                    << "Restart: " << file << ", contact point " << i
                    << ": the " << names[c] << " is " << v[c] << ", not a"
                    << " whole number >= 0." << exit(FatalIOError);
            }
        }
        if (v[9] != 0 && v[9] != 1)
        {
            FatalRestartErrorIn(file)
                << "Restart: " << file << ", contact point " << i
                << ": sliding is " << v[9] << ", not 0 or 1."
                << exit(FatalIOError);
        }
    }
    memory.clear();
    unpackRememberedContacts(values, memory);
    return true;
}


bool Foam::fiberFoam::readRestartRecord
(
    const fvMesh& mesh,
    const word& cloudName,
    RestartRecord& record
)
{
    record = RestartRecord();
    IOobject probe(cloudFieldIO(mesh, cloudName, "fiberId"));
    IOobject propsIO(propertiesIO(mesh, cloudName, restartPropertiesName));
    const bool hasProps = propsIO.typeHeaderOk<IOdictionary>(true);
    const bool here = probe.typeHeaderOk<IOField<label>>(true) || hasProps;
    record.found = returnReduce(here, orOp<bool>());
    if (!record.found)
    {
        refuseCloudWithoutFields(mesh, cloudName, probe);
        return false;
    }
    label fibers = -1;
    bool initial = false;
    if (hasProps)
    {
        IOdictionary props(propsIO);
        fibers = props.getOrDefault<label>("fibers", -1);
        initial = props.getOrDefault<bool>("initial", false);
        IOobject recordIO(propertiesIO(mesh, cloudName, "fiberRecord"));
        if (recordIO.typeHeaderOk<IOField<scalar>>(true))
        {
            IOField<scalar> fld(recordIO);
            record.definitions.transfer(fld);
        }
    }
    // Every processor writes the same properties; one that holds none
    // (its folder lost) takes the others'
    record.fibers = returnReduce(fibers, maxOp<label>());
    record.initial = returnReduce(initial, orOp<bool>());
    label size = returnReduce(record.definitions.size(), maxOp<label>());
    if (record.definitions.size() != size)
    {
        record.definitions.clear();
    }
    const bool complete = returnReduce(record.definitions.size() == size, andOp<bool>());
    if (!complete)
    {
        // Taken from the master when some processor lacks it
        Pstream::scatter(record.definitions);
    }
    return true;
}


bool Foam::fiberFoam::readRestart
(
    const fvMesh& mesh,
    const word& cloudName,
    const labelUList& fiberSegments,
    const bool periodic,
    RestartState& state
)
{
    IOobject probe(cloudFieldIO(mesh, cloudName, "fiberId"));
    IOobject propsIO(propertiesIO(mesh, cloudName, restartPropertiesName));
    // A cloud written by this function object: its fields, or (when every
    // fibre had been removed) only its properties
    const bool hasProps = propsIO.typeHeaderOk<IOdictionary>(true);
    const bool here = probe.typeHeaderOk<IOField<label>>(true) || hasProps;
    if (!returnReduce(here, orOp<bool>()))
    {
        refuseCloudWithoutFields(mesh, cloudName, probe);
        return false;
    }

    passiveParticleCloud cloud(mesh, cloudName, false);

    List<point> pos(cloud.size());
    {
        label i = 0;
        for (const passiveParticle& p : cloud)
        {
            pos[i++] = p.position();
        }
    }
    // The unwrapped centres; a cloud without them (written before they
    // were) has its fibres whole at the particle positions unless the mesh
    // is periodic
    {
        IOobject io(cloud.fieldIOobject("unwrappedCentre", IOobject::MUST_READ));
        const bool missing =
            cloud.size() && !io.typeHeaderOk<IOField<vector>>(true);
        if (!returnReduce(missing, orOp<bool>()))
        {
            pos = readCloudField<vector>(cloud, "unwrappedCentre")();
        }
        else if (periodic)
        {
            FatalRestartErrorIn(io.objectPath())
                << "Restart: the cloud in " << io.path() << " has "
                << cloud.size() << " particles but no field 'unwrappedCentre'"
                << " (on some processor): the mesh has cyclic patches, and"
                << " without the unwrapped centres a fibre that crossed one"
                << " cannot be restored whole." << nl
                << "    Remove the folder to start from the dictionary."
                << exit(FatalIOError);
        }
    }
    const labelList fiberId(readCloudField<label>(cloud, "fiberId"));
    const labelList segmentIndex(readCloudField<label>(cloud, "segmentIndex"));
    const List<vector> velocity(readCloudField<vector>(cloud, "velocity"));
    const List<vector> angularVelocity
    (
        readCloudField<vector>(cloud, "angularVelocity")
    );
    const List<tensor> orientation(readCloudField<tensor>(cloud, "orientation"));

    const label nFibers = fiberSegments.size();
    forAll(fiberId, i)
    {
        const label fi = fiberId[i];
        if (fi < 0 || fi >= nFibers)
        {
            FatalRestartErrorIn(probe.objectPath())
                << "Restart: field 'fiberId' of cloud '" << cloudName
                << "' at time " << mesh.time().timeName() << " holds fibre "
                << fi << " but the dictionary defines " << nFibers
                << " fibres (0 to " << nFibers - 1 << ")." << nl
                << "    The dictionary must describe the same fibres as the"
                << " run that wrote the cloud." << exit(FatalIOError);
        }
    }

    // The owner of each fibre: the processor holding the segment nearest
    // its middle (the lowest such processor). The two lists have one entry
    // per fibre, combined over processors once, at the restart.
    const label me = Pstream::myProcNo();
    const label nProcs = Pstream::nProcs();
    labelList distance(nFibers, labelMax);
    forAll(fiberId, i)
    {
        const label fi = fiberId[i];
        distance[fi] =
            min(distance[fi], mag(segmentIndex[i] - fiberSegments[fi]/2));
    }
    Pstream::listCombineGather(distance, minEqOp<label>());
    Pstream::listCombineScatter(distance);
    labelList owner(nFibers, labelMax);
    forAll(fiberId, i)
    {
        const label fi = fiberId[i];
        if (mag(segmentIndex[i] - fiberSegments[fi]/2) == distance[fi])
        {
            owner[fi] = me;
        }
    }
    Pstream::listCombineGather(owner, minEqOp<label>());
    Pstream::listCombineScatter(owner);

    state.written.setSize(nFibers);
    forAll(owner, fi)
    {
        state.written[fi] = owner[fi] != labelMax;
    }

    // Each segment to its fibre's owner
    List<DynamicList<scalar>> outgoing(nProcs);
    forAll(fiberId, i)
    {
        fiberfoam_segment_state s = fiberfoam_segment_state();
        s.fiber = size_t(fiberId[i]);
        s.segment = size_t(segmentIndex[i]);
        for (direction c = 0; c < 3; ++c)
        {
            s.position[c] = pos[i][c];
            s.velocity[c] = velocity[i][c];
            s.angular_velocity[c] = angularVelocity[i][c];
        }
        // The frame as the orientation tensor's components, row-major
        for (direction c = 0; c < 9; ++c)
        {
            s.frame[c] = orientation[i][c];
        }
        packState(s, outgoing[owner[fiberId[i]]]);
    }

    state.fibers.clear();
    for (const scalarList& values : sendToProcessors(outgoing))
    {
        for
        (
            label k = 0;
            k + segmentStateValues <= values.size();
            k += segmentStateValues
        )
        {
            const fiberfoam_segment_state s = unpackState(&values[k]);
            state.fibers[label(s.fiber)].push_back(s);
        }
    }
    // Segment order within each fibre (processors may have split a fibre)
    for (auto& entry : state.fibers)
    {
        std::vector<fiberfoam_segment_state>& segs = entry.second;
        std::sort
        (
            segs.begin(), segs.end(),
            [](const fiberfoam_segment_state& a, const fiberfoam_segment_state& b)
            {
                return a.segment < b.segment;
            }
        );
    }

    // Fibre time and removed fibres
    state.fiberTime = mesh.time().value();
    state.removed.clear();
    state.stuck.clear();
    state.dispersion.clear();
    if (hasProps)
    {
        IOdictionary props(propsIO);
        state.fiberTime = props.getOrDefault<scalar>("fiberTime", state.fiberTime);
        state.removed = props.getOrDefault<labelList>("removedFibers", labelList());
        state.stuck = props.getOrDefault<labelList>("stuckFibers", labelList());
        state.dispersion =
            props.getOrDefault<scalarList>("dispersionState", scalarList());
    }
    return true;
}


// ************************************************************************* //
