/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    A point in a tetrahedron of the mesh's decomposition (a cell centre and
    a face triangle): the tetrahedron, its face triangle (mesh point labels)
    and the point's barycentric coordinates, cell centre first. What the
    sampling's cellPoint interpolation weighs a point's value with, and its
    transpose, the two-way spreading (coupling/CellPointSpreading).

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_TetLocation_H
#define fiberFoam_TetLocation_H

#include "barycentric.H"
#include "tetIndices.H"
#include "triFace.H"

namespace Foam
{
namespace fiberFoam
{

struct TetLocation
{
    //- The tetrahedron (cell -1: not located)
    tetIndices tet;
    triFace tri;
    barycentric w;
};

} // End namespace fiberFoam
} // End namespace Foam

#endif

// ************************************************************************* //
