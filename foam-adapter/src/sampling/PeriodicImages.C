/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "PeriodicImages.H"
#include "cyclicPolyPatch.H"
#include "ops.H"

#include <cmath>

namespace
{

using namespace Foam;

// A FatalIOError naming the mesh's boundary file: OpenFOAM v1912 turns a
// FatalError thrown while it loads a function object into a warning and runs
// on without it (functionObjectList::read); a FatalIOError stops the solver.
#define FatalBoundaryErrorIn(patches)                                         \
    ::Foam::FatalIOError                                                      \
    (                                                                         \
        FUNCTION_NAME, __FILE__, __LINE__, (patches).objectPath()             \
    )

//- t or -t, whichever has its largest component positive: the two halves of
//  a pair, and processors, may see the separation with either sign
vector positive(const vector& t)
{
    direction largest = 0;
    for (direction c = 1; c < vector::nComponents; ++c)
    {
        if (mag(t[c]) > mag(t[largest]))
        {
            largest = c;
        }
    }
    return t[largest] < 0 ? -t : t;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * * //

Foam::fiberFoam::PeriodicImages::PeriodicImages(const polyMesh& mesh)
:
    translations_(),
    pairs_(),
    dual_(),
    lowest_()
{
    const polyBoundaryMesh& patches = mesh.boundaryMesh();

    // The same cyclic patches, in the same order, on every processor (the
    // processor patches come after them), so the reductions below match
    forAll(patches, patchi)
    {
        const polyPatch& pp = patches[patchi];
        const word& type = pp.type();
        if (type.find("cyclicAMI") != word::npos || type.find("cyclicACMI") != word::npos)
        {
            WarningInFunction
                << "fiberCloud: patch " << pp.name() << " is a " << type
                << " patch: fibres are not mapped through it, a fibre that"
                << " reaches it leaves the mesh (outOfMeshPolicy). Only"
                << " translational cyclic patches are periodic for the fibres."
                << endl;
            continue;
        }
        if (!isA<cyclicPolyPatch>(pp))
        {
            continue;
        }
        const cyclicPolyPatch& cpp = refCast<const cyclicPolyPatch>(pp);
        if (!cpp.owner())
        {
            continue;
        }

        const bool rotational = returnReduce
        (
            cpp.transform() == coupledPolyPatch::ROTATIONAL || !cpp.parallel(),
            orOp<bool>()
        );
        if (rotational)
        {
            FatalBoundaryErrorIn(patches)
                << "fiberCloud: cyclic patch " << cpp.name() << " (pair "
                << cpp.name() << '/' << cpp.neighbPatch().name() << ") is"
                << " rotational. Fibres cross translational cyclic patches"
                << " only; rotational periodicity is not supported." << nl
                << "    Use a translational cyclic pair, or a wall or an"
                << " outlet there (a fibre reaching it then leaves the mesh)."
                << exit(FatalIOError);
        }
        if (cpp.separated() && cpp.separation().size() > 1)
        {
            FatalBoundaryErrorIn(patches)
                << "fiberCloud: cyclic patch " << cpp.name() << " (pair "
                << cpp.name() << '/' << cpp.neighbPatch().name() << ") has a"
                << " separation that differs from face to face: not one"
                << " translation, so fibres cannot be mapped through it."
                << exit(FatalIOError);
        }

        // The processors that hold faces of the pair (own or processorCyclic)
        // know its separation; the others see none
        vector t = Zero;
        label holders = 0;
        if (cpp.separated())
        {
            t = positive(cpp.separation()[0]);
            holders = 1;
        }
        reduce(t, sumOp<vector>());
        reduce(holders, sumOp<label>());
        if (holders == 0)
        {
            // Collocated (a baffle pair) or no faces anywhere: no translation
            continue;
        }
        t /= scalar(holders);
        // Components at round-off of the face centres (1e-19 m in a 0.01 m
        // box) are zero: an image must not move a point across the
        // translation by a few units in the last place
        for (direction c = 0; c < vector::nComponents; ++c)
        {
            if (mag(t[c]) < 1e-10*mag(t))
            {
                t[c] = 0;
            }
        }

        // A boundary split into several pairs gives the same translation
        // several times
        bool known = false;
        forAll(translations_, k)
        {
            const vector& s = translations_[k];
            const scalar tol = 1e-8*mag(s);
            if (mag(t - s) <= tol)
            {
                known = true;
                break;
            }
            if (mag(t ^ s) <= tol*mag(t))
            {
                FatalBoundaryErrorIn(patches)
                    << "fiberCloud: the cyclic pairs of patches " << pairs_[k]
                    << " and " << cpp.name() << " translate along the same"
                    << " direction by different lengths, " << s << " and "
                    << t << ": not one period." << exit(FatalIOError);
            }
        }
        if (!known)
        {
            translations_.append(t);
            pairs_.append(cpp.name() + '/' + cpp.neighbPatch().name());
        }
    }

    const label n = translations_.size();
    if (n == 0)
    {
        return;
    }

    // Dual basis: dual_[j] & translations_[k] = (j == k), dual_ in the span
    // of the translations
    const List<vector>& t = translations_;
    dual_.setSize(n);
    bool independent = true;
    if (n == 1)
    {
        dual_[0] = t[0]/magSqr(t[0]);
    }
    else if (n == 2)
    {
        const scalar a = t[0] & t[0];
        const scalar b = t[0] & t[1];
        const scalar c = t[1] & t[1];
        const scalar det = a*c - b*b;
        independent = det > 1e-12*a*c;
        if (independent)
        {
            dual_[0] = (c*t[0] - b*t[1])/det;
            dual_[1] = (a*t[1] - b*t[0])/det;
        }
    }
    else if (n == 3)
    {
        const scalar triple = t[0] & (t[1] ^ t[2]);
        independent = mag(triple) > 1e-6*mag(t[0])*mag(t[1])*mag(t[2]);
        if (independent)
        {
            dual_[0] = (t[1] ^ t[2])/triple;
            dual_[1] = (t[2] ^ t[0])/triple;
            dual_[2] = (t[0] ^ t[1])/triple;
        }
    }
    else
    {
        independent = false;
    }
    if (!independent)
    {
        FatalBoundaryErrorIn(patches)
            << "fiberCloud: the translations of the cyclic pairs " << pairs_
            << ", " << translations_ << ", are not linearly independent:"
            << " periodicity of this kind is not supported." << exit(FatalIOError);
    }

    // The mesh's extent along each translation, over all processors
    const pointField& points = mesh.points();
    lowest_.setSize(n);
    List<scalar> highest(n);
    for (label k = 0; k < n; ++k)
    {
        scalar lo = VGREAT;
        scalar hi = -VGREAT;
        for (const point& p : points)
        {
            const scalar c = dual_[k] & p;
            lo = min(lo, c);
            hi = max(hi, c);
        }
        reduce(lo, minOp<scalar>());
        reduce(hi, maxOp<scalar>());
        lowest_[k] = lo;
        highest[k] = hi;
    }

    Info<< "    periodic (translational cyclic pairs): fibres cross them"
        << " whole, sampled at their image in the mesh: ";
    writeTranslations(Info);
    Info<< nl;
    for (label k = 0; k < n; ++k)
    {
        if (mag(highest[k] - lowest_[k] - 1) > 1e-6)
        {
            WarningInFunction
                << "fiberCloud: along the translation " << translations_[k]
                << " of the cyclic pair " << pairs_[k] << " the mesh spans "
                << highest[k] - lowest_[k] << " periods, not one (its cyclic"
                << " patches are not planes normal to the translation):"
                << " segment centres are mapped by whole periods into the"
                << " mesh's extent along it, and one whose image is not in"
                << " the mesh has left it (outOfMeshPolicy)." << endl;
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::point Foam::fiberFoam::PeriodicImages::image(const point& p) const
{
    point q = p;
    forAll(translations_, k)
    {
        // Whole periods between p and the mesh's extent (kept a scalar: a
        // point far away must not overflow a label)
        const scalar periods = std::floor((dual_[k] & p) - lowest_[k]);
        if (periods != 0)
        {
            q -= periods*translations_[k];
        }
    }
    return q;
}


void Foam::fiberFoam::PeriodicImages::writeTranslations(Ostream& os) const
{
    forAll(translations_, k)
    {
        os  << (k ? ", " : "") << pairs_[k] << " translation "
            << translations_[k];
    }
}


// ************************************************************************* //
