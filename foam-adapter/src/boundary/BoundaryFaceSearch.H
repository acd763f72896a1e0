/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberFoam::BoundaryFaceSearch

Description
    The nearest of a set of boundary faces to a point, by an octree of the
    faces built in a cube around the mesh (searchCube: a two-dimensional
    mesh's flat box would stop the tree's refinement, its faces spanning the
    thin direction). Used for the patch a fibre left through (ExitPatches)
    and the walls a fibre touches (WallContacts).

SourceFiles
    BoundaryFaceSearch.C

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_BoundaryFaceSearch_H
#define fiberFoam_BoundaryFaceSearch_H

#include "polyMesh.H"
#include "indexedOctree.H"
#include "treeDataFace.H"

namespace Foam
{
namespace fiberFoam
{

class BoundaryFaceSearch
{
    // Private data

        const labelList faces_;
        indexedOctree<treeDataFace> tree_;


public:

    // Constructors

        //- The faces (mesh face labels) to search
        BoundaryFaceSearch(const polyMesh& mesh, const labelList& faces);


    // Member Functions

        //- The mesh face nearest p within reach (-1: none), and where
        label nearest(const point& p, const scalar reach, point& where) const;
};


} // End namespace fiberFoam
} // End namespace Foam

#endif

// ************************************************************************* //
