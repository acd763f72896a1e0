/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberFoam::FiberFields

Description
    Eulerian fields of the fibres at the solver's write times, each asked
    for by name in the entry 'fields', so that ParaView colours the mesh by
    them. A segment counts in the cell that holds its centre (its periodic
    image in the mesh), on the processor that holds the cell:

    - numberDensity -> fiberNumberDensity (volScalarField, 1/m3): fibres per
      volume, each segment of a fibre of N segments counting 1/N, so that
      its integral over the mesh is the number of fibres;
    - volumeFraction -> fiberVolumeFraction (volScalarField): the segments'
      volume (cylinders, pi d^2/4 l) per cell volume;
    - orientation -> fiberOrientation (volSymmTensorField): the
      segment-length weighted mean of p p over the segments in the cell, p
      the segment's axis (the second-order orientation tensor a2; trace 1
      where there are segments, zero elsewhere);
    - velocity -> fiberVelocity (volVectorField, m/s): the segment-length
      weighted mean velocity of the segments in the cell (zero where none).
    - stress -> fiberStress (volSymmTensorField, N/m2): the particle stress,
      the sum of the segments' shares of their fibres' stresslets (the
      segment states' stresslet, docs/fibre-stress.md) per cell volume, so
      that the sum over the cells of fiberStress times the cell volume is
      the sum of the fibres' stresslets (the series' S_xx ... S_zz).

    A field not asked for is not computed. The sums per cell behind them
    (depositSegments) are shared with their time averages
    (FiberFieldAverage).

SourceFiles
    FiberFields.C

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_FiberFields_H
#define fiberFoam_FiberFields_H

#include "fvMesh.H"
#include "volFields.H"
#include "wordList.H"
#include "fiberfoam.h"
#include "FiberDictionary.H"

#include <vector>

namespace Foam
{
namespace fiberFoam
{

//- Which of the fields (FiberFields::names) are asked for
struct FieldSelection
{
    bool numberDensity = false;
    bool volumeFraction = false;
    bool orientation = false;
    bool velocity = false;
    bool stress = false;

    FieldSelection() = default;

    explicit FieldSelection(const wordList& fields)
    :
        numberDensity(fields.found("numberDensity")),
        volumeFraction(fields.found("volumeFraction")),
        orientation(fields.found("orientation")),
        velocity(fields.found("velocity")),
        stress(fields.found("stress"))
    {}

    bool any() const
    {
        return
            numberDensity || volumeFraction || orientation || velocity
         || stress;
    }

    //- The segment lengths per cell are needed (the weighted means)
    bool lengths() const
    {
        return orientation || velocity;
    }
};


//- Sums per cell over the segments in it; a sum not needed is empty
struct FiberCellSums
{
    scalarField number;     //!< fibres: 1/N per segment of a fibre of N
    scalarField volume;     //!< segment volume pi/4 d^2 l [m3]
    scalarField length;     //!< segment length [m]
    symmTensorField pp;     //!< length times p p [m]
    vectorField lu;         //!< length times velocity [m2/s]
    symmTensorField stress; //!< the segments' stresslet shares [N m]
};


//- The sums of the segments (cells[i] the cell of segments[i], a segment
//  with the dictionary index of its fibre) for the fields of which
void depositSegments
(
    const FieldSelection& which,
    const label nCells,
    const std::vector<fiberfoam_segment_state>& segments,
    const labelUList& cells,
    const std::vector<FiberSpec>& specs,
    FiberCellSums& sums
);


//- A cell field of these values (calculated patches, the constraint types
//  on constraint patches), written into the current time folder
template<class Type>
void writeCellField
(
    const fvMesh& mesh,
    const word& name,
    const dimensionSet& dims,
    const Field<Type>& values
)
{
    GeometricField<Type, fvPatchField, volMesh> f
    (
        IOobject
        (
            name,
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        mesh,
        dimensioned<Type>(dims, Zero)
    );
    f.primitiveFieldRef() = values;
    f.correctBoundaryConditions();
    f.write();
}


class FiberFields
{
    // Private data

        const fvMesh& mesh_;
        const FieldSelection which_;

        //- Work storage of the sums, kept
        mutable FiberCellSums sums_;


public:

    //- The names the entry 'fields' takes
    static const wordList& names();


    // Constructors

        FiberFields(const fvMesh& mesh, const wordList& fields);


    // Member Functions

        //- Any field asked for
        bool any() const
        {
            return which_.any();
        }

        //- The fields of the segments in this processor's cells (segments
        //  with the dictionary index of their fibre, cells[i] the cell of
        //  segments[i]) into the current time folder
        void write
        (
            const std::vector<fiberfoam_segment_state>& segments,
            const labelUList& cells,
            const std::vector<FiberSpec>& specs
        ) const;
};


} // End namespace fiberFoam
} // End namespace Foam

#endif

// ************************************************************************* //
