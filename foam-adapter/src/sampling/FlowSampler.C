/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "FlowSampler.H"
#include "DebugSwitch.H"
#include "fvcGrad.H"
#include "ops.H"

#include <chrono>

namespace
{

double secondsSince(const std::chrono::steady_clock::time_point& t0)
{
    return std::chrono::duration<double>
    (
        std::chrono::steady_clock::now() - t0
    ).count();
}

} // End anonymous namespace

// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * * //

Foam::fiberFoam::FlowSampler::FlowSampler
(
    const fvMesh& mesh,
    const word& UName,
    const bool frozen
)
:
    mesh_(mesh),
    UName_(UName),
    gradName_("grad(" + UName + ')'),
    frozen_(frozen),
    images_(mesh),
    slotCell_(),
    slotTetFace_(),
    slotTetPt_(),
    slotGeometry_(),
    cells_(),
    tets_(),
    weights_(),
    tris_(),
    bounds_(),
    boundsSet_(false),
    frozenU_(),
    gradU_(),
    ownGrad_(nullptr),
    coupledPoints_(),
    interpU_(),
    interpGradU_(),
    builtFrom_(nullptr),
    builtFromEvent_(-1),
    builtGrad_(nullptr),
    builtGradEvent_(-1),
    local_(mesh),
    useLocal_(false),
    forceMeshWide_(debugSwitch("FIBERFOAM_MESH_WIDE_SAMPLING")),
    costs_()
{
    if (forceMeshWide_)
    {
        Info<< "fiberCloud: FIBERFOAM_MESH_WIDE_SAMPLING is set: U and grad(U)"
            << " are interpolated from mesh-wide point fields at every change"
            << " of U (debugging)" << endl;
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::fiberFoam::FlowSampler::buildInterpolations(const volVectorField& U)
{
    if (!coupledPoints_ || mesh_.changing())
    {
        coupledPoints_.reset(new CoupledPointValues(mesh_));
    }
    interpU_.reset(new CellPointInterpolation<vector>(U, *coupledPoints_));
    interpGradU_.reset
    (
        new CellPointInterpolation<tensor>(gradU_(), *coupledPoints_)
    );
}


Foam::tmp<Foam::volTensorField> Foam::fiberFoam::FlowSampler::ownGradient
(
    const volVectorField& U,
    const word& gradName
)
{
    // The scheme of grad(<U>); the result is kept beyond this step, so it
    // leaves the registry (where it would pass for an up-to-date grad(<U>)
    // of the solver or of another function object)
    tmp<volTensorField> tgrad = fvc::grad(U, gradName);
    if (tgrad.isTmp())
    {
        tgrad.ref().checkOut();
    }
    ownGrad_ = &tgrad();
    return tgrad;
}


void Foam::fiberFoam::FlowSampler::freeze()
{
    if (!frozen_ || frozenU_)
    {
        return;
    }
    // Set-up, as the first sample (not in the costs)
    checkFields();
    frozenU_.reset
    (
        new volVectorField
        (
            IOobject
            (
                UName_ + ":fiberCloudFrozen",
                mesh_.time().timeName(),
                mesh_,
                IOobject::NO_READ,
                IOobject::NO_WRITE,
                false
            ),
            mesh_.lookupObject<volVectorField>(UName_)
        )
    );
}


void Foam::fiberFoam::FlowSampler::update()
{
    const volVectorField& U = mesh_.lookupObject<volVectorField>(UName_);
    const word& gradName = gradName_;

    if (frozen_)
    {
        if (interpU_)
        {
            return;
        }
        freeze();
        const auto t0 = std::chrono::steady_clock::now();
        gradU_ = ownGradient(*frozenU_, gradName);
        buildInterpolations(*frozenU_);
        costs_.build += secondsSince(t0);
        ++costs_.builds;
        return;
    }

    // grad(U): an up-to-date registered field, else computed from U
    const volTensorField* registered = mesh_.findObject<volTensorField>(gradName);
    if
    (
        registered
     && (
            registered->timeIndex() != mesh_.time().timeIndex()
         || registered == ownGrad_
        )
    )
    {
        registered = nullptr;
    }

    const bool rebuild =
        !interpU_
     || builtFrom_ != &U
     || builtFromEvent_ != U.eventNo()
     || builtGrad_ != registered
     || (registered && builtGradEvent_ != registered->eventNo())
     || mesh_.changing();

    // 0: the mesh-wide structures are current; 1: build for the points'
    // tetrahedra alone; 2: mesh-wide. Every processor builds mesh-wide or
    // none: the point interpolation communicates
    const auto t0 = std::chrono::steady_clock::now();
    label need = 0;
    if (mesh_.changing())
    {
        // What the local build kept of the mesh is out of date
        local_.forget();
    }
    if (rebuild)
    {
        // Not in a decomposed run: answer() interpolates other processors'
        // points, not known here yet, from the mesh-wide structures
        const bool local =
            !forceMeshWide_
         && !Pstream::parRun()
         && !mesh_.changing()
         && (
                registered
             || LocalCellPointInterpolation::isGaussLinear
                (
                    mesh_.gradScheme(gradName)
                )
            )
         && local_.prepare(U, !registered, cells_, tets_);
        need = local ? 1 : 2;
    }
    reduce(need, maxOp<label>());
    useLocal_ = (need == 1 && rebuild);
    if (need == 0 || (need == 1 && !rebuild))
    {
        // Current here (the local build is for another processor)
        return;
    }
    if (useLocal_)
    {
        local_.build(U, registered);
        costs_.build += secondsSince(t0);
        ++costs_.localBuilds;
        return;
    }

    interpGradU_.reset();
    interpU_.reset();
    gradU_.clear();
    ownGrad_ = nullptr;
    if (registered)
    {
        gradU_ = tmp<volTensorField>(*registered);
    }
    else
    {
        gradU_ = ownGradient(U, gradName);
    }
    buildInterpolations(U);
    builtFrom_ = &U;
    builtFromEvent_ = U.eventNo();
    builtGrad_ = registered;
    builtGradEvent_ = registered ? registered->eventNo() : -1;
    costs_.build += secondsSince(t0);
    ++costs_.builds;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //



void Foam::fiberFoam::FlowSampler::checkFields() const
{
    if (!mesh_.foundObject<volVectorField>(UName_))
    {
        FatalErrorInFunction
            << "fiberCloud: no velocity field '" << UName_ << "' (a "
            << volVectorField::typeName << ") in the mesh database." << nl
            << "    Set the entry 'U' of the function object to the name of the"
            << " solver's velocity field. Fields available: "
            << mesh_.names<volVectorField>() << nl
            << exit(FatalError);
    }
}






void Foam::fiberFoam::FlowSampler::sample
(
    const UList<point>& points,
    const labelUList& slots,
    List<vector>& U,
    List<tensor>& gradU,
    labelList& found
)
{
    const label n = points.size();
    // In parallel every processor takes part whenever any holds points:
    // building the point interpolation communicates, and the others'
    // points may be sent here to be answered (answer())
    const bool anywhere =
        Pstream::parRun() ? returnReduce(n > 0, orOp<bool>()) : n > 0;
    if (!anywhere)
    {
        // No fibre anywhere: no mesh-wide work
        U.clear();
        gradU.clear();
        found.clear();
        return;
    }

    const Costs before = costs_;
    const auto tCall = std::chrono::steady_clock::now();
    auto t0 = tCall;
    locate(points, slots, cells_);
    costs_.locate += secondsSince(t0);

    update();

    t0 = std::chrono::steady_clock::now();
    U.setSize(n);
    gradU.setSize(n);
    found.setSize(n);
    forAll(points, i)
    {
        if (cells_[i] >= 0)
        {
            if (useLocal_)
            {
                const label celli = tets_[i].cell();
                U[i] = local_.interpolateU(weights_[i], celli, tris_[i]);
                gradU[i] = local_.interpolateGradU(weights_[i], celli, tris_[i]);
            }
            else
            {
                U[i] = interpU_->interpolate(weights_[i], tets_[i]);
                gradU[i] = interpGradU_->interpolate(weights_[i], tets_[i]);
            }
            found[i] = 1;
        }
        else
        {
            U[i] = Zero;
            gradU[i] = Zero;
            found[i] = 0;
        }
    }
    costs_.interpolate += secondsSince(t0);
    costs_.samples += n;

    if (costs_.calls == 0)
    {
        const Costs first = costs_;
        costs_ = before;
        costs_.builds = first.builds;
        costs_.localBuilds = first.localBuilds;
        costs_.firstCall = secondsSince(tCall);
    }
    ++costs_.calls;
}


void Foam::fiberFoam::FlowSampler::answer
(
    const UList<point>& points,
    labelList& cells,
    labelList& tetFaces,
    labelList& tetPts,
    List<vector>& U,
    List<tensor>& gradU
)
{
    // Points of another processor's fibres, each with the location this
    // processor gave it last time (or -1) as the start of the search
    prepareSearch();
    const auto t0 = std::chrono::steady_clock::now();
    U.setSize(points.size());
    gradU.setSize(points.size());
    tetIndices tet;
    barycentric w;
    forAll(points, i)
    {
        const label celli = locateFrom
        (
            points[i], cells[i], tetFaces[i], tetPts[i], tet, w
        );
        cells[i] = celli;
        if (celli >= 0)
        {
            tetFaces[i] = tet.face();
            tetPts[i] = tet.tetPt();
            if (interpU_)
            {
                U[i] = interpU_->interpolate(w, tet);
                gradU[i] = interpGradU_->interpolate(w, tet);
            }
        }
        else
        {
            tetFaces[i] = -1;
            tetPts[i] = -1;
        }
        if (celli < 0 || !interpU_)
        {
            U[i] = Zero;
            gradU[i] = Zero;
        }
    }
    // After the first step, like the other costs
    if (costs_.calls > 1)
    {
        costs_.answer += secondsSince(t0);
        costs_.answered += points.size();
    }
}








// ************************************************************************* //
