/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberFoam::CellSearch

Description
    The cell holding a point, by an octree of the cells (their tetrahedral
    decomposition, as polyMesh::findCell), built in a cube around the mesh.
    polyMesh's own cell tree is built in the mesh's bounding box: a
    two-dimensional mesh's is flat, every cell spans its thin direction and
    is copied into both halves of each split across it, so the refinement
    stops early (duplicity) with hundreds of cells a leaf: about 150 us a
    point on OpenFOAM's pitzDaily, against a few us here.

SourceFiles
    CellSearch.C

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_CellSearch_H
#define fiberFoam_CellSearch_H

#include "polyMesh.H"
#include "indexedOctree.H"
#include "treeDataCell.H"
#include "treeBoundBox.H"

#include <memory>

namespace Foam
{
namespace fiberFoam
{

//- A cube around the mesh's points, slightly enlarged (as meshSearch
//  extends its boxes) so that no point lies on its faces: the box of the
//  search trees
treeBoundBox searchCube(const polyMesh& mesh);


class CellSearch
{
    // Private data

        const polyMesh& mesh_;
        std::unique_ptr<indexedOctree<treeDataCell>> tree_;


public:

    // Constructors

        //- The tree is built on the first query
        explicit CellSearch(const polyMesh& mesh);


    // Member Functions

        //- The cell of this processor holding p, or -1
        label findCell(const point& p);
};


} // End namespace fiberFoam
} // End namespace Foam

#endif

// ************************************************************************* //
