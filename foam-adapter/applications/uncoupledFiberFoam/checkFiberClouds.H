// Every fiberCloud of the dictionary has started: OpenFOAM only warns about a
// function object whose library it cannot load (or whose construction failed
// with an error that is not an IOerror) and runs on without it, which here
// would be a run that does nothing
{
    const functionObjectList& functions = runTime.functionObjects();
    for (const word& name : fiberCloudNames)
    {
        if (functions.findObjectID(name) < 0)
        {
            FatalErrorInFunction
                << "The fiberCloud function object " << name << " did not"
                << " start (see the warning above): its library not loaded"
                << " (libs (fiberFoam); in its dictionary, and"
                << " libfiberFoam.so where the loader finds it: installed by"
                << " tools/build-adapter.sh, or its folder on LD_LIBRARY_PATH),"
                << " or function objects switched off (-noFunctionObjects)."
                << nl << "    " << fiberFoam::uncoupledRunApplication
                << " advances only the fibres: without them it has nothing"
                << " to do." << nl << exit(FatalError);
        }
    }
    Info<< fiberFoam::uncoupledRunApplication << ": "
        << fiberCloudNames.size() << " fiberCloud function object(s) "
        << fiberCloudNames << " in a frozen flow (" << velocityNames.sortedToc()
        << " read once, never solved)" << nl << endl;
}
