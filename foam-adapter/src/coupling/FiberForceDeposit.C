/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "FiberForceDeposit.H"
#include "CellPointInterpolation.H"
#include "DebugSwitch.H"
#include "zeroGradientFvPatchFields.H"
#include "Time.H"

#include <cmath>

namespace Foam
{
namespace fiberFoam
{
    defineTypeNameAndDebug(FiberForceDeposit, 0);
}
}


// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * * //

Foam::fiberFoam::FiberForceDeposit::FiberForceDeposit
(
    const fvMesh& mesh,
    const word& cloudName,
    const word& field,
    const scalar rhoInf
)
:
    regIOobject
    (
        IOobject
        (
            depositName(field),
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            true
        )
    ),
    mesh_(mesh),
    cloudName_(cloudName),
    rhoInf_(rhoInf),
    force_
    (
        IOobject
        (
            field,
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            true
        ),
        mesh,
        dimensionedVector(dimForce/dimVolume, Zero),
        zeroGradientFvPatchVectorField::typeName
    ),
    coeff_
    (
        IOobject
        (
            field + "Coeff",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            true
        ),
        mesh,
        dimensionedScalar(dimMass/dimVolume/dimTime, Zero),
        zeroGradientFvPatchScalarField::typeName
    ),
    spreading_(mesh),
    deposits_(0),
    reads_(0),
    check_(debugSwitch("FIBERFOAM_CHECK_SPREADING")),
    located_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::fiberFoam::FiberForceDeposit* Foam::fiberFoam::FiberForceDeposit::find
(
    const fvMesh& mesh,
    const word& field
)
{
    return mesh.getObjectPtr<FiberForceDeposit>(depositName(field));
}


void Foam::fiberFoam::FiberForceDeposit::deposit
(
    const UList<point>& points,
    const labelUList& cells,
    const UList<TetLocation>& located,
    const UList<vector>& forces,
    const UList<scalar>& coefficients
)
{
    located_ = located;
    forAll(points, i)
    {
        if (located_[i].tet.cell() < 0)
        {
            spreading_.locate(points[i], cells[i], located_[i]);
        }
    }

    vectorField forceSums(mesh_.nCells(), Zero);
    scalarField coeffSums(mesh_.nCells(), Zero);
    spreading_.spread(located_, forces, forceSums);
    spreading_.spread(located_, coefficients, coeffSums);
    if (check_)
    {
        checkSpreading(forces, forceSums);
    }
    const scalarField& V = mesh_.V();
    force_.primitiveFieldRef() = forceSums/V;
    coeff_.primitiveFieldRef() = coeffSums/V;
    force_.correctBoundaryConditions();
    coeff_.correctBoundaryConditions();
    ++deposits_;
}


void Foam::fiberFoam::FiberForceDeposit::checkRead() const
{
    if (deposits_ < 1 || returnReduce(reads_ > 0, orOp<bool>()))
    {
        return;
    }
    FatalErrorInFunction
        << "fiberCloud " << cloudName_ << ": coupling twoWay, but nothing"
        << " read the force " << force_.name() << " the fibres deposit: the"
        << " flow does not feel the fibres (that is one-way coupling)." << nl
        << "    Add to constant/fvOptions (or system/fvOptions):" << nl << nl
        << "    fibres" << nl
        << "    {" << nl
        << "        type            fiberForceSource;" << nl
        << "        libs            (\"libfiberFoam.so\");" << nl
        << "        fields          (U);" << nl
        << (force_.name() == "fiberForce" ? std::string() : "        field           " + force_.name() + ";\n").c_str()
        << "    }" << nl << nl
        << "    and run a solver that calls fvOptions(U) (pisoFoam, pimpleFoam,"
        << " simpleFoam; icoFoam has no fvOptions), or set coupling oneWay;"
        << exit(FatalError);
}


void Foam::fiberFoam::FiberForceDeposit::writeFields() const
{
    force_.write();
    coeff_.write();
}


void Foam::fiberFoam::FiberForceDeposit::checkSpreading
(
    const UList<vector>& forces,
    const vectorField& sums
) const
{
    // A test field: smooth, not periodic, its boundary values its cells'
    // (the constraint patches keep their types)
    const polyBoundaryMesh& patches = mesh_.boundaryMesh();
    wordList types(patches.size(), zeroGradientFvPatchVectorField::typeName);
    forAll(patches, patchi)
    {
        if (polyPatch::constraintType(patches[patchi].type()))
        {
            types[patchi] = patches[patchi].type();
        }
    }
    volVectorField u
    (
        IOobject
        (
            "fiberSpreadingCheck",
            mesh_.time().timeName(),
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        mesh_,
        dimensionedVector(dimVelocity, Zero),
        types
    );
    const boundBox& bb = mesh_.bounds();
    const vector span = bb.span();
    forAll(u, celli)
    {
        const vector x = cmptDivide(mesh_.C()[celli] - bb.min(), span);
        u[celli] = vector
        (
            std::sin(3.1*x.x() + 1.7*x.y()) + 0.3,
            std::cos(2.3*x.y() - 0.9*x.z()) + x.x()*x.x(),
            std::sin(1.3*x.z() + 2.9*x.x()*x.y()) - 0.7
        );
    }
    u.correctBoundaryConditions();

    const CoupledPointValues coupled(mesh_);
    const CellPointInterpolation<vector> interp(u, coupled);
    scalar lhs = 0;
    scalar scale = 0;
    vector segmentTotal = Zero;
    forAll(forces, i)
    {
        const scalar term =
            forces[i] & interp.interpolate(located_[i].w, located_[i].tet);
        lhs += term;
        scale += mag(term);
        segmentTotal += forces[i];
    }
    scalar rhs = 0;
    vector deposited = Zero;
    forAll(sums, celli)
    {
        rhs += u[celli] & sums[celli];
        deposited += sums[celli];
    }
    reduce(lhs, sumOp<scalar>());
    reduce(rhs, sumOp<scalar>());
    reduce(scale, sumOp<scalar>());
    reduce(segmentTotal, sumOp<vector>());
    reduce(deposited, sumOp<vector>());
    const scalar adjoint = mag(lhs - rhs)/max(scale, VSMALL);
    const scalar total =
        mag(deposited - segmentTotal)/max(mag(segmentTotal), VSMALL);
    Info<< "fiberCloud " << cloudName_ << ": spreading check: <interpolate(u), F> "
        << lhs << " <u, spread(F)> " << rhs << " relative difference "
        << adjoint << "; deposited total " << deposited << " segments' total "
        << segmentTotal << " relative difference " << total << nl;
}


// ************************************************************************* //
