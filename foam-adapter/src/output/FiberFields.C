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

//- A cell field of these values (calculated patches, the constraint types
//  on constraint patches), written into the current time folder
template<class Type>
void writeField
(
    const fvMesh& mesh,
    const word& name,
    const dimensionSet& dims,
    const Field<Type>& values
)
{
    GeometricField<Type, fvPatchField, volMesh> f
    (
        fieldIO(mesh, name), mesh, dimensioned<Type>(dims, Zero)
    );
    f.primitiveFieldRef() = values;
    f.correctBoundaryConditions();
    f.write();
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
        writeField(mesh_, "fiberNumberDensity", dimless/dimVolume, scalarField(number/V));
    }
    if (volumeFraction_)
    {
        writeField(mesh_, "fiberVolumeFraction", dimless, scalarField(volume/V));
    }
    if (orientation_)
    {
        symmTensorField a2(nCells, Zero);
        forAll(a2, celli)
        {
            if (length[celli] > 0)
            {
                a2[celli] = pp[celli]/length[celli];
            }
        }
        writeField(mesh_, "fiberOrientation", dimless, a2);
    }
    if (velocity_)
    {
        vectorField u(nCells, Zero);
        forAll(u, celli)
        {
            if (length[celli] > 0)
            {
                u[celli] = lu[celli]/length[celli];
            }
        }
        writeField(mesh_, "fiberVelocity", dimVelocity, u);
    }
}


// ************************************************************************* //
