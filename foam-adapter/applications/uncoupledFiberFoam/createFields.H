// The fiberCloud function objects of system/controlDict's functions (their
// names, checked once they have started: checkFiberClouds.H) and the velocity
// field each samples (its entry U, default U)
DynamicList<word> fiberCloudNames;
wordHashSet velocityNames;
{
    const dictionary* functionsPtr =
        runTime.controlDict().findDict("functions", keyType::LITERAL);
    if (functionsPtr)
    {
        for (const entry& e : *functionsPtr)
        {
            if
            (
                !e.isDict()
             || e.dict().getOrDefault<word>("type", word::null) != "fiberCloud"
             || !e.dict().getOrDefault<bool>("enabled", true)
            )
            {
                continue;
            }
            const dictionary& dict = e.dict();
            const word region =
                dict.getOrDefault<word>("region", polyMesh::defaultRegion);
            if (region != polyMesh::defaultRegion)
            {
                FatalIOErrorInFunction(dict)
                    << "The fiberCloud function object " << e.keyword()
                    << " samples region " << region << ", but "
                    << fiberFoam::uncoupledRunApplication << " reads the"
                    << " velocity of the default region only." << nl
                    << exit(FatalIOError);
            }
            fiberCloudNames.append(e.keyword());
            velocityNames.insert(dict.getOrDefault<word>("U", "U"));
        }
    }
}
if (fiberCloudNames.empty())
{
    FatalErrorInFunction
        << "No fiberCloud function object (type fiberCloud; not enabled"
        << " false;) in the functions of " << runTime.controlDict().name()
        << ": " << fiberFoam::uncoupledRunApplication << " advances only"
        << " fibres, there is nothing to do." << nl
        << "    Add one (foam-adapter/README.md, Use), e.g. with"
        << " #include \"fiberCloud\" in functions." << nl
        << exit(FatalError);
}

// The velocity fields, read once from the start time and never changed:
// written, as read, into every time folder the run writes
PtrList<volVectorField> velocities(velocityNames.size());
{
    label i = 0;
    for (const word& name : velocityNames.sortedToc())
    {
        Info<< "Reading field " << name << " (frozen: never solved)\n" << endl;
        velocities.set
        (
            i++,
            new volVectorField
            (
                IOobject
                (
                    name,
                    runTime.timeName(),
                    mesh,
                    IOobject::MUST_READ,
                    IOobject::AUTO_WRITE
                ),
                mesh
            )
        );
    }
}

// The mark the fiberCloud function objects look for (UncoupledRun.H): the
// flow is frozen by construction and the run's time is physical time
IOdictionary uncoupledRun
(
    IOobject
    (
        fiberFoam::uncoupledRunName,
        runTime.constant(),
        mesh,
        IOobject::NO_READ,
        IOobject::NO_WRITE
    )
);
uncoupledRun.add("application", word(fiberFoam::uncoupledRunApplication));
