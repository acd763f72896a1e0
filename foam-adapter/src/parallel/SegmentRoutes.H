/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberFoam::SegmentRoutes

Description
    Per-segment payloads between processors, out along a route and back.

    A route is, per processor q, the list of the caller's items (segments)
    addressed to q. send() carries a payload of a fixed number of values
    per item to its processor and returns, per processor, the payloads that
    arrived from it (this processor's own items at its own index, not sent
    anywhere). reply() carries an answer to every item that arrived back to
    the processor that sent it, where it comes out in the order of that
    processor's route. So one route serves both directions: a processor's
    segments to the processors that hold them (the cloud's output; a
    reaction deposited into the holder's cells) and the holders' answers
    back (the flow sampled there).

    Both calls are collective; in a serial run nothing is sent.

SourceFiles
    SegmentRoutes.C

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_SegmentRoutes_H
#define fiberFoam_SegmentRoutes_H

#include "DynamicList.H"
#include "scalarList.H"
#include "labelList.H"

namespace Foam
{
namespace fiberFoam
{

class SegmentRoutes
{
    // Private data

        //- Per processor: the caller's items addressed to it, in order
        List<DynamicList<label>> to_;

        //- Per processor: how many items arrived from it in the last send
        labelList arrived_;


public:

    // Constructors

        SegmentRoutes();


    // Member Functions

        //- A new route: empty lists, one per processor, for the caller to
        //  fill with the items addressed to each
        List<DynamicList<label>>& clear();

        //- The items addressed to processor q
        const DynamicList<label>& to(const label q) const { return to_[q]; }

        //- Send width values per item, pack(q, i, out) appending those of
        //  item i for processor q.
        //  Returns per processor the payloads that arrived from it, width
        //  values per item in its route's order. Collective
        template<class Pack>
        List<scalarList> send(const label width, const Pack& pack);

        //- Answer the items of the last send: replies[q] holds width values
        //  per item that arrived from q, in arrival order. Returns per
        //  processor q the answers to the items addressed to q, width
        //  values per item in the route's order. Collective
        List<scalarList> reply
        (
            const List<DynamicList<scalar>>& replies,
            const label width
        ) const;
};


} // End namespace fiberFoam
} // End namespace Foam

#include "SegmentRoutesTemplates.C"

#endif

// ************************************************************************* //
