/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
    FiberInjection: its state in the restart properties (the counts, the
    budget) and the record of the injected fibres still in the mesh
    (uniform/lagrangian/<cloud>/injectedFibers), and a restart from them.
\*---------------------------------------------------------------------------*/

#include "FiberInjection.H"
#include "CloudRestart.H"
#include "CoreCloud.H"
#include "IOField.H"
#include "IOdictionary.H"

#include <set>

// * * * * * * * * * * * * * * * Local helpers * * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

// A restart that cannot be read is a FatalIOError naming the file (see
// CloudRestart.C: a FatalError while OpenFOAM loads a function object is
// only a warning)
#define FatalInjectionRestartIn(file)                                        \
    ::Foam::FatalIOError(FUNCTION_NAME, __FILE__, __LINE__, (file))

//- Numbers of an injected fibre's record: its index, its injector's index,
//  its number there, then its parameters
const label headValues = 3;
const label paramValues = 22;
const label recordValues = headValues + paramValues;

void packParams(const fiberfoam_fiber_params& p, DynamicList<scalar>& out)
{
    out.append(p.segments);
    out.append(p.length);
    out.append(p.diameter);
    out.append(p.density);
    out.append(p.youngs_modulus);
    out.append(p.has_shear_modulus);
    out.append(p.shear_modulus);
    for (int c = 0; c < 3; ++c) out.append(p.centre[c]);
    for (int c = 0; c < 3; ++c) out.append(p.direction[c]);
    out.append(p.curvature_radius);
    out.append(p.has_bend_plane_normal);
    for (int c = 0; c < 3; ++c) out.append(p.bend_plane_normal[c]);
    out.append(p.constraint);
    out.append(p.clamped_segment);
    out.append(p.has_initial_shape);
    out.append(p.initial_curvature_radius);
}

fiberfoam_fiber_params unpackParams(const scalar* v)
{
    fiberfoam_fiber_params p;
    fiberfoam_fiber_params_default(&p);
    label k = 0;
    p.segments = uint32_t(v[k++]);
    p.length = v[k++];
    p.diameter = v[k++];
    p.density = v[k++];
    p.youngs_modulus = v[k++];
    p.has_shear_modulus = int32_t(v[k++]);
    p.shear_modulus = v[k++];
    for (int c = 0; c < 3; ++c) p.centre[c] = v[k++];
    for (int c = 0; c < 3; ++c) p.direction[c] = v[k++];
    p.curvature_radius = v[k++];
    p.has_bend_plane_normal = int32_t(v[k++]);
    for (int c = 0; c < 3; ++c) p.bend_plane_normal[c] = v[k++];
    p.constraint = int32_t(v[k++]);
    p.clamped_segment = uint32_t(v[k++]);
    p.has_initial_shape = int32_t(v[k++]);
    p.initial_curvature_radius = v[k++];
    return p;
}

