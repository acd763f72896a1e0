/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Segment states between processors: a state as numbers (fibre, segment,
    position, frame, velocity, angular velocity, diameter, length, bend and
    twist angles) and the exchange of one list of numbers per processor.
    Used for fibres handed to another processor, segments written by the
    processor whose cell holds them, and restarts from a decomposed case.

SourceFiles
    SegmentStateTransfer.C

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_SegmentStateTransfer_H
#define fiberFoam_SegmentStateTransfer_H

#include "DynamicList.H"
#include "scalarList.H"
#include "fiberfoam.h"

namespace Foam
{
namespace fiberFoam
{

//- Numbers per packed segment state
const label segmentStateValues = 32;

//- Append a segment state to out as segmentStateValues numbers
void packState(const fiberfoam_segment_state& s, DynamicList<scalar>& out);

//- The segment state packed at v
fiberfoam_segment_state unpackState(const scalar* v);

} // End namespace fiberFoam
} // End namespace Foam

#endif
