/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberFoam::WallContacts

Description
    Where the fibres' segments touch the patches that rebound or stick them
    (PatchInteraction). A segment is a capsule of the fibre's diameter: at
    each of its two ends and its centre the nearest face of those patches
    within the capsule's radius plus a segment length plus the distance the
    segment moved in the step is found, and where
    the point lies less than the radius inside the fluid (or beyond the
    face), the capsule is that much inside the wall, along the face's inward
    normal. For a plane wall the deepest point of a capsule is one of its
    ends; the centre covers a wall curved within a segment.

    In a decomposed run every processor answers for the wall faces it holds
    the points of every processor's fibres (gathered), and the deepest answer
    goes back to the fibre's owner: O(segments) per processor and step, a
    cost the log's bookkeeping time shows.

    The search tree is built on the first call; a mesh without rebound or
    stick patches is never searched.

SourceFiles
    WallContacts.C

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_WallContacts_H
#define fiberFoam_WallContacts_H

#include "fvMesh.H"
#include "BoundaryFaceSearch.H"
#include "DynamicList.H"
#include "PatchInteraction.H"
#include "PeriodicImages.H"
#include "fiberfoam.h"

#include <memory>
#include <vector>

namespace Foam
{
namespace fiberFoam
{

class WallContacts
{
public:

    //- A segment's capsule inside a wall
    struct Contact
    {
        //- Index of the segment in the states given to find()
        label state;
        //- The contact point's offset along the segment axis, m
        scalar offset;
        //- The wall's normal into the fluid
        vector normal;
        //- How far the capsule is inside the wall, m
        scalar depth;
        //- The patch
        label patch;
    };


private:

    // Private data

        const fvMesh& mesh_;
        const PatchInteraction& interaction_;
        //- The points are searched at their periodic images in the mesh
        //  (a translation moves no wall)
        const PeriodicImages images_;
        //- The faces of the rebound and stick patches
        std::unique_ptr<BoundaryFaceSearch> search_;


    // Private Member Functions

        void build();

        //- This processor's deepest answer for a point of radius r: false
        //  when no wall face is near
        bool nearest
        (
            const point& p,
            const scalar r,
            const scalar reach,
            scalar& depth,
            vector& normal,
            label& patch
        ) const;


public:

    // Constructors

        WallContacts(const fvMesh& mesh, const PatchInteraction& interaction);


    // Member Functions

        //- The contacts of the segments of this processor's fibres (states,
        //  after a step of dt), deepest per point. Collective
        void find
        (
            const std::vector<fiberfoam_segment_state>& states,
            const scalar dt,
            DynamicList<Contact>& contacts
        );
};


} // End namespace fiberFoam
} // End namespace Foam

#endif

// ************************************************************************* //
