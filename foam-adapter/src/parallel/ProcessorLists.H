/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Lists of numbers between processors, the two patterns the adapter uses:
    one list from each processor to each other (sendToProcessors), and every
    processor's list joined on the master (onMaster). Collective: every
    processor calls them.

SourceFiles
    ProcessorLists.C

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_ProcessorLists_H
#define fiberFoam_ProcessorLists_H

#include "DynamicList.H"
#include "scalarList.H"

namespace Foam
{
namespace fiberFoam
{

//- Each processor's list of outgoing[q] to processor q. Returns per
//  processor what it sent here, this processor's own list at its own index.
List<scalarList> sendToProcessors(const List<DynamicList<scalar>>& outgoing);

//- Every processor's list on the master (empty elsewhere), in processor
//  order
scalarList onMaster(const DynamicList<scalar>& local);

} // End namespace fiberFoam
} // End namespace Foam

#endif

// ************************************************************************* //
