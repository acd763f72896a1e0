/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
    FlowSampler: locating points in this processor's cells (the tetrahedron
    that holds each, searched from its slot's last location) and the slots'
    memory.
\*---------------------------------------------------------------------------*/

#include "FlowSampler.H"
#include "cellPointWeight.H"

namespace
{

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

    // The tetrahedra of the face whose pyramid (apex the cell centre) holds
    // p first: the face the ray from the centre through p leaves by, the
    // one of the largest (p - C).S/(Cf - C).S. In a convex cell that is
    // p's pyramid, so about two tetrahedra are tested instead of half the
    // cell's; the others follow in the mesh's order, so the tetrahedron
    // accepted is the same whenever p is inside only one
    const faceList& faces = mesh_.faces();
    const cell& faceLabels = mesh_.cells()[celli];
    const point& C = mesh_.cellCentres()[celli];
    const vectorField& Cf = mesh_.faceCentres();
    const vectorField& Sf = mesh_.faceAreas();
    label first = -1;
    scalar furthest = -VGREAT;
    for (const label facei : faceLabels)
    {
        const scalar height = (Cf[facei] - C) & Sf[facei];
        if (height == 0)
        {
            continue;
        }
        const scalar along = ((p - C) & Sf[facei])/height;
        if (along > furthest)
        {
            furthest = along;
            first = facei;
        }
    }
    const auto inFace = [&](const label facei)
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
        return false;
    };
    if (first >= 0 && inFace(first))
    {
        return true;
    }
    for (const label facei : faceLabels)
    {
        if (facei != first && inFace(facei))
        {
            return true;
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
