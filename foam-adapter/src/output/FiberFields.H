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

    A field not asked for is not computed.

SourceFiles
    FiberFields.C

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_FiberFields_H
#define fiberFoam_FiberFields_H

#include "fvMesh.H"
#include "wordList.H"
#include "fiberfoam.h"
#include "FiberDictionary.H"

#include <vector>

namespace Foam
{
namespace fiberFoam
{

class FiberFields
{
    // Private data

        const fvMesh& mesh_;
        const bool numberDensity_;
        const bool volumeFraction_;
        const bool orientation_;
        const bool velocity_;


public:

    //- The names the entry 'fields' takes
    static const wordList& names();


    // Constructors

        FiberFields(const fvMesh& mesh, const wordList& fields);


    // Member Functions

        //- Any field asked for
        bool any() const
        {
            return numberDensity_ || volumeFraction_ || orientation_ || velocity_;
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
