/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberFoam::FiberCloudWriter

Description
    Output of a fibre cloud:
    - postProcessing/<name>/<startTime>/fiber<i>.dat: per fibre the time
      series Time, fibre time, end-to-end vector, length error, largest bend
      angle, largest twist angle, sub-steps, centre of mass, largest
      tension, largest bending moment, elastoviscous number, the stresslet
      S_xx..S_zz, and with contacts on the pairs touching the fibre
      (contacts) and its smallest gap (minGap, m)
      (functionObjects::writeFile
      convention; with more fibres than maxFiberFiles one file fibers.dat
      with a column for the fibre);
    - postProcessing/<name>/<startTime>/escaped.dat: fibres removed
      because they left the mesh (the patch they left through, the segment
      that left and its unwrapped centre);
    - <time>/lagrangian/<cloudName>/: the segments as an OpenFOAM lagrangian
      cloud (positions of a passiveParticleCloud: the segment centres, or
      with cyclic patches their periodic images in the mesh, so that the
      particles lie in their cells) with the per-segment fields fiberId,
      segmentIndex (label), diameter, length, bendAngle, twistAngle,
      tension, bendingMoment
      (scalar), velocity, angularVelocity, unwrappedCentre (vector: the
      segment centre as the fibre carries it, whole across cyclic patches;
      what a restart reads) and orientation (tensor: the segment's frame,
      its columns are the segment's x, y, z axes),
      and <time>/uniform/lagrangian/<cloudName>/fiberCloudProperties (the
      fibre time and the removed fibres) for restarts;
    - <case>/VTK/<cloudName>/<cloudName>_<i>.vtp and <cloudName>.vtp.series:
      the fibres as polylines (written by the core), whole (unwrapped).

    Also reads a cloud written this way back, for restarts.

SourceFiles
    FiberCloudWriter.C

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_FiberCloudWriter_H
#define fiberFoam_FiberCloudWriter_H

#include "fvMesh.H"
#include "writeFile.H"
#include "OFstream.H"
#include "PtrList.H"
#include "DynamicList.H"
#include "fiberfoam.h"
#include "FiberDictionary.H"

#include <chrono>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace Foam
{
namespace fiberFoam
{

class PeriodicImages;
class CoreCloud;
class CoreCloud;

//- One row of the time series
struct SeriesRow
{
    label fiber;
    fiberfoam_fiber_diagnostics diagnostics;
    //- With contacts on: segment pairs touching the fibre, and its smallest
    //  gap, m (+inf: none within a diameter)
    label contacts;
    scalar minGap;
};


class FiberCloudWriter
{
    //- writeFile with its file creation made available
    class SeriesFiles
    :
        public functionObjects::writeFile
    {
    public:
        SeriesFiles
        (
            const objectRegistry& obr,
            const word& prefix,
            const dictionary& dict
        )
        :
            functionObjects::writeFile(obr, prefix, "fibers", true)
        {
            // Options only: the files are created on demand
            read(dict);
        }

        using functionObjects::writeFile::createFile;
    };


    // Private data

        //- Longest wall-clock time rows stay in the buffers, s: a run killed
        //  or ended by the solver's own fatal error (no flush) loses at most
        //  the rows of its last second; one flush a second costs nothing
        //  next to a step, while a flush per row would cost a system call
        //  per fibre file and step
        static constexpr double seriesFlushSeconds = 1.0;

        const fvMesh& mesh_;
        const word cloudName_;
        const bool writeVTK_;
        const label maxFiberFiles_;
        SeriesFiles files_;

        //- Per-fibre files (master only), or one file for all
        PtrList<OFstream> fiberFiles_;
        autoPtr<OFstream> allFile_;
        autoPtr<OFstream> removedFile_;

        //- Fibres removed so far (written for restarts)
        labelList removed_;

        //- Fibres stuck to walls: fibre, segment in turn (written for
        //  restarts)
        labelList stuck_;

        //- The turbulent dispersion's eddies (TurbulentDispersion::state)
        scalarList dispersion_;

        //- When the time series were last flushed
        std::chrono::steady_clock::time_point lastFlush_;

        //- One row of the time series as it is formatted, and the rows of
        //  every processor (kept: a row of every fibre may be due every
        //  step)
        std::string rowText_;
        DynamicList<scalar> seriesValues_;
        DynamicList<SeriesRow> seriesRows_;
        //- The contact columns in the series
        bool contacts_;


    // Private Member Functions

        void writeSeriesHeader(Ostream& os, const bool withFiberColumn) const;

        //- The rows of every fibre (master), in fibre order
        void writeSeriesRows
        (
            const UList<SeriesRow>& rows,
            const label nFibers,
            const std::vector<FiberSpec>& specs,
            const double fiberTime
        );


public:

    // Constructors

        FiberCloudWriter
        (
            const fvMesh& mesh,
            const word& name,
            const word& cloudName,
            const dictionary& dict,
            const bool writeVTK,
            const label maxFiberFiles
        );


    // Member Functions

        //- One row per active fibre in the time series: this processor's
        //  rows (localRows) go to the master, which writes every
        //  processor's, in fibre order (collective); buffered,
        //  flushed at the solver's write times and at least once every
        //  seriesFlushSeconds of wall-clock time
        //- The series carry the contact columns (contacts, minGap): set
        //  before the first row
        void writeContacts(const bool on) { contacts_ = on; }

        void writeSeries
        (
            const UList<SeriesRow>& localRows,
            const label nFibers,
            const std::vector<FiberSpec>& specs,
            const double fiberTime
        );

        //- Flush the time series files: at the solver's write times, and
        //  before a fatal error ends the run, so that no row already
        //  written is lost
        void flushSeries();

        //- Record a fibre removed at the current time, left through patch
        //  (master writes)
        void recordRemoval
        (
            const label fiber,
            const word& fiberName,
            const label segment,
            const point& position,
            const word& patch
        );

        //- Note fibres already removed before a restart
        void setRemoved(const labelList& removed) { removed_ = removed; }

        //- The fibres stuck to walls (fibre, segment in turn), for restarts
        void setStuck(const labelList& stuck) { stuck_ = stuck; }

        //- The turbulent dispersion's state, for restarts
        void setDispersion(const scalarList& state) { dispersion_ = state; }

        //- Write the cloud into the current time folder: the segments in
        //  this processor's cells (cells[i] >= 0; states[i].fiber the fibre
        //  index) as a lagrangian cloud, and the restart properties with
        //  the record of the dictionary's fibres (the first
        //  dictionaryFibers of specs), whether this is the initial state (no
        //  step taken), and the entries of extraProperties (the
        //  injection's state)
        void writeCloud
        (
            const std::vector<fiberfoam_segment_state>& states,
            const labelUList& cells,
            const PeriodicImages& images,
            const double fiberTime,
            const std::vector<FiberSpec>& specs,
            const label dictionaryFibers,
            const bool initial,
            const dictionary& extraProperties = dictionary::null
        );

        //- The VTK polylines of every processor's fibres (states: the
        //  segment states of this processor's fibres, with the fibres'
        //  indices; globalOf: per fibre of the core's cloud its index, -1
        //  for a free place), written whole by the master in the order of
        //  the fibres' indices, each labelled with its index (a serial run
        //  whose core holds them in that order writes the core's own
        //  cloud). Collective
        void writeVTK
        (
            const CoreCloud& cloud,
            const std::vector<fiberfoam_segment_state>& states,
            const std::vector<label>& globalOf,
            const FiberDictionary& config
        );

        //- Whether the fibres go to VTK polylines too
        bool writesVTK() const { return writeVTK_; }
};


} // End namespace fiberFoam
} // End namespace Foam

#endif
