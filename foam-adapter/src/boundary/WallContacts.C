/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "WallContacts.H"
#include "treeBoundBox.H"
#include "Random.H"
#include "PstreamBuffers.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fiberFoam::WallContacts::WallContacts
(
    const fvMesh& mesh,
    const PatchInteraction& interaction
)
:
    mesh_(mesh),
    interaction_(interaction),
    images_(mesh),
    faces_(),
    tree_()
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::fiberFoam::WallContacts::build()
{
    DynamicList<label> faces;
    const polyBoundaryMesh& patches = mesh_.boundaryMesh();
    forAll(patches, patchi)
    {
        const PatchInteraction::Kind k = interaction_.rule(patchi).kind;
        if (k != PatchInteraction::Kind::rebound && k != PatchInteraction::Kind::stick)
        {
            continue;
        }
        forAll(patches[patchi], i)
        {
            faces.append(patches[patchi].start() + i);
        }
    }
    faces_.transfer(faces);
    Random rndGen(123456);
    treeBoundBox overall(mesh_.points());
    overall = overall.extend(rndGen, 1e-4);
    overall.min() -= point::uniform(ROOTVSMALL);
    overall.max() += point::uniform(ROOTVSMALL);
    tree_.reset
    (
        new indexedOctree<treeDataFace>
        (
            treeDataFace(false, mesh_, faces_), overall, 8, 10, 3.0
        )
    );
}


bool Foam::fiberFoam::WallContacts::nearest
(
    const point& p,
    const scalar r,
    const scalar reach,
    scalar& depth,
    vector& normal,
    label& patch
) const
{
    if (faces_.empty())
    {
        return false;
    }
    const pointIndexHit hit = tree_->findNearest(p, sqr(reach));
    if (!hit.hit())
    {
        return false;
    }
    const label facei = faces_[hit.index()];
    // Boundary face normals point out of the domain
    const vector out = mesh_.faceAreas()[facei]/mag(mesh_.faceAreas()[facei]);
    const scalar inside = (hit.hitPoint() - p) & out;
    depth = r - inside;
    if (depth <= 0)
    {
        return false;
    }
    normal = -out;
    patch = mesh_.boundaryMesh().whichPatch(facei);
    return true;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fiberFoam::WallContacts::find
(
    const std::vector<fiberfoam_segment_state>& states,
    DynamicList<Contact>& contacts
)
{
    contacts.clear();
    if (!tree_)
    {
        build();
    }

    // The query points: each segment's two ends and centre, with the
    // capsule's radius and how far to look (a segment length more: a point
    // that went past a wall within the step)
    const label nPoints = 3*label(states.size());
    pointField points(nPoints);
    scalarField radius(nPoints);
    scalarField reach(nPoints);
    scalarField offset(nPoints);
    for (size_t i = 0; i < states.size(); ++i)
    {
        const fiberfoam_segment_state& s = states[i];
        const vector axis(s.frame[2], s.frame[5], s.frame[8]);
        const point c(s.position[0], s.position[1], s.position[2]);
        const scalar h = 0.5*s.length;
        const scalar offsets[3] = {-h, 0, h};
        for (label k = 0; k < 3; ++k)
        {
            const label j = 3*label(i) + k;
            offset[j] = offsets[k];
            points[j] = images_.image(c + offsets[k]*axis);
            radius[j] = 0.5*s.diameter;
            reach[j] = radius[j] + s.length;
        }
    }

    scalarField depth(nPoints, 0);
    vectorField normal(nPoints, Zero);
    labelField patch(nPoints, -1);

    if (!Pstream::parRun())
    {
        forAll(points, j)
        {
            nearest(points[j], radius[j], reach[j], depth[j], normal[j], patch[j]);
        }
    }
    else
    {
        // Every processor's points to every processor; each answers for its
        // wall faces and sends its hits back to the points' owner, which
        // keeps the deepest
        const label me = Pstream::myProcNo();
        List<pointField> allPoints(Pstream::nProcs());
        List<scalarField> allRadius(Pstream::nProcs());
        List<scalarField> allReach(Pstream::nProcs());
        allPoints[me] = points;
        allRadius[me] = radius;
        allReach[me] = reach;
        Pstream::gatherList(allPoints);
        Pstream::scatterList(allPoints);
        Pstream::gatherList(allRadius);
        Pstream::scatterList(allRadius);
        Pstream::gatherList(allReach);
        Pstream::scatterList(allReach);

        PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
        forAll(allPoints, q)
        {
            DynamicList<label> index;
            DynamicList<scalar> d;
            DynamicList<vector> n;
            DynamicList<label> pa;
            forAll(allPoints[q], j)
            {
                scalar dj = 0;
                vector nj = Zero;
                label pj = -1;
                if (nearest(allPoints[q][j], allRadius[q][j], allReach[q][j], dj, nj, pj))
                {
                    index.append(j);
                    d.append(dj);
                    n.append(nj);
                    pa.append(pj);
                }
            }
            UOPstream os(q, buffers);
            os << labelList(index) << scalarList(d) << List<vector>(n) << labelList(pa);
        }
        buffers.finishedSends();
        forAll(allPoints, q)
        {
            UIPstream is(q, buffers);
            labelList index;
            scalarList d;
            List<vector> n;
            labelList pa;
            is >> index >> d >> n >> pa;
            forAll(index, k)
            {
                const label j = index[k];
                if (d[k] > depth[j])
                {
                    depth[j] = d[k];
                    normal[j] = n[k];
                    patch[j] = pa[k];
                }
            }
        }
    }

    forAll(points, j)
    {
        if (patch[j] >= 0)
        {
            contacts.append(Contact{j/3, offset[j], normal[j], depth[j], patch[j]});
        }
    }
}


// ************************************************************************* //
