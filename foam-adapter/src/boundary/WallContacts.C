/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "WallContacts.H"
#include "ProcessorLists.H"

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
    search_()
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
    search_.reset(new BoundaryFaceSearch(mesh_, faces));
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
    point where;
    const label facei = search_->nearest(p, reach, where);
    if (facei < 0)
    {
        return false;
    }
    // Boundary face normals point out of the domain
    const vector out = mesh_.faceAreas()[facei]/mag(mesh_.faceAreas()[facei]);
    const scalar inside = (where - p) & out;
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
    const scalar dt,
    DynamicList<Contact>& contacts
)
{
    contacts.clear();
    if (!search_)
    {
        build();
    }

    // The query points: each segment's two ends and centre, with the
    // capsule's radius and how far to look (a segment length and the step's
    // displacement more: a point that went past a wall within the step)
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
        const vector v(s.velocity[0], s.velocity[1], s.velocity[2]);
        const vector w
        (
            s.angular_velocity[0], s.angular_velocity[1], s.angular_velocity[2]
        );
        const scalar moved = (mag(v) + h*mag(w))*dt;
        const scalar offsets[3] = {-h, 0, h};
        for (label k = 0; k < 3; ++k)
        {
            const label j = 3*label(i) + k;
            offset[j] = offsets[k];
            points[j] = images_.image(c + offsets[k]*axis);
            radius[j] = 0.5*s.diameter;
            reach[j] = radius[j] + s.length + moved;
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
        // Every processor's points to every processor (x, y, z, radius,
        // reach); each answers for its wall faces and sends its hits back to
        // the points' owner (index, depth, normal, patch), which keeps the
        // deepest
        const label me = Pstream::myProcNo();
        List<DynamicList<scalar>> outgoing(Pstream::nProcs());
        DynamicList<scalar>& mine = outgoing[me];
        forAll(points, j)
        {
            mine.append(points[j].x());
            mine.append(points[j].y());
            mine.append(points[j].z());
            mine.append(radius[j]);
            mine.append(reach[j]);
        }
        forAll(outgoing, q)
        {
            if (q != me)
            {
                outgoing[q] = mine;
            }
        }
        const List<scalarList> queries = sendToProcessors(outgoing);

        List<DynamicList<scalar>> answers(Pstream::nProcs());
        forAll(queries, q)
        {
            const scalarList& v = queries[q];
            for (label j = 0; 5*j + 5 <= v.size(); ++j)
            {
                const scalar* x = &v[5*j];
                scalar dj = 0;
                vector nj = Zero;
                label pj = -1;
                if (nearest(point(x[0], x[1], x[2]), x[3], x[4], dj, nj, pj))
                {
                    answers[q].append(j);
                    answers[q].append(dj);
                    answers[q].append(nj.x());
                    answers[q].append(nj.y());
                    answers[q].append(nj.z());
                    answers[q].append(pj);
                }
            }
        }
        for (const scalarList& v : sendToProcessors(answers))
        {
            for (label k = 0; k + 6 <= v.size(); k += 6)
            {
                const label j = label(v[k]);
                if (v[k + 1] > depth[j])
                {
                    depth[j] = v[k + 1];
                    normal[j] = vector(v[k + 2], v[k + 3], v[k + 4]);
                    patch[j] = label(v[k + 5]);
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
