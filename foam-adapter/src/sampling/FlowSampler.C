/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "FlowSampler.H"
#include "cellPointWeight.H"
#include "fvcGrad.H"
#include "ops.H"

#include <chrono>
#include <cstdlib>
#include <cstring>

namespace
{

// The debugging switch FIBERFOAM_MESH_WIDE_SAMPLING (set, not "0")
bool meshWideSamplingForced()
{
    const char* value = std::getenv("FIBERFOAM_MESH_WIDE_SAMPLING");
    return value && *value && std::strcmp(value, "0") != 0;
}

double secondsSince(const std::chrono::steady_clock::time_point& t0)
{
    return std::chrono::duration<double>
    (
        std::chrono::steady_clock::now() - t0
    ).count();
}

// The acceptance of cellPointWeight::findTetrahedron: barycentric
// coordinates w not below -tol, and a tetrahedron (of signed volume det
// relative to its cell's) that is not degenerate
bool acceptedInTet
(
    const Foam::scalar det,
    const Foam::scalar cellVolume,
    const Foam::barycentric& w
)
{
    const Foam::scalar tol = Foam::cellPointWeight::tol;
    return
        Foam::mag(det/cellVolume) > tol
     && w[0] + tol > 0 && w[1] + tol > 0 && w[2] + tol > 0
     && w[0] + w[1] + w[2] < 1 + tol;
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
    forceMeshWide_(meshWideSamplingForced()),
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

bool Foam::fiberFoam::FlowSampler::inTet
(
    const point& p,
    const tetIndices& tet,
    barycentric& w
) const
{
    const scalar det = tet.tet(mesh_).pointToBarycentric(p, w);
    return acceptedInTet(det, mesh_.cellVolumes()[tet.cell()], w);
}


bool Foam::fiberFoam::FlowSampler::inTet
(
    const point& p,
    const TetGeometry& g,
    barycentric& w
) const
{
    const scalar det =
        tetPointRef(g.centre, g.a, g.b, g.c).pointToBarycentric(p, w);
    return acceptedInTet(det, g.volume, w);
}


bool Foam::fiberFoam::FlowSampler::holdsGeometry(const label slot) const
{
    const TetGeometry& g = slotGeometry_[slot];
    return
        g.cell >= 0
     && g.cell == slotCell_[slot]
     && g.face == slotTetFace_[slot]
     && g.tetPt == slotTetPt_[slot];
}


const Foam::triFace& Foam::fiberFoam::FlowSampler::slotTriangle
(
    const label slot,
    const tetIndices& tet
)
{
    TetGeometry& g = slotGeometry_[slot];
    if (g.cell == tet.cell() && g.face == tet.face() && g.tetPt == tet.tetPt())
    {
        return g.tri;
    }
    // tetIndices::tet(), copied (a face without a base point warns in
    // faceTriIs: it is not kept, so that it warns as often as before)
    g.tri = tet.faceTriIs(mesh_);
    const pointField& points = mesh_.points();
    g.centre = mesh_.cellCentres()[tet.cell()];
    g.a = points[g.tri[0]];
    g.b = points[g.tri[1]];
    g.c = points[g.tri[2]];
    g.volume = mesh_.cellVolumes()[tet.cell()];
    const bool based = mesh_.tetBasePtIs()[tet.face()] >= 0;
    g.cell = based ? tet.cell() : -1;
    g.face = based ? tet.face() : -1;
    g.tetPt = based ? tet.tetPt() : -1;
    return g.tri;
}


bool Foam::fiberFoam::FlowSampler::inCell
(
    const point& p,
    const label celli,
    const label tetFaceHint,
    const label tetPtHint,
    tetIndices& tet,
    barycentric& w
) const
{
    if (tetFaceHint >= 0)
    {
        const tetIndices t(celli, tetFaceHint, tetPtHint);
        if (inTet(p, t, w))
        {
            tet = t;
            return true;
        }
    }

    const faceList& faces = mesh_.faces();
    for (const label facei : mesh_.cells()[celli])
    {
        const label nTets = faces[facei].size() - 2;
        for (label tetPti = 1; tetPti <= nTets; ++tetPti)
        {
            if (facei == tetFaceHint && tetPti == tetPtHint)
            {
                continue;
            }
            const tetIndices t(celli, facei, tetPti);
            if (inTet(p, t, w))
            {
                tet = t;
                return true;
            }
        }
    }
    return false;
}


void Foam::fiberFoam::FlowSampler::nearestTet
(
    const point& p,
    const label celli,
    tetIndices& tet,
    barycentric& w
) const
{
    scalar nearest = VGREAT;
    const faceList& faces = mesh_.faces();
    for (const label facei : mesh_.cells()[celli])
    {
        const label nTets = faces[facei].size() - 2;
        for (label tetPti = 1; tetPti <= nTets; ++tetPti)
        {
            const tetIndices t(celli, facei, tetPti);
            const scalar d = t.tet(mesh_).nearestPoint(p).distance();
            if (d < nearest)
            {
                nearest = d;
                tet = t;
            }
        }
    }
    w = tet.tet(mesh_).pointToBarycentric(p);
}


Foam::label Foam::fiberFoam::FlowSampler::walk
(
    const point& p,
    const label start,
    tetIndices& tet,
    barycentric& w
) const
{
    // From cell to cell towards p: leave each cell through the face whose
    // plane p lies furthest outside of. Convex cells lead to p's cell in
    // about as many steps as cells lie between; a boundary face (wall,
    // cyclic, processor) or too many steps end the walk (-1)
    const labelList& own = mesh_.faceOwner();
    const labelList& nei = mesh_.faceNeighbour();
    const vectorField& Cf = mesh_.faceCentres();
    const vectorField& Sf = mesh_.faceAreas();
    const label maxHops = 200;

    label celli = start;
    for (label hop = 0; hop < maxHops; ++hop)
    {
        scalar furthest = -VGREAT;
        label exitFace = -1;
        for (const label facei : mesh_.cells()[celli])
        {
            const scalar outward = (own[facei] == celli) ? 1 : -1;
            const scalar d =
                outward*((p - Cf[facei]) & Sf[facei])/mag(Sf[facei]);
            if (d > furthest)
            {
                furthest = d;
                exitFace = facei;
            }
        }

        // Inside every face plane, to a small part of the cell size
        const scalar margin = 1e-6*cbrt(mesh_.cellVolumes()[celli]);
        if (furthest <= margin && inCell(p, celli, -1, -1, tet, w))
        {
            return celli;
        }
        // Outside this cell (by more than the margin, or within it but on
        // no tetrahedron: p on the face to the next cell)
        if (furthest <= 0 || !mesh_.isInternalFace(exitFace))
        {
            return -1;
        }
        celli = (own[exitFace] == celli) ? nei[exitFace] : own[exitFace];
    }
    return -1;
}


Foam::label Foam::fiberFoam::FlowSampler::locateFrom
(
    const point& position,
    const label hintCell,
    const label hintTetFace,
    const label hintTetPt,
    tetIndices& tet,
    barycentric& w
)
{
    // An unwrapped position is located at its image in the mesh (position
    // itself without cyclic patches, or within one period of the mesh); the
    // hints refer to the image
    const point p = images_.image(position);

    if (hintCell >= 0 && hintCell < mesh_.nCells())
    {
        // Most often still in its previous tetrahedron
        if
        (
            hintTetFace >= 0
         && inTet(p, tetIndices(hintCell, hintTetFace, hintTetPt), w)
        )
        {
            tet = tetIndices(hintCell, hintTetFace, hintTetPt);
            ++costs_.sameTet;
            return hintCell;
        }
        const label celli = walk(p, hintCell, tet, w);
        if (celli >= 0)
        {
            ++costs_.walked;
            return celli;
        }
    }

    // Not reached from its previous cell: not here at all when outside
    // this processor's mesh, else the octree
    if (!bounds_.contains(p))
    {
        return -1;
    }
    ++costs_.searched;
    const label celli = mesh_.findCell(p);
    if (celli >= 0 && !inCell(p, celli, -1, -1, tet, w))
    {
        nearestTet(p, celli, tet, w);
    }
    return celli;
}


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
        const auto t0 = std::chrono::steady_clock::now();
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
                U
            )
        );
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

