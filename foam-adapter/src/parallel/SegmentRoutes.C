/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "SegmentRoutes.H"
#include "error.H"

// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * * //

Foam::fiberFoam::SegmentRoutes::SegmentRoutes()
:
    to_(),
    arrived_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::List<Foam::DynamicList<Foam::label>>&
Foam::fiberFoam::SegmentRoutes::clear()
{
    to_.setSize(Pstream::nProcs());
    for (DynamicList<label>& l : to_)
    {
        l.clear();
    }
    arrived_ = labelList(Pstream::nProcs(), 0);
    return to_;
}


Foam::List<Foam::scalarList> Foam::fiberFoam::SegmentRoutes::reply
(
    const List<DynamicList<scalar>>& replies,
    const label width
) const
{
    forAll(replies, q)
    {
        if (replies[q].size() != width*arrived_[q])
        {
            FatalErrorInFunction
                << "fiberCloud: " << replies[q].size()/max(width, label(1))
                << " answers to the " << arrived_[q] << " segments that"
                << " processor " << q << " sent" << exit(FatalError);
        }
    }
    return sendToProcessors(replies);
}


// ************************************************************************* //
