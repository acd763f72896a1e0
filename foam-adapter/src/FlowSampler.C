/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "FlowSampler.H"
#include "fvcGrad.H"
#include "interpolationCellPoint.H"
#include "ops.H"

// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * * //

Foam::fiberFoam::FlowSampler::FlowSampler
(
    const fvMesh& mesh,
    const word& UName
)
:
    mesh_(mesh),
    UName_(UName),
    cellHint_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fiberFoam::FlowSampler::checkFields() const
{
    if (!mesh_.foundObject<volVectorField>(UName_))
    {
        FatalErrorInFunction
            << "fiberCloud: no velocity field '" << UName_ << "' (a "
            << volVectorField::typeName << ") in the mesh database." << nl
            << "    Set the entry 'U' of the function object to the name of the"
            << " solver's velocity field. Fields available: "
            << mesh_.names<volVectorField>() << nl
            << exit(FatalError);
    }
}


Foam::label Foam::fiberFoam::FlowSampler::locateOne
(
    const point& p,
    const label hint
) const
{
    if (hint >= 0 && hint < mesh_.nCells())
    {
        if (mesh_.pointInCell(p, hint))
        {
            return hint;
        }
        for (const label nbr : mesh_.cellCells()[hint])
        {
            if (mesh_.pointInCell(p, nbr))
            {
                return nbr;
            }
        }
    }
    return mesh_.findCell(p);
}


void Foam::fiberFoam::FlowSampler::locate
(
    const UList<point>& points,
    const labelUList& slots,
    labelList& cells
)
{
    cells.setSize(points.size());
    forAll(points, i)
    {
        const label slot = slots[i];
        if (slot >= cellHint_.size())
        {
            cellHint_.setSize(slot + 1, -1);
        }
        cells[i] = locateOne(points[i], cellHint_[slot]);
        cellHint_[slot] = cells[i];
    }
}


void Foam::fiberFoam::FlowSampler::sample
(
    const UList<point>& points,
    const labelUList& slots,
    List<vector>& U,
    List<tensor>& gradU,
    labelList& found
)
{
    const label n = points.size();
    U.clear();
    gradU.clear();
    found.clear();
    if (n == 0)
    {
        // The same on every processor (all hold the same fibres): nothing
        // to interpolate, no mesh-wide work
        return;
    }

    labelList cells;
    locate(points, slots, cells);

    U.setSize(n);
    U = Zero;
    gradU.setSize(n);
    gradU = Zero;
    found.setSize(n);
    found = 0;

    const volVectorField& Uf = mesh_.lookupObject<volVectorField>(UName_);

    // grad(U): an up-to-date registered field, else computed for this step
    const word gradName("grad(" + UName_ + ')');
    const volTensorField* gradPtr = mesh_.findObject<volTensorField>(gradName);
    tmp<volTensorField> tgrad;
    if (gradPtr && gradPtr->timeIndex() == mesh_.time().timeIndex())
    {
        tgrad = tmp<volTensorField>(*gradPtr);
    }
    else
    {
        tgrad = fvc::grad(Uf);
    }

    // Constructed on every processor: the point interpolation communicates
    interpolationCellPoint<vector> interpU(Uf);
    interpolationCellPoint<tensor> interpGradU(tgrad());

    forAll(points, i)
    {
        const label celli = cells[i];
        if (celli >= 0)
        {
            U[i] = interpU.interpolate(points[i], celli);
            gradU[i] = interpGradU.interpolate(points[i], celli);
            found[i] = 1;
        }
    }

    if (Pstream::parRun())
    {
        Pstream::listCombineGather(U, plusEqOp<vector>());
        Pstream::listCombineScatter(U);
        Pstream::listCombineGather(gradU, plusEqOp<tensor>());
        Pstream::listCombineScatter(gradU);
        Pstream::listCombineGather(found, plusEqOp<label>());
        Pstream::listCombineScatter(found);

        forAll(found, i)
        {
            if (found[i] > 1)
            {
                U[i] /= scalar(found[i]);
                gradU[i] /= scalar(found[i]);
            }
        }
    }
}


// ************************************************************************* //