void Foam::fiberFoam::FlowSampler::prepareSearch()
{
    if (!boundsSet_)
    {
        // Collective (every processor calls it in the same step, before it
        // locates anything): the tetrahedron base points are synchronised
        // over processors
        (void)mesh_.tetBasePtIs();
        bounds_ = boundBox(mesh_.points(), false);
        bounds_.inflate(1e-6);
        boundsSet_ = true;
    }
}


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


void Foam::fiberFoam::FlowSampler::reserveSlots(const label nSlots)
{
    if (nSlots > slotCell_.size())
    {
        slotCell_.setSize(nSlots, -1);
        slotTetFace_.setSize(nSlots, -1);
        slotTetPt_.setSize(nSlots, -1);
        slotGeometry_.setSize(nSlots, TetGeometry());
    }
}


void Foam::fiberFoam::FlowSampler::locate
(
    const UList<point>& points,
    const labelUList& slots,
    labelList& cells
)
{
    prepareSearch();

    const label n = points.size();
    cells.setSize(n);
    tets_.setSize(n);
    weights_.setSize(n);
    tris_.setSize(n);

    label maxSlot = -1;
    forAll(slots, i)
    {
        maxSlot = max(maxSlot, slots[i]);
    }
    reserveSlots(maxSlot + 1);
    if (mesh_.changing())
    {
        // The copied geometry is out of date
        for (TetGeometry& g : slotGeometry_)
        {
            g.cell = -1;
        }
    }

    forAll(points, i)
    {
        const label slot = slots[i];
        label celli = -1;
        if (holdsGeometry(slot))
        {
            // locateFrom's first test (the previous tetrahedron) on the
            // copied geometry; when it fails locateFrom repeats it on the
            // mesh (with the same result) and searches on
            const TetGeometry& g = slotGeometry_[slot];
            if (inTet(images_.image(points[i]), g, weights_[i]))
            {
                celli = g.cell;
                tets_[i] = tetIndices(g.cell, g.face, g.tetPt);
                ++costs_.sameTet;
            }
        }
        if (celli < 0)
        {
            celli = locateFrom
            (
                points[i], slotCell_[slot], slotTetFace_[slot],
                slotTetPt_[slot], tets_[i], weights_[i]
            );
        }
        cells[i] = celli;
        slotCell_[slot] = celli;
        if (celli >= 0)
        {
            slotTetFace_[slot] = tets_[i].face();
            slotTetPt_[slot] = tets_[i].tetPt();
            tris_[i] = slotTriangle(slot, tets_[i]);
        }
        else
        {
            slotTetFace_[slot] = -1;
            slotTetPt_[slot] = -1;
        }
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


Foam::label Foam::fiberFoam::FlowSampler::findCell
(
    const point& p,
    const label hintCell
)
{
    const Costs counted = costs_;
    tetIndices tet;
    barycentric w;
    const label celli = locateFrom(p, hintCell, -1, -1, tet, w);
    costs_ = counted;
    return celli;
}


void Foam::fiberFoam::FlowSampler::setSlotCell(const label slot, const label celli)
{
    reserveSlots(slot + 1);
    slotCell_[slot] = celli;
    slotTetFace_[slot] = -1;
    slotTetPt_[slot] = -1;
    slotGeometry_[slot].cell = -1;
}


void Foam::fiberFoam::FlowSampler::resetSlots(const label start, const label n)
{
    reserveSlots(start + n);
    for (label slot = start; slot < start + n; ++slot)
    {
        slotCell_[slot] = -1;
        slotTetFace_[slot] = -1;
        slotTetPt_[slot] = -1;
        slotGeometry_[slot].cell = -1;
    }
}


// ************************************************************************* //
