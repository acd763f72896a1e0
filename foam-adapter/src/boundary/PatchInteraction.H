/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberFoam::PatchInteraction

Description
    What a fibre does at each patch, in the terms of OpenFOAM's
    localInteraction: rebound (restitution e, friction mu), stick (the
    touching segment is held where it is) or escape (the fibre is removed
    when a segment centre leaves the mesh through the patch; escaped.dat).
    Cyclic patches pass fibres through (not configurable), processor patches
    hand them on, empty and wedge patches bound no fibre.

    The defaults go by patch type: wall -> rebound (e 1, mu 0, OpenFOAM's
    rebound defaults); symmetryPlane and symmetry -> rebound (e 1, mu 0: a
    mirror); every other patch (inlets, outlets: type patch) -> escape.

    \verbatim
    patchInteraction
    {
        "walls.*"   { type rebound; e 0.9; mu 0.1; }
        filter      { type stick; }
        outlet      { type escape; }
    }
    \endverbatim

    Usage (per patch name or regular expression):
    \table
        Property  | Description                          | Required | Default
        type      | rebound, stick or escape             | yes      |
        e         | restitution of the normal velocity, 0 to 1 | no | 1
        mu        | Coulomb friction coefficient, >= 0   | no       | 0
    \endtable

SourceFiles
    PatchInteraction.C

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_PatchInteraction_H
#define fiberFoam_PatchInteraction_H

#include "fvMesh.H"
#include "dictionary.H"
#include "Enum.H"

namespace Foam
{
namespace fiberFoam
{

class PatchInteraction
{
public:

    enum class Kind { none, rebound, stick, escape };

    static const Enum<Kind> kindNames;

    struct Rule
    {
        Kind kind = Kind::none;
        scalar e = 1;
        scalar mu = 0;
    };


private:

    // Private data

        //- Per patch index
        List<Rule> rules_;


public:

    // Constructors

        //- From the fiberCloud dictionary's optional 'patchInteraction'
        PatchInteraction(const fvMesh& mesh, const dictionary& dict);


    // Member Functions

        const Rule& rule(const label patchi) const { return rules_[patchi]; }

        //- Whether any patch rebounds or sticks fibres (the wall search runs)
        bool anyWalls() const;
};


} // End namespace fiberFoam
} // End namespace Foam

#endif

// ************************************************************************* //
