/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
    FiberDictionary: the fibres, their properties, and the fibres that
    'generate' places at random (seeded).
\*---------------------------------------------------------------------------*/

#include "FiberDictionary.H"
#include "DictionaryReading.H"
#include "FiberSchema.H"
#include "CoreCloud.H"
#include "FiberFit.H"
#include "PeriodicImages.H"
#include "CellSearch.H"
#include "Random.H"
#include "boundBox.H"

#include <cmath>
#include <limits>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

::fiberfoam_fiber_params Foam::fiberFoam::FiberDictionary::readFiberParams
(
    const dictionary& fd,
    const dictionary& pd
) const
{
    fiberfoam_fiber_params p;
    checkStatus
    (
        fiberfoam_fiber_params_default(&p),
        "fiberfoam_fiber_params_default", nullptr, &fd
    );

    {
        const dictionary& d = source(fd, pd, "segments");
        const label n = d.get<label>("segments", keyType::LITERAL);
        if (n < 1 || n > 100000)
        {
            badEntry(d, "segments", show(n), "an integer from 1 to 100000");
        }
        p.segments = uint32_t(n);
    }
    p.length = getScalar(source(fd, pd, "length"), "length", 0, false);
    p.diameter = getScalar(source(fd, pd, "diameter"), "diameter", 0, false);
    {
        const dictionary& d = source(fd, pd, "density");
        if (d.found("density", keyType::LITERAL))
        {
            p.density = getScalar(d, "density", 0, false);
        }
    }
    {
        const dictionary& d = source(fd, pd, "youngsModulus");
        if (d.found("youngsModulus", keyType::LITERAL))
        {
            p.youngs_modulus = getScalar(d, "youngsModulus", 0, false);
        }
    }
    {
        const dictionary& d = source(fd, pd, "shearModulus");
        if (d.found("shearModulus", keyType::LITERAL))
        {
            p.has_shear_modulus = 1;
            p.shear_modulus = getScalar(d, "shearModulus", 0, false);
        }
    }
    {
        const dictionary& d = source(fd, pd, "curvatureRadius");
        if (d.found("curvatureRadius", keyType::LITERAL))
        {
            p.curvature_radius = getScalar(d, "curvatureRadius", 0, true);
        }
    }
    {
        const dictionary& d = source(fd, pd, "initialCurvatureRadius");
        if (d.found("initialCurvatureRadius", keyType::LITERAL))
        {
            p.has_initial_shape = 1;
            p.initial_curvature_radius =
                getScalar(d, "initialCurvatureRadius", 0, true);
        }
    }
    {
        const dictionary& d = source(fd, pd, "bendPlaneNormal");
        if (d.found("bendPlaneNormal", keyType::LITERAL))
        {
            p.has_bend_plane_normal = 1;
            copyVector(getDirection(d, "bendPlaneNormal"), p.bend_plane_normal);
        }
    }
    {
        const dictionary& d = source(fd, pd, "constraint");
        if (d.found("constraint", keyType::LITERAL))
        {
            const word c = d.get<word>("constraint");
            if (c == "free")
            {
                p.constraint = FIBERFOAM_CONSTRAINT_FREE;
            }
            else if (c == "clamped")
            {
                p.constraint = FIBERFOAM_CONSTRAINT_CLAMPED;
                const dictionary& ds = source(fd, pd, "clampedSegment");
                const label s = ds.get<label>("clampedSegment");
                if (s < 0 || s >= label(p.segments))
                {
                    badEntry
                    (
                        ds, "clampedSegment", show(s),
                        "a segment index from 0 to " + show(p.segments - 1)
                    );
                }
                p.clamped_segment = uint32_t(s);
            }
            else if (c == "pinnedStart")
            {
                p.constraint = FIBERFOAM_CONSTRAINT_PINNED_START;
            }
            else if (c == "pinnedEnd")
            {
                p.constraint = FIBERFOAM_CONSTRAINT_PINNED_END;
            }
            else
            {
                badEntry
                (
                    d, "constraint", c,
                    "free, clamped, pinnedStart or pinnedEnd"
                );
            }
        }
    }
    return p;
}


