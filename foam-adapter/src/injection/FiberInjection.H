/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberFoam::FiberInjection

Description
    Fibres injected over time, in the terms of OpenFOAM's injection models:
    the fiberCloud dictionary's 'injection' holds named injectors,

        injection
        {
            inlet
            {
                type        patch;          // patch | box | cellZone
                patch       inlet;          // box ((min) (max)); cellZone <name>
                rate        200;            // fibres/s; or number 100 (in all)
                start       0;              // s of fibre time (default 0)
                duration    0.5;            // s
                direction   flow;           // random (default) | flow | (1 0 0)
                seed        7;              // default 1
                fiberProperties { length 2e-3; }    // over the shared ones
                lengthDistribution { type uniform; min 1e-3; max 2e-3; }
                youngsModulusDistribution { type normal; mean 2e9; sigma 2e8; }
            }
        }

    Counting: an injector has injected floor(rate (t - start)) fibres by
    fibre time t (number: floor(number (t - start)/duration)), t within its
    window, so the count over any window is the rate's to one fibre (the
    fractions carried over between steps, exact at the end). The fibres due
    in a step are drawn after the step, at its end time; they are stepped
    from the next step on. A run started at a time after 'start' (not a
    restart) injects only what is due from then on.

    Positions: InjectionSite (uniform over a patch's area, in a box's or a
    cell zone's volume). A patch's fibre starts just inside: its first end a
    fibre diameter in from the drawn point along the face's inward normal,
    pointing into the mesh (a direction away from the mesh is turned
    round). Directions: random (uniform on the sphere; on a two-dimensional
    mesh on the circle of its plane), a fixed vector, or flow: along U at
    the point (a patch: the face's value; box, cellZone: the value of the
    cell holding the point; the random direction where U is zero).

    Reproducible: each fibre has random streams of its own (InjectionStream:
    the seed, the injector, the fibre's number), the same on every
    processor; every processor draws every fibre, so a run on any number of
    processors injects the same fibres. A candidate that would not lie
    wholly inside the mesh (FiberFit: a segment centre or end in no cell) is
    drawn again from its streams, counted in the log; after 1000 it is a
    FatalIOError naming the injector.

    Fibre indices: the injected fibres follow the dictionary's, in the order
    injected (by step, injector, number), the same on every processor and
    continued across restarts. postProcessing/<name>/<time>/injected.dat
    records each (time, fibre, injector, the point drawn, direction,
    length, Young's modulus).

    Restarts: the counts (injected, skipped, drawn again) and the budget go
    into the restart properties, the parameters of the injected fibres
    still in the mesh into uniform/lagrangian/<cloud>/injectedFibers; a
    restarted run continues the numbering and injects the fibres an
    uninterrupted run would.

    The budget: placed (the dictionary's fibres) + injected = in the domain
    + escaped (per patch, escaped.dat) + removed (left the mesh through no
    patch), in the log at each write time and at the end of the run, over
    the whole history of a restarted run.

SourceFiles
    FiberInjection.C
    FiberInjectionRestart.C

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_FiberInjection_H
#define fiberFoam_FiberInjection_H

#include "fvMesh.H"
#include "volFields.H"
#include "writeFile.H"
#include "OFstream.H"
#include "fiberfoam.h"
#include "FiberDictionary.H"
#include "InjectionSite.H"
#include "SizeDistribution.H"
#include "CellSearch.H"

#include <map>
#include <memory>
#include <utility>
#include <vector>

namespace Foam
{
namespace fiberFoam
{

class FiberOwnership;
class PeriodicImages;

class FiberInjection
{
public:

    enum class DirectionKind { random, flow, fixed };

private:

    //- One injector of the dictionary and its counts
    struct Injector
    {
        word name;
        label index;
        std::unique_ptr<InjectionSite> site;
        bool byRate;
        scalar rate;
        label number;
        scalar start;
        scalar duration;
        DirectionKind direction;
        vector fixedDirection;
        uint64_t seed;
        fiberfoam_fiber_params base;
        SizeDistribution length;
        SizeDistribution youngsModulus;

        //- Fibres injected (the next one's number), those due before the
        //  run started (never injected), candidates drawn again (did not
        //  fit), points drawn outside the cell zone; over the history
        label injected = 0;
        label skipped = 0;
        label redrawn = 0;
        label rejected = 0;
        //- Injected since the last write time
        label sinceWrite = 0;
        label redrawnSinceWrite = 0;

        //- Fibres due by fibre time t (floor of the expected count)
        label dueBy(const scalar t) const;
    };

    //- writeFile with its file creation made available
    class InjectedFile
    :
        public functionObjects::writeFile
    {
    public:
        InjectedFile(const objectRegistry& obr, const word& prefix);
        using functionObjects::writeFile::createFile;
    };


    // Private data

        const fvMesh& mesh_;
        const word name_;
        FiberDictionary& config_;
        //- The 'injection' dictionary (FatalIOErrors name it)
        const dictionary dict_;
        std::vector<std::unique_ptr<Injector>> injectors_;
        bool twoDimensional_;
        //- The cells of this processor, searched for candidates' points
        CellSearch cells_;

        // The budget over the whole history of the run
            std::map<word, label> escaped_;
            label removed_;
            //- The injected fibres that left the mesh (for the restart
            //  record of those still in it)
            std::vector<bool> injectedGone_;

        //- Per injected fibre (its index less the dictionary's fibres):
        //  its injector's index and its number there
        std::vector<std::pair<label, label>> origin_;

        InjectedFile files_;
        autoPtr<OFstream> injectedFile_;


    // Private Member Functions

        void readInjector(const word& name, const dictionary& d, const dictionary& props);

        //- Draw the fibres numbered first .. first+count-1 of injector i;
        //  appended to params in that order. Collective
        void draw
        (
            Injector& inj,
            const label count,
            const PeriodicImages& images,
            const volVectorField& U,
            std::vector<fiberfoam_fiber_params>& params,
            List<point>& drawnPoints
        );

        void recordInjected
        (
            const label fiber,
            const Injector& inj,
            const point& p,
            const fiberfoam_fiber_params& params
        );

        //- The name of injector i's k-th fibre
        static word fiberName(const word& injector, const label k);

        label injectedInAll() const;


public:

    //- Whether the fiberCloud dictionary injects
    static bool configured(const dictionary& dict);

    // Constructors

        //- Read and check the injectors (FatalIOError naming the entry)
        FiberInjection
        (
            const fvMesh& mesh,
            const word& name,
            const dictionary& dict,
            FiberDictionary& config
        );

        ~FiberInjection();


    // Member Functions

        //- The most fibres the run can hold in all (the dictionary's and
        //  every injector's whole count): the time series choose one file
        //  per fibre or one for all once, from it
        label maxFibers() const;

        //- A run that starts afresh at fibre time t0: what is due before it
        //  is skipped
        void start(const scalar t0);

        //- A restart: the counts and the budget from the restart properties
        //  of the start time, and the injected fibres' specifications
        //  appended to the fibres (those that had left the mesh as
        //  placeholders). Collective
        void restore(const word& cloudName);

        //- Inject the fibres due by fibre time t (after the step that ended
        //  there): drawn, appended to the fibres and placed on their
        //  owners; the count. Collective
        label inject
        (
            const scalar t,
            FiberOwnership& ownership,
            const PeriodicImages& images,
            const volVectorField& U
        );

        //- Stop when a restart would drop injected fibres: the start time's
        //  restart properties record injection but the dictionary has no
        //  'injection'. Collective
        static void refuseUnconfiguredRestore
        (
            const fvMesh& mesh,
            const word& cloudName,
            const dictionary& dict
        );

        //- A fibre removed: left the mesh through patch (word::null: none)
        void noteRemoval(const label fiber, const word& patch);

        //- The counts and the budget into the restart properties
        void addState(dictionary& props) const;

        //- The injected fibres still in the mesh into
        //  uniform/lagrangian/<cloudName>/injectedFibers of the current time
        void writeRecord(const word& cloudName) const;

        //- At a write time: per injector the fibres injected since the
        //  last and in all; the budget (activeFibres: in the domain, over
        //  all processors)
        void logWriteTime(const label activeFibres);

        //- The budget, and whether it closes
        void logBudget(const label activeFibres, const bool atEnd) const;
};


} // End namespace fiberFoam
} // End namespace Foam

#endif

// ************************************************************************* //
