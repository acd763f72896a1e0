/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::fiberCloud

Group
    grpLagrangianFunctionObjects

Description
    Flexible fibres carried by the flow (one-way coupling): each fibre is a
    chain of rigid segments joined elastically (bending and twisting), moved by
    the hydrodynamic force and torque of the flow at its segment centres.

    Each time step the velocity U and its gradient grad(U) are interpolated
    (cellPoint) at the segment centres and the fibres are advanced by the
    solver's time step (or by fiberDeltaT, required with a steadyState ddt
    scheme, e.g. simpleFoam: the physical time per iteration), with as many
    sub-steps as the fibres' stiffness requires.

    Output
    - postProcessing/<name>/<startTime>/fiber<i>.dat: per fibre: Time, fibre
      time, end-to-end vector, length error, largest bend and twist angle,
      sub-steps, centre_x/y/z (centre of mass), maxTension (the axial force
      of largest magnitude at a joint, N, signed), maxBendingMoment (N m),
      elastoviscousNumber (8 pi mu gamma L^4/(E I c) at the largest strain
      rate along the fibre), S_xx S_xy S_xz S_yy S_yz S_zz (the fibre's
      stresslet, N m: the symmetric first moment of the fluid's forces on
      it about its centre in its last sub-step, docs/fibre-stress.md;
      positive S_xy in the shear (y, 0, 0) is extra viscosity); with more than maxFiberFiles fibres one file fibers.dat
      with a fibre column; a row per fibre at each of the solver's write
      times, or every seriesInterval time steps (buffered, flushed at the
      write times and at least once a second of wall-clock time).
      escaped.dat: fibres that left the mesh (time, fibre, name, the
      patch it left through, segment, position).
      injected.dat: fibres injected (time, fibre, injector, the point
      drawn, direction, length, Young's modulus).
    - <time>/lagrangian/<cloudName>/ in every time folder the solver writes
      (the start time only with writeAtStart yes): the segment centres as a lagrangian cloud
      (ParaView's OpenFOAM reader: region lagrangian/<cloudName>; foamToVTK;
      reconstructPar) with fields fiberId, segmentIndex, diameter, length,
      bendAngle, twistAngle, tension (N, at the segment centre: the mean of
      its two ends' axial forces; negative is compression), bendingMoment
      (N m, likewise), velocity, angularVelocity, unwrappedCentre and
      orientation (the segment frame: its columns are the segment's x, y, z
      axes). With cyclic patches the particles sit at the segment centres'
      periodic images, inside the mesh and in their cells; unwrappedCentre is
      the centre as the fibre carries it (whole, any number of periods away;
      without cyclic patches the same as the position).
    - VTK/<cloudName>/<cloudName>_<i>.vtp and <cloudName>.vtp.series: the
      fibres as lines, one file per written time (open the .series file);
      whole: unwrapped across cyclic patches.
    - with fields (...): Eulerian fields in every time folder the cloud
      goes to, for colouring the mesh in ParaView: fiberNumberDensity
      (fibres per m3, integrating to the fibre count), fiberVolumeFraction,
      fiberOrientation (the segment-length weighted orientation tensor a2,
      a volSymmTensorField) and fiberVelocity (the segment-length weighted
      mean velocity) and fiberStress (stress: the particle stress, N/m2,
      the segments' shares of their fibres' stresslets per cell volume, so
      that its integral over the mesh is the sum of the stresslets); each
      segment counts in the cell of its centre.
    - with fieldAverage { ... }: their time averages, as OpenFOAM's
      fieldAverage takes them (arithmetic means over time, each step
      weighted by its time step), accumulated at every fibre step that ends
      at or after timeStart and written with the cloud as
      fiberNumberDensityMean, fiberVolumeFractionMean, fiberStressMean (time
      means of the fields), fiberOrientationMean and fiberVelocityMean (weighted by the
      fibre in the cell: sum over the steps of dt times the segment length
      times a2 or the velocity, over the sum of dt times the segment
      length, so that the steps a cell holds no fibre do not draw them to
      zero; trace 1 wherever a segment has been; zero where none has) and,
      with those two, fiberLengthDensityMean (the time mean of the segment
      length per volume, 1/m2: their weight). A restart that restores the
      fibres continues the averages of its start time folder (the Mean
      fields and uniform/lagrangian/<cloudName>/fieldAverageProperties:
      fields, steps, averaging time); they start afresh, the log says why,
      with restartOnRestart yes, when the fibres are placed from the
      dictionary, and (a warning) when that folder's averages are of other
      fields, another timeStart, or a Mean field is missing.
    The time series are those of the whole (unwrapped) fibres.

    Restart (restart auto | yes | no): with auto (the default) the fibres
    are restored from the start time folder's cloud, lagrangian/<cloudName>/
    and uniform/lagrangian/<cloudName>/, when a run that had advanced wrote
    it; an initial state (written before a first step, writeAtStart yes, as
    the tutorials do into 0/) is ignored and the fibres are placed from the
    dictionary, so that a copied case starts from its own dictionary. The
    restore is refused, naming the difference and the fix, when the
    dictionary disagrees with the run that wrote the cloud (its fibre count,
    a fibre's segments or length; under auto also a centre moved by more
    than a segment or another direction). restart yes restores whatever the
    folder holds (a moved fibre continues from the cloud, and the log says
    what the restore overrode); restart no places the fibres from the
    dictionary whatever the folder holds (the documented way to start
    afresh; removing both folders does the same). The segment centres come
    from unwrappedCentre (a cloud without it is read from its positions,
    unless the mesh has cyclic patches), so that a fibre across a cyclic
    patch comes back whole. A cloud folder whose fields are missing,
    truncated, or inconsistent (another number of particles per field) stops
    the solver with a FatalIOError naming the field. The start time folder
    itself is not written into unless writeAtStart yes asks for it.

    Parallel: each processor owns and steps the fibres whose middle segment
    lies in its cells; the segments of its fibres that lie on another
    processor are sampled there, and a fibre is handed to the processor its
    middle segment moves into. Each processor writes the segments in its own
    cells (reconstructPar joins them); the master writes the time series and
    the VTK polylines. A decomposed or a reconstructed case can be restarted.

    Periodic boundaries: fibres cross translational cyclic patches
    (cyclicPolyPatch) and stay whole. The fibres keep unwrapped positions;
    each segment centre is sampled at its periodic image in the mesh, the
    centre less whole translations of the cyclic pairs (separation(); up to
    three independent translations; the log names them). The flow there is
    the flow at the centre, the mesh being periodic. Not supported:
    rotational cyclic patches (a FatalIOError naming the patch); cyclicAMI and
    cyclicACMI patches are not mapped through (a warning; a fibre reaching
    one leaves the mesh).

    Sampling: each segment centre is located once per step (its cell and the
    tetrahedron of the cell holding it, searched from its previous one) and
    U and grad(U) are interpolated from that one location. grad(U) and the
    point interpolations are built again only when U has changed; with
    flow frozen they are built once, from a copy of the start time's U
    (taken before the solver's first step). At the end of the run the log gives
    the cost per segment-step (location, interpolation, building, core,
    output of the time series and of the cloud, bookkeeping).

    Frozen-flow tracker: under uncoupledFiberFoam
    (applications/uncoupledFiberFoam), which reads U once from the start
    time and never solves it, the same dictionary gives the same output as
    under pisoFoam with flow frozen. The flow is frozen by construction
    (flow frozen whatever the dictionary says) and the run's time is the
    fibres' physical time even where the ddt scheme is steadyState (a case
    copied from simpleFoam): deltaT is the fibre time step, and fiberDeltaT
    must be absent or equal to it. Both freeze the start time's U, so that
    the fibres are the same to the last bit.

Usage
    Example of function object specification (in system/controlDict):
    \verbatim
    fibers
    {
        type            fiberCloud;
        libs            (fiberFoam);

        rhoInf          1000;       // fluid density; nu from transportProperties

        fiberProperties             // shared by all fibres, each may override
        {
            segments        10;
            length          2e-3;
            diameter        1e-4;
            density         1380;
            youngsModulus   2e9;
        }

        fibers
        {
            fiber1
            {
                centre      (0.005 0.005 0.005);
                direction   (1 0 0);
            }
        }

        generate                    // optional: more fibres
        {
            number          20;
            seed            1;
            positions       random; // or a list of 'number' points
            directions      random; // or a list of vectors; or: direction (1 0 0);
        }

        fields          (numberDensity orientation);
        fieldAverage                // optional: time averages (<field>Mean)
        {
            timeStart       0.5;    // from the step ending at t = 0.5 s
        }

        inertialDrag    auto;
        bending         implicit;   // or explicit: the paper's scheme
        outOfMeshPolicy remove;
        flow            live;       // or frozen: a converged flow, copied once
        coupling        oneWay;     // or twoWay: with the fvOption fiberForceSource
                                    // in constant/fvOptions (see its header)
        // contacts { model constraint; staticFriction 0.4; kineticFriction 0.3; }
        // selfInteraction corrected; // twoWay: the drag consistent with the
                                    // spreading (uncorrected: the whole fibre's)

        // At each patch: rebound (e, mu), stick or escape; by default walls
        // (and symmetry planes) rebound with e 1, mu 0, other patches let
        // fibres escape, cyclic patches pass them through
        patchInteraction
        {
            "walls.*"   { type rebound; e 0.9; mu 0.1; }
            outlet      { type escape; }
        }
    }
    \endverbatim

    Where the entries comprise:
    \table
        Property      | Description                          | Required | Default
        type          | Type name: fiberCloud                | yes |
        libs          | Library: fiberFoam (or "libfiberFoam.so", or an absolute path) | yes |
        U             | Name of the velocity field           | no  | U
        cloudName     | Name of the cloud (output folders)   | no  | the function object name
        rhoInf        | Fluid density [kg/m3]                | yes |
        nu            | Kinematic viscosity [m2/s]           | no  | nu of constant/transportProperties
        fiberProperties | Geometry and material shared by the fibres | no |
        fibers        | Dictionary of named fibres           | one of fibers, generate, injection |
        generate      | Generator of N fibres                | one of fibers, generate, injection |
        injection     | Dictionary of named injectors (below) | one of fibers, generate, injection |
        hydrodynamics | slenderBody (whole-fibre resistance, independent of segments) or segments (the paper's model) | no | slenderBody
        inertia       | Fibre inertia                        | no  | yes
        inertialDrag  | Drag quadratic in the slip: off, on, auto | no | off
        dragCoefficient | C_D of the inertial drag (on, auto) | no | 1
        autoReynolds  | Segment Reynolds number above which auto turns it on | no | 0.1
        twisting      | Twisting about the fibre axis        | no  | yes
        bending       | Bending scheme: implicit (no bending time-step limit) or explicit (the paper's) | no | implicit
        gravity       | Gravity and buoyancy                 | no  | no
        g             | Gravity [m/s2] (gravity yes)         | with gravity |
        fiberDeltaT   | Fibre time [s] per solver iteration (steadyState ddt only; an error otherwise; under uncoupledFiberFoam absent or equal to deltaT) | steadyState ddt | the solver's deltaT
        automaticSubstepping | Sub-steps from the stability limits | no | yes
        substepSafety | Fraction of the stability limit, (0, 1] | no | 0.5
        maxSubsteps   | Largest number of sub-steps per step | no  | 10000000
        timeIntegration | Each sub-step: Euler (first order) or extrapolated (Richardson: second order, three solves) | no | Euler
        regularisation | Regularisation of the joint solve   | no  | 1e-12
        threads       | Threads of the core (0: all cores)   | no  | 1
        outOfMeshPolicy | remove (warning, record) or fatal  | no  | remove
        dispersion    | Turbulent dispersion from k and epsilon (or omega): none, stochastic (OpenFOAM's StochasticDispersionRAS), gradient (GradientDispersionRAS); one fluctuation per fibre | no | none
        dispersionSeed | Seed of the dispersion's draws (the same fibres serial and decomposed) | no | 1
        patchInteraction | Per patch name or regular expression: type rebound (e restitution 0..1, default 1; mu friction, default 0), stick or escape | no | walls, symmetry: rebound; other patches: escape
        flow          | live: U as the solver updates it; frozen: U copied when the run starts (the start time's, before the solver's first step) and sampled from that copy for the whole run (always frozen under uncoupledFiberFoam) | no | live
        writeVTK      | Write the VTK polylines              | no  | yes
        maxFiberFiles | Most fibres with a file of their own | no  | 100
        seriesInterval | Time steps between rows of the time series; 0: at the solver's write times | no | 0
        fields        | Eulerian fields to write: any of numberDensity volumeFraction orientation velocity | no | ()
        fieldAverage  | Time averages of fields (dictionary, below) | no |
        restart       | auto: restore an advanced run's cloud of the start time; yes: restore it; no: place from the dictionary | no | auto
        writeAtStart  | Write the cloud and fields into the start time folder too | no | no
        coupling      | oneWay: the fluid moves the fibres and never feels them; twoWay: each segment's force on the fluid (minus the drag on it, averaged over the step) is spread with the transpose of the cellPoint sampling into forceField (N/m3) and forceField Coeff (the drag's isotropic coefficient, kg/(m3 s)), written at the write times, for the fvOption fiberForceSource (needed: an error when nothing reads the force; not with flow frozen or under uncoupledFiberFoam) | no | oneWay
        forceField    | The field of the force (twoWay only; one per cloud) | no | fiberForce
        selfInteraction | twoWay only: corrected: each segment's drag is slender-body theory's out to the spreading's radius, 0.652 dx across and 0.741 dx along (dx the cube root of the volume of the fibre's middle cell), the mesh flow carrying the fibre's own disturbance beyond it (the core's drag_two_way.rs; slender-body hydrodynamics only); uncorrected: the whole fibre's drag, its self-interaction counted twice | no | corrected
        contacts      | contacts between fibres (docs/contacts.md): model constraint (the default with the dictionary: non-negative forces solved with the step, no overlap; tolerance, in diameters, default 1e-4; maxPasses, default 2000), repulsive (Schmid, Switzer & Klingenberg's explicit repulsion; shearRate, 1/s, required; a fibre time step above its stability limit is refused) or none; staticFriction and kineticFriction (Coulomb, default 0, kinetic at most static). Across cyclic patches along the axes (a periodic box); in a decomposed run each cluster of fibres that may touch is stepped by one processor | no | none
        log           | Write one line per step              | no  | yes
    \endtable

    Entries of a fibre (in fibers/<name>, generate or fiberProperties; a
    fibre's own entry wins over generate's, which wins over fiberProperties'):
    \table
        Property      | Description                          | Required | Default
        centre        | Centre of the fibre [m] (fibers/<name>) | yes |
        direction     | First end to last end (fibers/<name>) | yes |
        segments      | Number of segments                   | yes |
        length        | Length of the whole fibre [m]        | yes |
        diameter      | Diameter [m]                         | yes |
        density       | Density [kg/m3]                      | no  | 1380
        youngsModulus | Young's modulus [Pa]                 | no  | 2e9
        shearModulus  | Shear modulus [Pa]                   | no  | E/(2 (1 + 0.35))
        curvatureRadius | Radius of the unstressed shape [m], 0: straight | no | 0
        initialCurvatureRadius | Radius of the shape the fibre starts in [m], 0: straight | no | the unstressed shape
        bendPlaneNormal | Normal of the plane of that curvature | no | chosen by the core
        constraint    | free, clamped, pinnedStart, pinnedEnd | no  | free
        clampedSegment | Segment held fixed (constraint clamped) | with clamped |
    \endtable

    Entries of generate:
    \table
        Property      | Description                          | Required | Default
        number        | Number of fibres                     | yes |
        seed          | Seed of the random numbers           | no  | 1
        positions     | random, or a list of 'number' centres | no | random
        box           | ((min) (max)) of the random centres  | no  | mesh bounds less length/2
        directions    | random, or a list of 'number' vectors | no | random
        direction     | One direction for all fibres         | no  |
    \endtable

    Entries of fieldAverage (as in OpenFOAM's fieldAverage function object):
    \table
        Property      | Description                          | Required | Default
        fields        | The fields averaged: any of numberDensity volumeFraction orientation velocity | no | those of 'fields'
        timeStart     | Fibre time [s] from which the steps are averaged (the first step ending at or after it, to half a step); the solver's time except under a steady solver | no | the first step of the run
        restartOnRestart | A restart starts the averages afresh | no | no
    \endtable
    (timeStart of the fiberCloud dictionary itself would hold back the
    whole function object, the fibres too, until then.)

    Entries of an injector of injection (injection { <name> { ... } }):
    \table
        Property      | Description                          | Required | Default
        type          | patch (uniform over its area), box or cellZone (uniform in the volume) | yes |
        patch         | The patch (type patch; not coupled, not empty) | type patch |
        box           | ((min) (max)) (type box)             | type box |
        cellZone      | The cell zone (type cellZone)        | type cellZone |
        rate          | Fibres per second of fibre time      | one of rate, number |
        number        | Fibres in all over the duration      | one of rate, number |
        start         | Start, s of fibre time               | no  | 0
        duration      | Duration, s                          | yes |
        direction     | random, flow (along U at the point: a patch face's value, else its cell's) or a vector | no | random
        seed          | Seed of the fibres' random streams   | no  | 1
        fiberProperties | The injected fibres' properties, over the shared fiberProperties | no |
        lengthDistribution | Lengths drawn: { type fixed; value; }, uniform (min max), normal (mean sigma, truncated to (min, max], min 0), list (values, weights) | no | the length
        youngsModulusDistribution | Young's moduli drawn, alike | no | youngsModulus
    \endtable
    By fibre time t an injector has injected floor(rate (t - start))
    (number: floor(number (t - start)/duration)) fibres, within its window:
    the fibres due in a step are drawn at its end and stepped from the next
    one. A patch's fibre starts with its first end a fibre diameter in from
    the drawn point along the face's inward normal, pointing into the mesh.
    A candidate that would not lie wholly inside the mesh is drawn again
    (counted in the log; 1000 times is a FatalIOError). Every processor
    draws every fibre from streams of its own (the seed, the injector, the
    fibre's number): the same fibres on any number of processors and after a
    restart. Injected fibres are numbered after the dictionary's. The log
    gives per injector the fibres injected since the last write time and in
    all, and the budget: placed + injected = in the domain + escaped (per
    patch) + removed.

    The usual function object entries (executeControl, writeControl, ...)
    apply: writeControl controls the time series files; the cloud is written
    at the solver's write times.

Note
    Configuration mistakes stop the run (FatalIOError naming the entry). Every
    dictionary (fiberCloud, fiberProperties, each fibre of fibers, generate,
    fieldAverage, each injector of injection and its distributions)
    knows exactly the entries of the tables above (fiberCloud also those of
    every function object: type, libs, enabled, log, region, timeStart,
    timeEnd, executeControl, executeInterval, writeControl, writeInterval);
    any other entry is a FatalIOError that lists the known ones and suggests
    the nearest. A fibre placed with a segment outside the mesh is a
    FatalIOError naming it; with cyclic patches a segment may be placed
    across one, its periodic image must then be inside (outOfMeshPolicy
    applies to fibres that leave the mesh later: through escape patches
    (inlets, outlets), empty patches, never through a translational cyclic
    patch). At rebound and stick patches a segment is a capsule of the
    fibre's diameter: after each step a fibre whose capsules are inside such
    a patch is moved clear of it as a whole and its velocity reflected
    (rebound), or the touching segment is held where it is from then on
    (stick; kept across restarts). The log counts the contacts per patch at
    the write times and in all, escapes per patch at the end
    (escaped.dat). On a two-dimensional mesh (one cell layer with 'empty'
    patches) the fibres are integrated in three dimensions: a fibre must be
    placed within the layer, and one that leaves it (turning out of the plane)
    has left the mesh and is treated by outOfMeshPolicy. The viscosity passed
    to the fibres is nu*rhoInf (incompressible solvers). Each segment needs an
    aspect ratio length/(segments*diameter) of at least 2; from 2 to 3 Cox's
    fit is extrapolated and the log carries a warning (hydrodynamics segments).

SourceFiles
    fiberCloudFunctionObject.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_fiberCloud_H
#define functionObjects_fiberCloud_H

#include "fvMeshFunctionObject.H"

#include <memory>

namespace Foam
{

namespace fiberFoam
{
    class FiberCoupling;
}

namespace functionObjects
{

class fiberCloud
:
    public fvMeshFunctionObject
{
    // Private data

        std::unique_ptr<fiberFoam::FiberCoupling> coupling_;


public:

    //- Runtime type information
    TypeName("fiberCloud");


    // Constructors

        fiberCloud
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );

        fiberCloud(const fiberCloud&) = delete;
        void operator=(const fiberCloud&) = delete;


    //- Destructor
    virtual ~fiberCloud();


    // Member Functions

        virtual bool read(const dictionary& dict);
        virtual bool execute();
        virtual bool write();
        virtual bool end();
};


} // End namespace functionObjects
} // End namespace Foam

#endif
