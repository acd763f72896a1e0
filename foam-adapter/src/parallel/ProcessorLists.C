/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "ProcessorLists.H"
#include "PstreamBuffers.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::List<Foam::scalarList> Foam::fiberFoam::sendToProcessors
(
    const List<DynamicList<scalar>>& outgoing
)
{
    const label me = Pstream::myProcNo();
    List<scalarList> incoming(Pstream::nProcs());
    if (Pstream::parRun())
    {
        PstreamBuffers bufs(Pstream::commsTypes::nonBlocking);
        forAll(outgoing, q)
        {
            if (q != me && outgoing[q].size())
            {
                UOPstream os(q, bufs);
                os << scalarList(outgoing[q]);
            }
        }
        labelList recvSizes;
        bufs.finishedSends(recvSizes);
        forAll(recvSizes, q)
        {
            if (q != me && recvSizes[q] > 0)
            {
                UIPstream is(q, bufs);
                is >> incoming[q];
            }
        }
    }
    incoming[me] = scalarList(outgoing[me]);
    return incoming;
}



//- Every processor's list on the master (empty elsewhere), in processor
//  order
Foam::scalarList Foam::fiberFoam::onMaster(const DynamicList<scalar>& local)
{
    List<scalarList> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = scalarList(local);
    Pstream::gatherList(all);
    if (!Pstream::master())
    {
        return scalarList();
    }
    label n = 0;
    for (const scalarList& l : all)
    {
        n += l.size();
    }
    scalarList joined(n);
    n = 0;
    for (const scalarList& l : all)
    {
        for (const scalar v : l)
        {
            joined[n++] = v;
        }
    }
    return joined;
}


// ************************************************************************* //