void Foam::fiberFoam::FiberDictionary::readFibers
(
    const fvMesh& mesh,
    const dictionary& dict
)
{
    const dictionary& props =
        dict.found("fiberProperties", keyType::LITERAL)
      ? dict.subDict("fiberProperties")
      : dictionary::null;
    checkKnownEntries(props, fiberPropertyEntries, "fiberProperties");

    const bool hasList = dict.found("fibers", keyType::LITERAL);
    const bool hasGen = dict.found("generate", keyType::LITERAL);
    const bool injected = dict.found("injection", keyType::LITERAL);
    if (!hasList && !hasGen && !injected)
    {
        FatalIOErrorInFunction(dict)
            << "No fibres in " << dict.name() << ": give a dictionary"
            << " 'fibers' of named fibres { centre (x y z); direction"
            << " (x y z); }, a dictionary 'generate' { number N; } and/or a"
            << " dictionary 'injection' of injectors" << nl
            << exit(FatalIOError);
    }

    if (hasList)
    {
        const dictionary& fibersDict = getSubDict
        (
            dict, "fibers",
            "a dictionary of named fibres, e.g."
            " fibers { fiber1 { centre (0 0 0); direction (1 0 0); } }"
        );
        for (const entry& e : fibersDict)
        {
            if (!e.isDict())
            {
                badEntry
                (
                    fibersDict, e.keyword(), "(not a dictionary)",
                    "each entry of 'fibers' is a dictionary with at least"
                    " 'centre' and 'direction'"
                );
            }
            const dictionary& fd = e.dict();
            checkKnownEntries
            (
                fd, join(fiberPropertyEntries, fiberPlacementEntries),
                "fibre '" + e.keyword() + "' of 'fibers'"
            );
            FiberSpec spec;
            spec.name = e.keyword();
            spec.params = readFiberParams(fd, props);
            copyVector(getPoint(fd, "centre"), spec.params.centre);
            copyVector(getDirection(fd, "direction"), spec.params.direction);
            fibers_.push_back(spec);
        }
    }

    if (hasGen)
    {
        readGenerated(mesh, dict.subDict("generate"), props);
    }

    if (fibers_.empty() && !injected)
    {
        FatalIOErrorInFunction(dict)
            << "No fibres in " << dict.name() << ": 'fibers' is empty"
            << nl << exit(FatalIOError);
    }
}


