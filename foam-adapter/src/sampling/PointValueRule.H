/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    volPointInterpolation's rule for the value at a mesh point, shared by
    the sampling's coupled point values (sampling/CellPointInterpolation)
    and the two-way spreading, its transpose (coupling/CellPointSpreading):
    a point touched by a boundary face that sets values (neither coupled nor
    empty; at a coupled point, by such a face at any of its copies) takes
    the values of those faces, any other point those of the cells about it,
    each weighted by its inverse distance to the point.

SourceFiles
    PointValueRule.C

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_PointValueRule_H
#define fiberFoam_PointValueRule_H

#include "fvMesh.H"

namespace Foam
{
namespace fiberFoam
{

//- Whether boundary face facei sets point values (neither coupled nor empty)
bool setsPointValues(const fvMesh& mesh, const label facei);

//- For each of points (mesh point labels), whether it takes face values:
//  a face that sets values touches it or, over coupled patches, any copy
boolList pointsFromFaces(const fvMesh& mesh, const labelList& points);

//- The sources of point pointi's value with their inverse-distance weights
//  (not normalised): visit(facei, w) for the faces that set values when
//  fromFaces, else visit(celli, w) for the cells about it
template<class Visit>
void visitPointSources
(
    const fvMesh& mesh,
    const label pointi,
    const bool fromFaces,
    const Visit& visit
)
{
    const point& p = mesh.points()[pointi];
    if (fromFaces)
    {
        const vectorField& Cf = mesh.faceCentres();
        for (const label facei : mesh.pointFaces()[pointi])
        {
            if (setsPointValues(mesh, facei))
            {
                visit(facei, 1.0/mag(p - Cf[facei]));
            }
        }
    }
    else
    {
        const vectorField& C = mesh.cellCentres();
        for (const label celli : mesh.pointCells()[pointi])
        {
            visit(celli, 1.0/mag(p - C[celli]));
        }
    }
}

} // End namespace fiberFoam
} // End namespace Foam

#endif

// ************************************************************************* //
