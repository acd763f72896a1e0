/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Application
    uncoupledFiberFoam

Group
    grpLagrangianSolvers

Description
    Frozen-flow tracker: advances only the fibres, in physical time, through
    a velocity field read once from the start time and never solved (the
    fibres' one-way coupling makes the flow independent of them). For fibres
    in a converged flow, a simpleFoam solution for example, which a solver
    with the fiberCloud function object would solve again at every step.
    The precedent is OpenFOAM's icoUncoupledKinematicParcelFoam.

    The fibres are those of the case's fiberCloud function objects
    (system/controlDict's functions, or the file it #includes): the same
    dictionary and the same output as under pisoFoam with flow frozen
    (foam-adapter/src/fiberCloudFunctionObject.H). This application reads
    the velocity field each of them samples (its entry U, default U) and
    runs the time loop; the function objects execute at each time step as
    under any solver. They know that they run here (UncoupledRun.H): the
    flow is frozen by construction (flow frozen whatever the dictionary
    says) and the run's time is the fibres' physical time even where the
    case's ddt scheme is steadyState: deltaT is the fibre time step, and
    fiberDeltaT, a steady solver's entry, must be absent or equal to deltaT.

    Nothing else of the flow is read (no p, phi or turbulence fields; nu
    comes from constant/transportProperties, read by the function object).
    U is written, unchanged, into every time folder the run writes, as
    icoUncoupledKinematicParcelFoam does, so that ParaView colours the mesh
    by it at every time.

    The function object is not linked in but loaded by the case's libs
    entry, as under any solver: a case runs with the same libfiberFoam.so
    under pisoFoam and here, and the executable depends on no path of it.
    (Linked in, a libs entry naming another copy of the library by its path
    would load a second fiberCloud into OpenFOAM's run-time selection
    table.) OpenFOAM only warns about a function object it cannot load and
    runs on without it: this application stops instead when a fiberCloud of
    the dictionary has not started.

Usage
    \b uncoupledFiberFoam [OPTION]

    Options (those of every OpenFOAM solver), for example:
      - \par -case \<dir\>
        Case directory (default: the current directory)
      - \par -parallel
        Decomposed run: decomposePar, then
        mpirun -np N uncoupledFiberFoam -parallel

    From a converged steady case (simpleFoam): the converged U as the start
    time's, the time step and the end of the run in physical time, e.g.
    \verbatim
    mkdir -p 0 && cp <converged time>/U 0/     // the tracker reads only U
    // system/controlDict:
    //     application uncoupledFiberFoam;   // read by tools/check-case
    //     startFrom startTime; startTime 0;
    //     deltaT    1e-3;      // the fibre time step [s]
    //     endTime   2;         // the physical time tracked [s]
    //     writeControl runTime; writeInterval 0.1;
    // and in the fiberCloud function object no fiberDeltaT
    uncoupledFiberFoam
    \endverbatim

\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "UncoupledRun.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Frozen-flow tracker: advances the fibres of the case's fiberCloud"
        " function objects in physical time through the velocity field of"
        " the start time, which is read once and never solved"
    );

    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createFields.H"

    // * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

    Info<< "\nStarting time loop\n" << endl;

    bool started = false;
    while (runTime.loop())
    {
        if (!started)
        {
            // The function objects have just started (Time::run)
            #include "checkFiberClouds.H"
            started = true;
        }

        Info<< "Time = " << runTime.timeName() << nl << endl;

        // The flow is not solved: the function objects advance the fibres
        // (at the next loop(), as after a solver's step)
        runTime.write();

        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}


// ************************************************************************* //
