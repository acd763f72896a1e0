/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Where candidate fibres and points are in the mesh, decided over every
    processor (collective: every processor calls them with the same
    candidates, and gets the same answers), each point's cell searched by
    CellSearch (cells: this processor's search):

    - whollyInside: whether the fibre the core builds from each candidate's
      parameters (its shape, at its periodic image) has every segment
      centre and both ends of every segment in a cell of some processor;
    - probePoints: per point whether it is in a cell, the velocity there
      (the cell's value, from the lowest processor holding the point) and
      whether that cell is in a cell zone.

SourceFiles
    FiberFit.C

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_FiberFit_H
#define fiberFoam_FiberFit_H

#include "fvMesh.H"
#include "volFields.H"
#include "fiberfoam.h"

#include <functional>
#include <string>
#include <vector>

namespace Foam
{
namespace fiberFoam
{

class PeriodicImages;
class CellSearch;

//- Per candidate: the core's fibre lies wholly inside the mesh. what(i)
//  names candidate i in the core's error (a FatalIOError on dict)
boolList whollyInside
(
    CellSearch& cells,
    const PeriodicImages& images,
    const fiberfoam_cloud_params& cloudParams,
    const std::vector<fiberfoam_fiber_params>& candidates,
    const std::function<std::string(const label)>& what,
    const dictionary& dict
);

//- What probePoints finds at each point
struct PointProbe
{
    boolList found;
    List<vector> U;
    boolList inZone;
};

//- Per point: found, U of its cell (U: nullptr for none), in the zone
//  (inZone(cell) on the processor holding it; nullptr for none)
PointProbe probePoints
(
    CellSearch& cells,
    const PeriodicImages& images,
    const UList<point>& points,
    const volVectorField* U,
    const std::function<bool(const label)>& inZone
);

} // End namespace fiberFoam
} // End namespace Foam

#endif

// ************************************************************************* //