void Foam::fiberFoam::FiberDictionary::readGenerated
(
    const fvMesh& mesh,
    const dictionary& gd,
    const dictionary& props
)
{
    checkKnownEntries
    (
        gd, join(fiberPropertyEntries, generateEntries), "'generate'"
    );
    const label n = gd.get<label>("number");
    if (n < 1 || n > 10000000)
    {
        badEntry(gd, "number", show(n), "an integer from 1 to 10000000");
    }
    const label seed = gd.getOrDefault<label>("seed", 1);
    Info<< "    generate: " << n << " fibres, seed " << seed << nl;

    const fiberfoam_fiber_params base = readFiberParams(gd, props);

    // Centres: random in a box, or given
    const bool randomPositions = isRandom(gd, "positions");
    List<point> positions;
    boundBox box;
    if (randomPositions)
    {
        if (gd.found("box", keyType::LITERAL))
        {
            const List<point> corners = gd.get<List<point>>("box");
            if
            (
                corners.size() != 2
             || cmptMin(corners[1] - corners[0]) < 0
            )
            {
                badEntry
                (
                    gd, "box", show(corners),
                    "two corners ((xmin ymin zmin) (xmax ymax zmax))"
                    " with min <= max"
                );
            }
            box = boundBox(corners[0], corners[1]);
        }
        else
        {
            // Default: the mesh's bounding box (over all processors), less
            // half a fibre length on each side where it is wide enough
            box = mesh.bounds();
            const scalar margin = 0.5*base.length;
            point lo = box.min();
            point hi = box.max();
            for (direction d = 0; d < vector::nComponents; ++d)
            {
                if (hi[d] - lo[d] > 2*margin)
                {
                    lo[d] += margin;
                    hi[d] -= margin;
                }
                else
                {
                    lo[d] = hi[d] = 0.5*(lo[d] + hi[d]);
                }
            }
            box = boundBox(lo, hi);
        }
        Info<< "    generate: random centres in " << box << nl;
    }
    else
    {
        positions = gd.get<List<point>>("positions");
        if (positions.size() != n)
        {
            badEntry
            (
                gd, "positions", "(a list of " + show(positions.size())
              + " points)", "'random' or a list of 'number' = " + show(n)
              + " points"
            );
        }
    }

    // Directions: random on the unit sphere, one for all, or given
    const bool oneDirection = gd.found("direction", keyType::LITERAL);
    const bool randomDirections = !oneDirection && isRandom(gd, "directions");
    List<vector> directions;
    if (oneDirection)
    {
        directions = List<vector>(n, getDirection(gd, "direction"));
    }
    else if (!randomDirections)
    {
        directions = gd.get<List<vector>>("directions");
        if (directions.size() != n)
        {
            badEntry
            (
                gd, "directions", "(a list of " + show(directions.size())
              + " vectors)", "'random' or a list of 'number' = " + show(n)
              + " vectors"
            );
        }
        forAll(directions, i)
        {
            const vector& v = directions[i];
            if
            (
                !isFinite(v.x()) || !isFinite(v.y()) || !isFinite(v.z())
             || !(largestComponent(v) > 0)
            )
            {
                badEntry
                (
                    gd, "directions", "(" + show(v) + " at index " + show(i)
                  + ")", "finite, non-zero vectors"
                );
            }
        }
    }

    // On a two-dimensional mesh (an 'empty' direction, one cell layer)
    // random directions lie in the mesh's plane: a fibre across the layer
    // would leave it
    const Vector<label>& solved = mesh.solutionD();
    if (randomDirections && mesh.nSolutionD() < vector::nComponents)
    {
        Info<< "    generate: random directions in the plane of the"
            << " two-dimensional mesh (solved directions " << solved << ")"
            << nl;
    }

    // The same seed on every processor: every processor knows the same
    // fibres (and places the ones it owns)
    Random rnd(seed);
    auto draw = [&](const label i) -> fiberfoam_fiber_params
    {
        fiberfoam_fiber_params params = base;
        const point c =
            randomPositions ? rnd.position<point>(box.min(), box.max())
          : positions[i];

        vector dir(Zero);
        if (randomDirections)
        {
            while (mag(dir) < 1e-6)
            {
                dir = vector
                (
                    rnd.GaussNormal<scalar>(),
                    rnd.GaussNormal<scalar>(),
                    rnd.GaussNormal<scalar>()
                );
                // Gaussian components: uniform on the sphere, or on the
                // circle of the solved directions
                for (direction d = 0; d < vector::nComponents; ++d)
                {
                    if (solved[d] < 0)
                    {
                        dir[d] = 0;
                    }
                }
            }
        }
        else
        {
            dir = directions[i];
        }
        copyVector(c, params.centre);
        // The core normalises; scaled here only so that nothing overflows
        copyVector(dir/largestComponent(dir), params.direction);
        return params;
    };

    const label first = label(fibers_.size());
    std::vector<fiberfoam_fiber_params> drawn;
    drawn.reserve(size_t(n));
    for (label i = 0; i < n; ++i)
    {
        drawn.push_back(draw(i));
    }

    // Random centres: a candidate that does not lie wholly inside the mesh
    // (a segment centre or end outside every cell, e.g. in a step's solid
    // corner) is drawn again, in rounds, in the order of the fibres, so that
    // serial and decomposed runs draw the same fibres; the first round is
    // the draw itself
    if (randomPositions)
    {
        const PeriodicImages images(mesh);
        CellSearch cells(mesh);
        label redrawn = 0;
        labelList misfits(identity(n));
        const label maxRounds = 1000;
        for (label round = 0; !misfits.empty(); ++round)
        {
            if (round == maxRounds)
            {
                FatalIOErrorInFunction(gd)
                    << "generate: " << misfits.size() << " of " << n
                    << " fibres did not lie wholly inside the mesh in "
                    << maxRounds << " draws each (" << redrawn
                    << " candidates drawn again): the box " << box
                    << " leaves no room for fibres of length " << base.length
                    << " m. Give a 'box' inside the flow domain, or shorter"
                    << " fibres" << nl << exit(FatalIOError);
            }
            if (round > 0)
            {
                for (const label i : misfits)
                {
                    drawn[size_t(i)] = draw(i);
                    ++redrawn;
                }
            }
            // The misfits' candidates, over every processor (FiberFit)
            std::vector<fiberfoam_fiber_params> candidates;
            candidates.reserve(size_t(misfits.size()));
            for (const label i : misfits)
            {
                candidates.push_back(drawn[size_t(i)]);
            }
            const boolList fits = whollyInside
            (
                cells, images, cloudParams_, candidates,
                [&](const label k)
                {
                    return "generating fibre "
                      + std::to_string(first + misfits[k]);
                },
                gd
            );
            DynamicList<label> still;
            forAll(misfits, k)
            {
                if (!fits[k])
                {
                    still.append(misfits[k]);
                }
            }
            misfits = still;
        }
        Info<< "    generate: every fibre wholly inside the mesh; " << redrawn
            << " candidates outside it drawn again" << nl;
    }

    for (label i = 0; i < n; ++i)
    {
        FiberSpec spec;
        spec.name = "fiber" + Foam::name(first + i);
        spec.params = drawn[size_t(i)];
        fibers_.push_back(spec);
    }
}


// ************************************************************************* //
