/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "FiberFields.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * * Functions * * * * * * * * * * * * * * * * //

void Foam::fiberFoam::depositSegments
(
    const FieldSelection& which,
    const label nCells,
    const std::vector<fiberfoam_segment_state>& segments,
    const labelUList& cells,
    const std::vector<FiberSpec>& specs,
    FiberCellSums& sums
)
{
    // Sized for what is asked, each zeroed (the storage kept between calls)
    sums.number.setSize(which.numberDensity ? nCells : 0);
    sums.volume.setSize(which.volumeFraction ? nCells : 0);
    sums.length.setSize(which.lengths() ? nCells : 0);
    sums.pp.setSize(which.orientation ? nCells : 0);
    sums.lu.setSize(which.velocity ? nCells : 0);
    sums.stress.setSize(which.stress ? nCells : 0);
    sums.number = Zero;
    sums.volume = Zero;
    sums.length = Zero;
    sums.pp = Zero;
    sums.lu = Zero;
    sums.stress = Zero;
    forAll(cells, i)
    {
        const label celli = cells[i];
        if (celli < 0 || celli >= nCells)
        {
            continue;
        }
        const fiberfoam_segment_state& s = segments[size_t(i)];
        const scalar l = s.length;
        if (which.numberDensity)
        {
            sums.number[celli] += 1.0/scalar(specs[s.fiber].params.segments);
        }
        if (which.volumeFraction)
        {
            sums.volume[celli] +=
                constant::mathematical::pi/4*s.diameter*s.diameter*l;
        }
        if (which.lengths())
        {
            sums.length[celli] += l;
        }
        if (which.orientation)
        {
            // The segment's axis: the frame's third column (row-major)
            const vector p(s.frame[2], s.frame[5], s.frame[8]);
            sums.pp[celli] += l*sqr(p);
        }
        if (which.velocity)
        {
            sums.lu[celli] +=
                l*vector(s.velocity[0], s.velocity[1], s.velocity[2]);
        }
        if (which.stress)
        {
            // symmTensor order, as the core's: xx xy xz yy yz zz
            const double* S = s.stresslet;
            sums.stress[celli] += symmTensor(S[0], S[1], S[2], S[3], S[4], S[5]);
        }
    }
}


// * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * * //

const Foam::wordList& Foam::fiberFoam::FiberFields::names()
{
    static const wordList all
    ({
        "numberDensity", "volumeFraction", "orientation", "velocity",
        "stress"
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
    which_(fields),
    sums_()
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
    depositSegments(which_, nCells, segments, cells, specs, sums_);

    if (which_.numberDensity)
    {
        writeCellField
        (
            mesh_, "fiberNumberDensity", dimless/dimVolume,
            scalarField(sums_.number/V)
        );
    }
    if (which_.volumeFraction)
    {
        writeCellField
        (
            mesh_, "fiberVolumeFraction", dimless, scalarField(sums_.volume/V)
        );
    }
    if (which_.orientation)
    {
        symmTensorField a2(nCells, Zero);
        forAll(a2, celli)
        {
            if (sums_.length[celli] > 0)
            {
                a2[celli] = sums_.pp[celli]/sums_.length[celli];
            }
        }
        writeCellField(mesh_, "fiberOrientation", dimless, a2);
    }
    if (which_.velocity)
    {
        vectorField u(nCells, Zero);
        forAll(u, celli)
        {
            if (sums_.length[celli] > 0)
            {
                u[celli] = sums_.lu[celli]/sums_.length[celli];
            }
        }
        writeCellField(mesh_, "fiberVelocity", dimVelocity, u);
    }
    if (which_.stress)
    {
        writeCellField
        (
            mesh_, "fiberStress", dimPressure, symmTensorField(sums_.stress/V)
        );
    }
}


// ************************************************************************* //
