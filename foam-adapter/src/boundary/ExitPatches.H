/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberFoam::ExitPatches

Description
    The patch through which a point outside the mesh left it: the patch of
    the nearest boundary face, over every processor, among the patches a
    fibre can leave through (not processor or cyclic patches, which pass
    fibres on; empty ones too: a fibre that turns out of a two-dimensional
    mesh's layer leaves through them). A fibre moves
    less than a cell per step (the fibre Courant number of the log), so the
    nearest face of a segment centre just outside is the face it crossed.

    The search tree is built on the first query: a run whose fibres stay
    inside pays nothing.

SourceFiles
    ExitPatches.C

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_ExitPatches_H
#define fiberFoam_ExitPatches_H

#include "fvMesh.H"
#include "BoundaryFaceSearch.H"
#include "pointField.H"
#include "wordList.H"

#include <memory>

namespace Foam
{
namespace fiberFoam
{

class ExitPatches
{
    // Private data

        const fvMesh& mesh_;

        //- The faces of the patches a fibre leaves through
        std::unique_ptr<BoundaryFaceSearch> search_;


    // Private Member Functions

        void build();


public:

    // Constructors

        explicit ExitPatches(const fvMesh& mesh);


    // Member Functions

        //- Per point the index of the patch it left through (the same on
        //  every processor; -1 when the mesh has no such patch). Collective
        labelList patchesOf(const UList<point>& points);

        //- The name of a patch index from patchesOf ("none" for -1)
        word name(const label patchi) const;
};


} // End namespace fiberFoam
} // End namespace Foam

#endif

// ************************************************************************* //