IOobject inProperties
(
    const fvMesh& mesh,
    const word& cloudName,
    const word& name,
    const IOobject::readOption r
)
{
    return IOobject
    (
        name,
        mesh.time().timeName(),
        fiberFoam::restartPropertiesLocal(cloudName),
        mesh,
        r,
        IOobject::NO_WRITE,
        false
    );
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fiberFoam::FiberInjection::refuseUnconfiguredRestore
(
    const fvMesh& mesh,
    const word& cloudName,
    const dictionary& dict
)
{
    IOobject io
    (
        inProperties(mesh, cloudName, restartPropertiesName, IOobject::MUST_READ)
    );
    label injected = 0;
    if (io.typeHeaderOk<IOdictionary>(true))
    {
        IOdictionary props(io);
        injected = props.getOrDefault<label>("injectedFibers", 0);
    }
    reduce(injected, maxOp<label>());
    if (injected > 0)
    {
        FatalIOErrorInFunction(dict)
            << "Restart from " << mesh.time().timeName() << "/"
            << restartPropertiesLocal(cloudName) << ": the run that wrote it"
            << " injected " << injected << " fibres, and this dictionary has"
            << " no 'injection' to restore them by." << nl
            << "    Give it the 'injection' of that run (an injector whose"
            << " duration has passed injects no more), or use restart no; to"
            << " place the fibres from the dictionary" << exit(FatalIOError);
    }
}


void Foam::fiberFoam::FiberInjection::restore(const word& cloudName)
{
    const label n0 = config_.dictionaryFibers();
    IOobject io
    (
        inProperties(mesh_, cloudName, restartPropertiesName, IOobject::MUST_READ)
    );
    if (!io.typeHeaderOk<IOdictionary>(true))
    {
        // A cloud without properties (every processor's lost): nothing was
        // injected before, as far as can be told
        Info<< "fiberCloud " << name_ << ": no restart properties in "
            << io.path() << ": the injectors start counting now" << nl;
        start(mesh_.time().value());
        return;
    }
    const IOdictionary props(io);
    const scalar t0 =
        props.getOrDefault<scalar>("fiberTime", mesh_.time().value());
    const labelList removed =
        props.getOrDefault<labelList>("removedFibers", labelList());
    const label total = n0 + props.getOrDefault<label>("injectedFibers", 0);

    // The counts of the injectors that ran; a new injector starts now
    const dictionary& state =
        props.isDict("injection") ? props.subDict("injection") : dictionary::null;
    const wordList recorded =
        props.getOrDefault<wordList>("injectors", wordList());
    for (const word& name : recorded)
    {
        bool known = false;
        for (const auto& inj : injectors_)
        {
            known = known || inj->name == name;
        }
        if (!known)
        {
            FatalIOErrorInFunction(dict_)
                << "Restart from " << io.path() << ": the run that wrote it"
                << " had the injector '" << name << "', which 'injection' no"
                << " longer holds (it holds";
            for (const auto& inj : injectors_)
            {
                FatalIOError << ' ' << inj->name;
            }
            FatalIOError
                << ")." << nl << "    Give it back (an injector whose duration"
                << " has passed injects no more), or use restart no; to place"
                << " the fibres from the dictionary" << exit(FatalIOError);
        }
    }
    label sum = 0;
    for (auto& inj : injectors_)
    {
        if (state.isDict(inj->name))
        {
            const dictionary& s = state.subDict(inj->name);
            inj->injected = s.get<label>("injected");
            inj->skipped = s.get<label>("skipped");
            inj->redrawn = s.getOrDefault<label>("redrawn", 0);
            inj->rejected = s.getOrDefault<label>("rejected", 0);
        }
        else
        {
            inj->injected = 0;
            inj->skipped = inj->dueBy(t0);
            Info<< "fiberCloud " << name_ << ": injector " << inj->name
                << " is new at the restart: it starts counting at " << t0
                << " s";
            if (inj->skipped > 0)
            {
                Info<< " (the " << inj->skipped << " fibres due before are"
                    << " not injected)";
            }
            Info<< nl;
        }
        sum += inj->injected;
    }
    if (n0 + sum != total)
    {
        FatalInjectionRestartIn(io.objectPath())
            << "Restart: " << io.objectPath() << " records "
            << total - n0 << " injected fibres, its injectors " << sum
            << " (written by another run?)." << nl
            << "    Remove the folder, or use restart no; to place the fibres"
            << " from the dictionary" << exit(FatalIOError);
    }

    // The budget of the run so far
    escaped_.clear();
    removed_ = 0;
    if (props.isDict("fiberBudget"))
    {
        const dictionary& b = props.subDict("fiberBudget");
        if (b.isDict("escaped"))
        {
            for (const entry& e : b.subDict("escaped"))
            {
                escaped_[e.keyword()] = readLabel(e.stream());
            }
        }
        removed_ = b.getOrDefault<label>("removed", 0);
    }
    else
    {
        // Written without injection: the fibres removed are known, their
        // patches are not
        removed_ = removed.size();
        if (removed_ > 0)
        {
            Info<< "fiberCloud " << name_ << ": the " << removed_ << " fibres"
                << " removed before the restart count as removed (the run that"
                << " wrote the cloud did not record their patches)" << nl;
        }
    }

    // The injected fibres: from their record, or placeholders for those that
    // had left the mesh
    std::map<label, const scalar*> records;
    IOobject recordIO
    (
        inProperties(mesh_, cloudName, "injectedFibers", IOobject::MUST_READ)
    );
    scalarList values;
    if (recordIO.typeHeaderOk<IOField<scalar>>(true))
    {
        IOField<scalar> fld(recordIO);
        values.transfer(fld);
    }
    if (values.size() % recordValues != 0)
    {
        FatalInjectionRestartIn(recordIO.objectPath())
            << "Restart: " << recordIO.objectPath() << " holds "
            << values.size() << " numbers, not a multiple of " << recordValues
            << " (truncated?)" << exit(FatalIOError);
    }
    for (label k = 0; k < values.size(); k += recordValues)
    {
        records[label(values[k])] = &values[k];
    }
    const std::set<label> gone(removed.begin(), removed.end());
    origin_.clear();
    injectedGone_.assign(size_t(total - n0), false);
    for (label fi = n0; fi < total; ++fi)
    {
        FiberSpec spec;
        auto it = records.find(fi);
        if (it != records.end())
        {
            const scalar* v = it->second;
            const label recordedIndex = label(v[1]);
            const label k = label(v[2]);
            const word injectorName =
                recordedIndex >= 0 && recordedIndex < recorded.size()
              ? recorded[recordedIndex] : word("injected");
            // Its injector's index in this dictionary (the order may differ)
            label injector = -1;
            for (const auto& inj : injectors_)
            {
                if (inj->name == injectorName)
                {
                    injector = inj->index;
                }
            }
            spec.name = fiberName(injectorName, k);
            spec.params = unpackParams(v + headValues);
            origin_.push_back({injector, k});
        }
        else if (gone.count(fi))
        {
            // Never built again: it left the mesh before the restart
            spec.name = "fiber" + Foam::name(fi);
            fiberfoam_fiber_params_default(&spec.params);
            spec.params.segments = 1;
            spec.params.length = 1;
            spec.params.diameter = 0.1;
            origin_.push_back({-1, -1});
            injectedGone_[size_t(fi - n0)] = true;
        }
        else
        {
            FatalInjectionRestartIn(recordIO.objectPath())
                << "Restart: injected fibre " << fi << " is neither in "
                << recordIO.objectPath() << " nor among the removed fibres"
                << " of " << io.objectPath() << " (a file of another run?)."
                << nl << "    Remove the folder, or use restart no; to place"
                << " the fibres from the dictionary" << exit(FatalIOError);
        }
        config_.addFiber(spec);
    }
    Info<< "fiberCloud " << name_ << ": injection continues from "
        << total - n0 << " fibres injected before (";
    for (size_t i = 0; i < injectors_.size(); ++i)
    {
        Info<< (i ? " " : "") << injectors_[i]->name << ' '
            << injectors_[i]->injected;
    }
    Info<< ")" << nl;
}


void Foam::fiberFoam::FiberInjection::addState(dictionary& props) const
{
    const label n0 = config_.dictionaryFibers();
    props.add("injectedFibers", label(config_.fibers().size()) - n0);
    wordList names(label(injectors_.size()));
    dictionary state;
    for (const auto& inj : injectors_)
    {
        names[inj->index] = inj->name;
        dictionary s;
        s.add("injected", inj->injected);
        s.add("skipped", inj->skipped);
        s.add("redrawn", inj->redrawn);
        s.add("rejected", inj->rejected);
        state.add(inj->name, s);
    }
    props.add("injectors", names);
    props.add("injection", state);
    dictionary budget;
    budget.add("placed", n0);
    dictionary escaped;
    for (const auto& pc : escaped_)
    {
        escaped.add(pc.first, pc.second);
    }
    budget.add("escaped", escaped);
    budget.add("removed", removed_);
    props.add("fiberBudget", budget);
}


void Foam::fiberFoam::FiberInjection::writeRecord(const word& cloudName) const
{
    const label n0 = config_.dictionaryFibers();
    const std::vector<FiberSpec>& specs = config_.fibers();
    DynamicList<scalar> values;
    for (label fi = n0; fi < label(specs.size()); ++fi)
    {
        const size_t k = size_t(fi - n0);
        if (k < injectedGone_.size() && injectedGone_[k])
        {
            continue;
        }
        values.append(fi);
        values.append(origin_[k].first);
        values.append(origin_[k].second);
        packParams(specs[size_t(fi)].params, values);
    }
    IOField<scalar> record
    (
        inProperties(mesh_, cloudName, "injectedFibers", IOobject::NO_READ),
        label(values.size())
    );
    forAll(values, i)
    {
        record[i] = values[i];
    }
    record.write();
}


// ************************************************************************* //
