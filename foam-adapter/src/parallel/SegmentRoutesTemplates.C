/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "ProcessorLists.H"
#include "Pstream.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Pack>
Foam::List<Foam::scalarList> Foam::fiberFoam::SegmentRoutes::send
(
    const label width,
    const Pack& pack
)
{
    const label nProcs = Pstream::nProcs();
    List<DynamicList<scalar>> outgoing(nProcs);
    for (label q = 0; q < nProcs; ++q)
    {
        DynamicList<scalar>& out = outgoing[q];
        out.reserve(width*to_[q].size());
        for (const label i : to_[q])
        {
            pack(q, i, out);
        }
    }
    List<scalarList> incoming = sendToProcessors(outgoing);
    arrived_.setSize(nProcs);
    forAll(incoming, q)
    {
        arrived_[q] = width > 0 ? incoming[q].size()/width : 0;
    }
    return incoming;
}


// ************************************************************************* //
