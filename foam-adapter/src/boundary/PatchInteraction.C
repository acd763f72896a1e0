/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "PatchInteraction.H"
#include "DictionaryReading.H"
#include "coupledPolyPatch.H"
#include "emptyPolyPatch.H"
#include "wedgePolyPatch.H"
#include "wallPolyPatch.H"
#include "symmetryPlanePolyPatch.H"
#include "symmetryPolyPatch.H"

// * * * * * * * * * * * * * * * Static Data * * * * * * * * * * * * * * * * //

const Foam::Enum<Foam::fiberFoam::PatchInteraction::Kind>
Foam::fiberFoam::PatchInteraction::kindNames
({
    {Kind::rebound, "rebound"},
    {Kind::stick, "stick"},
    {Kind::escape, "escape"},
});


namespace
{

bool passesFibres(const Foam::polyPatch& pp)
{
    return
        Foam::isA<Foam::coupledPolyPatch>(pp)
     || Foam::isA<Foam::emptyPolyPatch>(pp)
     || Foam::isA<Foam::wedgePolyPatch>(pp);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fiberFoam::PatchInteraction::PatchInteraction
(
    const fvMesh& mesh,
    const dictionary& dict
)
:
    rules_(mesh.boundaryMesh().size())
{
    const polyBoundaryMesh& patches = mesh.boundaryMesh();
    forAll(patches, patchi)
    {
        const polyPatch& pp = patches[patchi];
        Rule& r = rules_[patchi];
        if (passesFibres(pp))
        {
            r.kind = Kind::none;
        }
        else if
        (
            isA<wallPolyPatch>(pp) || isA<symmetryPlanePolyPatch>(pp)
         || isA<symmetryPolyPatch>(pp)
        )
        {
            r.kind = Kind::rebound;
        }
        else
        {
            r.kind = Kind::escape;
        }
    }

    const dictionary* pi = dict.findDict("patchInteraction", keyType::LITERAL);
    if (pi)
    {
        for (const entry& e : *pi)
        {
            if (!e.isDict())
            {
                badEntry
                (
                    *pi, e.keyword(), "(not a dictionary)",
                    "a dictionary { type rebound | stick | escape; e 1; mu 0; }"
                    " per patch name or regular expression"
                );
            }
            const dictionary& pd = e.dict();
            checkKnownEntries
            (
                pd, wordList({"type", "e", "mu"}), "a patch's interaction"
            );
            const labelList matched = patches.indices(e.keyword());
            if (matched.empty())
            {
                badEntry
                (
                    *pi, e.keyword(), "(matches no patch)",
                    "a patch name or regular expression; the patches are "
                  + show(patches.names())
                );
            }
            const word type = pd.get<word>("type");
            if (!kindNames.found(type))
            {
                badEntry(pd, "type", type, "rebound, stick or escape");
            }
            Rule r;
            r.kind = kindNames.get(type);
            r.e = getScalarOr(pd, "e", 1, 0, true, 1);
            r.mu = getScalarOr(pd, "mu", 0, 0, true);
            for (const label patchi : matched)
            {
                if (passesFibres(patches[patchi]))
                {
                    badEntry
                    (
                        *pi, e.keyword(), "(patch " + patches[patchi].name()
                      + " of type " + patches[patchi].type() + ")",
                        "a patch that bounds the flow: cyclic patches pass"
                        " fibres through, processor patches hand them on, empty"
                        " and wedge patches bound none"
                    );
                }
                rules_[patchi] = r;
            }
        }
    }

    Info<< "    patch interaction:";
    forAll(patches, patchi)
    {
        const Rule& r = rules_[patchi];
        if (r.kind == Kind::none)
        {
            continue;
        }
        Info<< ' ' << patches[patchi].name() << ' ' << kindNames[r.kind];
        if (r.kind == Kind::rebound)
        {
            Info<< " (e " << r.e << ", mu " << r.mu << ')';
        }
    }
    Info<< nl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::fiberFoam::PatchInteraction::anyWalls() const
{
    for (const Rule& r : rules_)
    {
        if (r.kind == Kind::rebound || r.kind == Kind::stick)
        {
            return true;
        }
    }
    return false;
}


// ************************************************************************* //
