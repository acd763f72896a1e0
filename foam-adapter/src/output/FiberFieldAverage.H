/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberFoam::FiberFieldAverage

Description
    Time averages of the Eulerian fibre fields (FiberFields), as OpenFOAM's
    fieldAverage takes its arithmetic means (base time): accumulated at
    every fibre step that ends at or after timeStart (to half a step, as a
    function object's timeStart), each step weighted by its time step dt,
    and written at the solver's write times as <field>Mean:

    - fiberNumberDensityMean, fiberVolumeFractionMean, fiberStressMean: the
      time means sum_k dt_k x_k / sum_k dt_k of the instantaneous fields x
      (fiberStressMean: the mean particle stress, N/m2, zero-weighted where
      the cell held no fibre, as a suspension's mean stress is);
    - fiberOrientationMean, fiberVelocityMean: weighted by the amount of
      fibre in the cell, the segment length there at each step:
          a2Mean = sum_k dt_k sum_s l_s p_s p_s / sum_k dt_k sum_s l_s
          uMean  = sum_k dt_k sum_s l_s u_s     / sum_k dt_k sum_s l_s
      (s the segments in the cell at step k), so that the steps the cell
      held no fibre do not draw the means to zero: a2Mean has trace 1 in
      every cell a segment was in; both are zero in cells no segment was
      in;
    - fiberLengthDensityMean (1/m2), written with those two: the time mean
      of the segment length per cell volume, their weight (its time
      integral over the averaging time is the denominator above), so that
      a restart can continue them.

    The running means are updated as fieldAverage does,
    mean = (1 - beta) mean + beta x with beta = dt/T (T the averaging time
    so far); the weighted ones with the step's share of the cell's weight.
    Each processor averages the segments in its own cells (the cells are
    fixed, the segments move between processors): the decomposed means
    reconstruct to the serial ones.

    Restart: the state (fields averaged, steps, averaging time T, timeStart)
    is written at the write times into
    <time>/uniform/lagrangian/<cloud>/fieldAverageProperties beside the
    cloud's restart properties. A run whose fibres are restored from the
    start time's cloud continues the averages of that time folder (the
    Mean fields and T); it starts them afresh, and says why in the log,
    when the fibres are placed from the dictionary, with restartOnRestart
    yes, and (a warning) when the folder's averages are of other fields or
    another timeStart, or a Mean field is missing.

SourceFiles
    FiberFieldAverage.C

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_FiberFieldAverage_H
#define fiberFoam_FiberFieldAverage_H

#include "FiberFields.H"

namespace Foam
{
namespace fiberFoam
{

class FiberFieldAverage
{
    // Private data

        const fvMesh& mesh_;
        const word name_;
        const word cloudName_;
        const FieldAverageSettings settings_;
        const FieldSelection which_;

        //- Steps averaged and their time
        label totalIter_;
        scalar totalTime_;

        //- The running means (empty when not asked for)
        scalarField numberMean_;
        scalarField volumeMean_;
        scalarField lengthMean_;
        symmTensorField orientationMean_;
        vectorField velocityMean_;
        symmTensorField stressMean_;

        //- Work storage of a step's sums
        FiberCellSums sums_;


    // Private Member Functions

        //- The names of the Mean fields written (with the weight)
        wordList meanFieldNames() const;

        //- The means of the start time folder, when they can be continued;
        //  the reason when not (empty: none there)
        bool readState(string& reason);


public:

    //- The name of the averaging state (fieldAverageProperties)
    static const word propertiesName;


    // Constructors

        FiberFieldAverage
        (
            const fvMesh& mesh,
            const word& name,
            const word& cloudName,
            const FieldAverageSettings& settings
        );


    // Member Functions

        //- Continue the averages of the start time folder (restored: the
        //  fibres come from its cloud) or start afresh; logged
        void start(const bool restored);

        //- Whether the step that has just brought the fibres to fibre time
        //  t, of dt, is averaged
        bool due(const scalar t, const scalar dt) const
        {
            return
                !settings_.hasTimeStart || t >= settings_.timeStart - 0.5*dt;
        }

        //- Add a step of dt: the segments in this processor's cells
        //  (segments[i] in cells[i], with its fibre's dictionary index)
        void add
        (
            const std::vector<fiberfoam_segment_state>& segments,
            const labelUList& cells,
            const std::vector<FiberSpec>& specs,
            const scalar dt
        );

        //- The Mean fields and the state into the current time folder (once
        //  a step has been averaged)
        void write() const;

        //- Steps averaged
        label steps() const { return totalIter_; }
};


} // End namespace fiberFoam
} // End namespace Foam

#endif

// ************************************************************************* //
