/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "InjectionSite.H"
#include "DictionaryReading.H"
#include "OStringStream.H"
#include "emptyPolyPatch.H"

#include <algorithm>
#include <numeric>

// * * * * * * * * * * * * * * * Local helpers * * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

//- Every processor's list on every processor, in processor order
List<scalarList> allGathered(const scalarList& mine)
{
    List<scalarList> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = mine;
    Pstream::gatherList(all);
    Pstream::scatterList(all);
    return all;
}

//- Entries that belong to another type of site
void refuseOthers
(
    const dictionary& dict,
    const word& type,
    const wordList& others
)
{
    for (const word& key : others)
    {
        if (dict.found(key, keyType::LITERAL))
        {
            FatalIOErrorInFunction(dict)
                << "Entry '" << key << "' in " << dict.name() << " is for an"
                << " injector of type " << key << ", this one is of type "
                << type << ": remove it, or use type " << key << nl
                << exit(FatalIOError);
        }
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * * //

Foam::fiberFoam::InjectionSite::InjectionSite
(
    const fvMesh& mesh,
    const dictionary& dict
)
:
    mesh_(mesh),
    type_(Type::patch),
    where_(),
    patchi_(-1),
    triangles_(),
    cumulative_(),
    triangleFace_(),
    inward_(),
    localFace_(),
    box_(),
    zonei_(-1),
    inZone_(),
    zoneCells_(0),
    measure_(0)
{
    static const Enum<Type> names
    ({
        {Type::patch, "patch"},
        {Type::box, "box"},
        {Type::cellZone, "cellZone"}
    });
    if (!dict.found("type", keyType::LITERAL))
    {
        FatalIOErrorInFunction(dict)
            << "No entry 'type' in " << dict.name() << ": give type patch"
            << " (with patch <name>), box (with box ((min) (max))) or"
            << " cellZone (with cellZone <name>)" << nl << exit(FatalIOError);
    }
    type_ = getKeywordOr
    (
        dict, "type", names, Type::patch,
        "patch (uniform over a patch's area), box (uniform in a box's"
        " volume) or cellZone (uniform in a cell zone's volume)"
    );
    switch (type_)
    {
        case Type::patch:
            refuseOthers(dict, "patch", {"box", "cellZone"});
            readPatch(dict);
            break;
        case Type::box:
            refuseOthers(dict, "box", {"patch", "cellZone"});
            readBox(dict);
            break;
        case Type::cellZone:
            refuseOthers(dict, "cellZone", {"patch", "box"});
            readCellZone(dict);
            break;
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::fiberFoam::InjectionSite::readPatch(const dictionary& dict)
{
    const word name = dict.get<word>("patch", keyType::LITERAL);
    const polyBoundaryMesh& patches = mesh_.boundaryMesh();
    patchi_ = patches.findPatchID(name);
    if (patchi_ < 0 || patches[patchi_].coupled() || isA<emptyPolyPatch>(patches[patchi_]))
    {
        OStringStream allowed;
        label n = 0;
        forAll(patches, i)
        {
            if (!patches[i].coupled() && !isA<emptyPolyPatch>(patches[i]))
            {
                allowed<< (n++ ? ", " : "") << patches[i].name();
            }
        }
        badEntry
        (
            dict, "patch",
            patchi_ < 0 ? string(name)
          : string(name + " (of type " + patches[patchi_].type() + ")"),
            "a patch of the mesh that is not coupled (processor, cyclic) nor"
            " empty: " + allowed.str()
        );
    }
    where_ = name;

    // Every processor's faces of the patch, on every processor: centre,
    // outward unit normal, the point count, the points
    const polyPatch& pp = patches[patchi_];
    const pointField& points = mesh_.points();
    DynamicList<scalar> mine;
    forAll(pp, i)
    {
        const face& f = pp[i];
        const point& c = pp.faceCentres()[i];
        const vector n = pp.faceAreas()[i]/max(mag(pp.faceAreas()[i]), VSMALL);
        for (direction d = 0; d < 3; ++d) mine.append(c[d]);
        for (direction d = 0; d < 3; ++d) mine.append(n[d]);
        mine.append(f.size());
        for (const label pointi : f)
        {
            for (direction d = 0; d < 3; ++d) mine.append(points[pointi][d]);
        }
        mine.append(i);
    }
    const List<scalarList> all = allGathered(scalarList(mine));

    struct FaceRecord
    {
        point centre;
        label proc;
        label start;    // of its numbers in all[proc]
    };
    DynamicList<FaceRecord> faces;
    forAll(all, q)
    {
        const scalarList& v = all[q];
        label k = 0;
        while (k < v.size())
        {
            faces.append(FaceRecord{point(v[k], v[k + 1], v[k + 2]), q, k});
            k += 7 + 3*label(v[k + 6]) + 1;
        }
    }
    // The decomposition-independent order: by centre, x, then y, then z
    labelList order(identity(faces.size()));
    std::stable_sort
    (
        order.begin(), order.end(),
        [&](const label a, const label b)
        {
            const point& pa = faces[a].centre;
            const point& pb = faces[b].centre;
            if (pa.x() != pb.x()) return pa.x() < pb.x();
            if (pa.y() != pb.y()) return pa.y() < pb.y();
            return pa.z() < pb.z();
        }
    );

    const label nFaces = faces.size();
    inward_.setSize(nFaces);
    localFace_.setSize(nFaces, -1);
    DynamicList<point> tris;
    DynamicList<scalar> cumulative;
    DynamicList<label> triFace;
    scalar area = 0;
    forAll(order, fi)
    {
        const FaceRecord& r = faces[order[fi]];
        const scalarList& v = all[r.proc];
        const label k = r.start;
        inward_[fi] = -vector(v[k + 3], v[k + 4], v[k + 5]);
        const label np = label(v[k + 6]);
        if (r.proc == Pstream::myProcNo())
        {
            localFace_[fi] = label(v[k + 7 + 3*np]);
        }
        // The triangles from the centre to each edge
        for (label j = 0; j < np; ++j)
        {
            const label a = k + 7 + 3*j;
            const label b = k + 7 + 3*((j + 1) % np);
            const point pa(v[a], v[a + 1], v[a + 2]);
            const point pb(v[b], v[b + 1], v[b + 2]);
            const scalar t = 0.5*mag((pa - r.centre) ^ (pb - r.centre));
            tris.append(r.centre);
            tris.append(pa);
            tris.append(pb);
            area += t;
            cumulative.append(area);
            triFace.append(fi);
        }
    }
    if (!(area > 0))
    {
        FatalIOErrorInFunction(dict)
            << "Patch " << name << " (entry 'patch' in " << dict.name()
            << ") has " << nFaces << " faces and no area: nothing to inject"
            << " over" << nl << exit(FatalIOError);
    }
    triangles_.transfer(tris);
    cumulative_.transfer(cumulative);
    triangleFace_.transfer(triFace);
    measure_ = area;
}


void Foam::fiberFoam::InjectionSite::readBox(const dictionary& dict)
{
    const List<point> corners = dict.get<List<point>>("box", keyType::LITERAL);
    if
    (
        corners.size() != 2
     || !isFinite(corners[0].x()) || !isFinite(corners[0].y())
     || !isFinite(corners[0].z()) || !isFinite(corners[1].x())
     || !isFinite(corners[1].y()) || !isFinite(corners[1].z())
     || cmptMin(corners[1] - corners[0]) < 0
    )
    {
        badEntry
        (
            dict, "box", show(corners),
            "two corners ((xmin ymin zmin) (xmax ymax zmax)) with min <= max"
        );
    }
    box_ = boundBox(corners[0], corners[1]);
    const vector span = box_.span();
    measure_ = span.x()*span.y()*span.z();
    where_ = "box";
}


void Foam::fiberFoam::InjectionSite::readCellZone(const dictionary& dict)
{
    const word name = dict.get<word>("cellZone", keyType::LITERAL);
    zonei_ = mesh_.cellZones().findZoneID(name);
    if (zonei_ < 0)
    {
        OStringStream allowed;
        forAll(mesh_.cellZones(), i)
        {
            allowed<< (i ? ", " : "") << mesh_.cellZones()[i].name();
        }
        badEntry
        (
            dict, "cellZone", name,
            "the name of a cell zone of the mesh ("
          + (mesh_.cellZones().empty() ? string("it has none: topoSet makes"
            " them") : allowed.str()) + ")"
        );
    }
    where_ = name;
    const labelList& cells = mesh_.cellZones()[zonei_];
    inZone_.setSize(mesh_.nCells(), false);
    point lo(point::rootMax);
    point hi(point::rootMin);
    scalar volume = 0;
    for (const label celli : cells)
    {
        inZone_[celli] = true;
        volume += mesh_.V()[celli];
        for (const label pointi : mesh_.cellPoints()[celli])
        {
            lo = min(lo, mesh_.points()[pointi]);
            hi = max(hi, mesh_.points()[pointi]);
        }
    }
    reduce(lo, minOp<point>());
    reduce(hi, maxOp<point>());
    zoneCells_ = returnReduce(cells.size(), sumOp<label>());
    measure_ = returnReduce(volume, sumOp<scalar>());
    if (zoneCells_ == 0)
    {
        FatalIOErrorInFunction(dict)
            << "Cell zone " << name << " (entry 'cellZone' in " << dict.name()
            << ") has no cells: nothing to inject into" << nl
            << exit(FatalIOError);
    }
    box_ = boundBox(lo, hi);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::fiberFoam::InjectionSite::Point Foam::fiberFoam::InjectionSite::draw
(
    InjectionStream& stream
) const
{
    Point out{Zero, -1, Zero};
    const double u0 = stream.uniform();
    const double u1 = stream.uniform();
    const double u2 = stream.uniform();
    if (type_ != Type::patch)
    {
        const point& lo = box_.min();
        const point& hi = box_.max();
        out.p = point
        (
            lo.x() + u0*(hi.x() - lo.x()),
            lo.y() + u1*(hi.y() - lo.y()),
            lo.z() + u2*(hi.z() - lo.z())
        );
        return out;
    }
    // A triangle in proportion to its area, then a uniform point in it
    const scalar at = u0*cumulative_.last();
    label t = label
    (
        std::upper_bound(cumulative_.begin(), cumulative_.end(), at)
      - cumulative_.begin()
    );
    t = std::min(t, cumulative_.size() - 1);
    double s = u1;
    double r = u2;
    if (s + r > 1)
    {
        s = 1 - s;
        r = 1 - r;
    }
    const point& a = triangles_[3*t];
    const point& b = triangles_[3*t + 1];
    const point& c = triangles_[3*t + 2];
    out.p = a + s*(b - a) + r*(c - a);
    out.face = triangleFace_[t];
    out.inward = inward_[out.face];
    return out;
}


Foam::List<Foam::vector> Foam::fiberFoam::InjectionSite::faceVelocities
(
    const volVectorField& U
) const
{
    List<vector> values(inward_.size(), Zero);
    if (patchi_ < 0)
    {
        return values;
    }
    const fvPatchVectorField& Up = U.boundaryField()[patchi_];
    forAll(localFace_, fi)
    {
        if (localFace_[fi] >= 0)
        {
            values[fi] = Up[localFace_[fi]];
        }
    }
    // Each face from the one processor that holds it: a sum of zeros and
    // one value, exact
    Pstream::listCombineGather(values, plusEqOp<vector>());
    Pstream::listCombineScatter(values);
    return values;
}


Foam::string Foam::fiberFoam::InjectionSite::describe() const
{
    OStringStream os;
    switch (type_)
    {
        case Type::patch:
            os  << "patch " << where_ << " (" << inward_.size() << " faces, "
                << measure_ << " m2)";
            break;
        case Type::box:
            os  << "box " << box_ << " (" << measure_ << " m3)";
            break;
        case Type::cellZone:
            os  << "cellZone " << where_ << " (" << zoneCells_ << " cells, "
                << measure_ << " m3, drawn in its bounding box " << box_
                << ")";
            break;
    }
    return os.str();
}


// ************************************************************************* //
