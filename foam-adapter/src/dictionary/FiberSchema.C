/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "FiberSchema.H"

// * * * * * * * * * * * * * * * Global Data * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace fiberFoam
{

// The known entries, one list per dictionary: an entry is added here and read
// by FiberDictionary. Entries a dictionary does not know are a FatalIOError (a misspelled
// optional entry would otherwise be ignored and its default used).

//- Entries of every function object (functionObject, timeControl)
const wordList functionObjectEntries
({
    "type", "libs", "enabled", "log", "region", "timeStart", "timeEnd",
    "executeControl", "executeInterval", "writeControl", "writeInterval",
    "outputControl", "outputInterval", "controlMode", "deltaTCoeff",
    "nStepsToStartTimeChange"
});

//- Entries of the fiberCloud dictionary itself
const wordList fiberCloudEntries
({
    "U", "cloudName", "rhoInf", "nu",
    "hydrodynamics", "bending",
    "inertia", "inertialDrag", "dragCoefficient", "autoReynolds", "twisting",
    "gravity", "g",
    "automaticSubstepping", "substepSafety", "maxSubsteps", "timeIntegration",
    "regularisation", "threads",
    "fiberDeltaT", "outOfMeshPolicy", "patchInteraction", "dispersion",
    "dispersionSeed", "writeVTK",
    "maxFiberFiles",
    "flow", "seriesInterval", "fields", "fieldAverage", "restart",
    "writeAtStart", "coupling", "forceField", "selfInteraction", "contacts",
    "fiberProperties", "fibers", "generate", "injection"
});

//- Entries of fiberProperties (each fibre and 'generate' may override them)
const wordList fiberPropertyEntries
({
    "segments", "length", "diameter", "density", "youngsModulus",
    "shearModulus", "curvatureRadius", "initialCurvatureRadius",
    "bendPlaneNormal", "constraint", "clampedSegment"
});

//- Entries of one fibre of 'fibers', besides fiberPropertyEntries
const wordList fiberPlacementEntries({"centre", "direction"});

//- Entries of 'generate', besides fiberPropertyEntries
const wordList generateEntries
({
    "number", "seed", "positions", "box", "direction", "directions"
});

//- Entries of 'contacts'
const wordList contactsEntries
({
    "model", "staticFriction", "kineticFriction", "tolerance", "maxPasses",
    "shearRate"
});

//- Entries of 'fieldAverage'
const wordList fieldAverageEntries({"fields", "timeStart", "restartOnRestart"});
//- Entries of one injector of 'injection' (its fibre properties in its own
//  fiberProperties, over the shared ones)
const wordList injectorEntries
({
    "type", "patch", "box", "cellZone", "rate", "number", "start", "duration",
    "direction", "seed", "fiberProperties", "lengthDistribution",
    "youngsModulusDistribution"
});

//- Entries of a distribution of each type
const wordList distributionFixedEntries({"type", "value"});
const wordList distributionUniformEntries({"type", "min", "max"});
const wordList distributionNormalEntries({"type", "mean", "sigma", "min", "max"});
const wordList distributionListEntries({"type", "values", "weights"});

} // End namespace fiberFoam
} // End namespace Foam


// ************************************************************************* //
