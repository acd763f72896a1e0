/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberFoam::ContactClusters

Description
    Which processor steps each fibre when contacts are on in a decomposed
    run: fibres that may touch in a step are stepped by one processor.

    The core finds and solves the contacts among the fibres it holds. So
    before each step, every segment gets a box that its capsule cannot
    leave in the step: the bounds of its ends now and where the flow
    sampled at its centre (U, and grad(U) along its half axis) carries them
    in the step, widened by its radius and by half the halo (the halo:
    twice the largest fibre diameter). The boxes are gathered on every
    processor; two fibres with a pair of segment boxes that, widened by
    another half halo, overlap (in the contact box's periodic images) are
    joined, and chains of them form a cluster. Each cluster goes to the
    processor that owns (by its middle segment) the cluster's fibre of the
    smallest index; every processor computes the same answer from the same
    boxes.

    Two fibres of different clusters are then at least a halo apart for the
    whole step as long as each stays in its box: it may move up to half a
    halo (one diameter) a step against the flow's own motion, far more than
    the contacts let a step move a segment against its neighbours. After the
    step every processor checks that its fibres stayed in their boxes; a
    fibre that left its box is a FatalError naming it and the step (a
    contact across processors could have been missed), never silence.

    Each cluster is solved whole by one core, with the fibres' dictionary
    indices as the contacts' order (fiberfoam_cloud_set_contact_order), as
    a serial run solves it. What is not the same: in a serial run the solve
    of one cluster can depend on the others' (the search repeated when any
    segment moved too far, the iteration on real steps when any group does
    not converge), so a decomposed run equals a serial one bit for bit only
    while those do not happen (docs/contacts.md).

    Cost: a box per segment gathered on every processor each step (9
    numbers a segment) and the clusters found by a cell list over all of
    them: linear in the segments, on every processor. In a dense suspension, where the
    boxes chain through the whole domain, one processor steps every fibre:
    right, but not parallel.

SourceFiles
    ContactClusters.C

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_ContactClusters_H
#define fiberFoam_ContactClusters_H

#include "FiberOwnership.H"
#include "boundBox.H"

#include <vector>

namespace Foam
{
namespace fiberFoam
{

class ContactClusters
{
    // Private data

        //- The contact box's edges, m (0: not periodic along it)
        vector period_;

        //- The halo, m: twice the largest fibre diameter, this step
        scalar halo_;

        //- This step: every segment's box (each fibre's in segment order),
        //  and per fibre (dictionary index) where its boxes start (-1: none)
        std::vector<boundBox> segmentBoxes_;
        std::vector<label> boxStart_;

        //- Per fibre this step: the processor that steps it
        std::vector<label> stepper_;

        //- Clusters of more than one fibre and the largest one, this step
        label joined_;
        label largest_;


    // Private Member Functions

        //- Whether the boxes a and b, each widened by half the halo, overlap
        //  in some periodic image
        bool near(const boundBox& a, const boundBox& b) const;


public:

    // Constructors

        //- period: the contact box's edges (nullptr: all of space)
        explicit ContactClusters(const double* period);


    // Member Functions

        //- Per local fibre (FiberOwnership's index; -1 for a free place)
        //  the processor to step it this step. segments, states, U, gradU
        //  and holder: per active segment here, in the core's order.
        //  Collective
        void steppers
        (
            const FiberOwnership& ownership,
            const ActiveSegments& segments,
            const std::vector<fiberfoam_segment_state>& states,
            const UList<vector>& U,
            const UList<tensor>& gradU,
            const labelUList& holder,
            const scalar dt,
            labelList& stepper
        );

        //- After the step: every fibre here stayed in its box, else a
        //  FatalError naming it. states: the active segments here, in the
        //  core's order. Collective
        void checkStayed
        (
            const FiberOwnership& ownership,
            const std::vector<fiberfoam_segment_state>& states,
            const scalar time
        ) const;

        //- The processor that steps fibre (dictionary index) this step
        label stepperOf(const label fiber) const;

        //- Clusters of more than one fibre and the largest, this step
        label joined() const { return joined_; }
        label largest() const { return largest_; }
};


} // End namespace fiberFoam
} // End namespace Foam

#endif

// ************************************************************************* //
