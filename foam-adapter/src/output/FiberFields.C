/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "FiberFields.H"
#include "volFields.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * Local helpers * * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

IOobject fieldIO(const fvMesh& mesh, const word& name)
{
    return IOobject
    (
        name,
        mesh.time().timeName(),
        mesh,
        IOobject::NO_READ,
        IOobject::NO_WRITE,
        false
    );
}

} // End anonymous namespace


// * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * * //

const Foam::wordList& Foam::fiberFoam::FiberFields::names()
{
    static const wordList all
    ({
        "numberDensity", "volumeFraction", "orientation", "velocity"
    });
    return all;
}


// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * * //

Foam::fiberFoam::FiberFields::FiberFields
(
    const fvMesh& mesh,
    const wordList& fields
)
:
    mesh_(mesh),
    numberDensity_(fields.found("numberDensity")),
    volumeFraction_(fields.found("volumeFraction")),
    orientation_(fields.found("orientation")),
    velocity_(fields.found("velocity"))
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fiberFoam::FiberFields::write
(
    const std::vector<fiberfoam_segment_state>& segments,
    const labelUList& cells,
    const std::vector<FiberSpec>& specs
) const
{
    if (!any())
    {
        return;
    }
    const scalarField& V = mesh_.V();
    const label nCells = mesh_.nCells();

    // Sums per cell: fibres, segment volume, segment length, length times
    // p p and times the velocity
    scalarField number(numberDensity_ ? nCells : 0, Zero);
    scalarField volume(volumeFraction_ ? nCells : 0, Zero);
    scalarField length((orientation_ || velocity_) ? nCells : 0, Zero);
    symmTensorField pp(orientation_ ? nCells : 0, Zero);
    vectorField lu(velocity_ ? nCells : 0, Zero);
    forAll(cells, i)
    {
        const label celli = cells[i];
        if (celli < 0 || celli >= nCells)
        {
            continue;
        }
        const fiberfoam_segment_state& s = segments[size_t(i)];
        const scalar l = s.length;
        if (numberDensity_)
        {
            number[celli] += 1.0/scalar(specs[s.fiber].params.segments);
        }
        if (volumeFraction_)
        {
            volume[celli] +=
                constant::mathematical::pi/4*s.diameter*s.diameter*l;
        }
        if (orientation_ || velocity_)
        {
            length[celli] += l;
        }
        if (orientation_)
        {
            // The segment's axis: the frame's third column (row-major)
            const vector p(s.frame[2], s.frame[5], s.frame[8]);
            pp[celli] += l*sqr(p);
        }
        if (velocity_)
        {
            lu[celli] += l*vector(s.velocity[0], s.velocity[1], s.velocity[2]);
        }
    }

    if (numberDensity_)
    {
        volScalarField f
        (
            fieldIO(mesh_, "fiberNumberDensity"), mesh_,
            dimensionedScalar(dimless/dimVolume, Zero)
        );
        f.primitiveFieldRef() = number/V;
        f.correctBoundaryConditions();
        f.write();
    }
    if (volumeFraction_)
    {
        volScalarField f
        (
            fieldIO(mesh_, "fiberVolumeFraction"), mesh_,
            dimensionedScalar(dimless, Zero)
        );
        f.primitiveFieldRef() = volume/V;
        f.correctBoundaryConditions();
        f.write();
    }
    if (orientation_)
    {
        volSymmTensorField f
        (
            fieldIO(mesh_, "fiberOrientation"), mesh_,
            dimensionedSymmTensor(dimless, Zero)
        );
        symmTensorField& a2 = f.primitiveFieldRef();
        forAll(a2, celli)
        {
            a2[celli] = length[celli] > 0 ? pp[celli]/length[celli] : symmTensor::zero;
        }
        f.correctBoundaryConditions();
        f.write();
    }
    if (velocity_)
    {
        volVectorField f
        (
            fieldIO(mesh_, "fiberVelocity"), mesh_,
            dimensionedVector(dimVelocity, Zero)
        );
        vectorField& u = f.primitiveFieldRef();
        forAll(u, celli)
        {
            u[celli] = length[celli] > 0 ? lu[celli]/length[celli] : vector::zero;
        }
        f.correctBoundaryConditions();
        f.write();
    }
}


// ************************************************************************* //
