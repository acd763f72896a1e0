/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "CellSearch.H"
#include "treeBoundBox.H"
#include "Random.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

Foam::treeBoundBox Foam::fiberFoam::searchCube(const polyMesh& mesh)
{
    Random rndGen(261782);
    treeBoundBox bb(mesh.points());
    bb = bb.extend(rndGen, 1e-4);
    const point mid = bb.midpoint();
    const scalar half = 0.5*cmptMax(bb.span()) + ROOTVSMALL;
    return treeBoundBox(mid - point::uniform(half), mid + point::uniform(half));
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fiberFoam::CellSearch::CellSearch(const polyMesh& mesh)
:
    mesh_(mesh),
    tree_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::fiberFoam::CellSearch::findCell(const point& p)
{
    if (mesh_.nCells() == 0)
    {
        return -1;
    }
    if (!tree_)
    {
        tree_.reset
        (
            new indexedOctree<treeDataCell>
            (
                treeDataCell(true, mesh_, polyMesh::CELL_TETS),
                searchCube(mesh_),
                10,     // maximum levels
                6,      // cells per leaf before it is split
                3.0     // duplicity
            )
        );
    }
    return tree_->findInside(p);
}


// ************************************************************************* //
