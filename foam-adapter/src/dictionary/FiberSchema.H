/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The schema of the fiberCloud dictionary: the entries each of its
    dictionaries knows (checkKnownEntries refuses any other). Every entry
    is documented in fiberCloudFunctionObject.H and read by FiberDictionary.

SourceFiles
    FiberSchema.C

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_FiberSchema_H
#define fiberFoam_FiberSchema_H

#include "wordList.H"

namespace Foam
{
namespace fiberFoam
{

//- Entries of every function object (functionObject, timeControl)
extern const wordList functionObjectEntries;

//- Entries of the fiberCloud dictionary itself
extern const wordList fiberCloudEntries;

//- Entries of fiberProperties (each fibre and 'generate' may override them)
extern const wordList fiberPropertyEntries;

//- Entries of one fibre of 'fibers', besides fiberPropertyEntries
extern const wordList fiberPlacementEntries;

//- Entries of 'generate', besides fiberPropertyEntries
extern const wordList generateEntries;

//- Entries of 'fieldAverage'
extern const wordList fieldAverageEntries;
extern const wordList contactsEntries;
//- Entries of one injector of 'injection'
extern const wordList injectorEntries;

//- Entries of a distribution (lengthDistribution, ...) of each type
extern const wordList distributionFixedEntries;
extern const wordList distributionUniformEntries;
extern const wordList distributionNormalEntries;
extern const wordList distributionListEntries;

} // End namespace fiberFoam
} // End namespace Foam

#endif

// ************************************************************************* //
