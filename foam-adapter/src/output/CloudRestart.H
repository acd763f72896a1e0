/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    A cloud written by FiberCloudWriter, read back for a restart: the
    segments' states in <time>/lagrangian/<cloud>/ (every processor's
    folder in a decomposed case) and the fibre time and removed fibres in
    <time>/uniform/lagrangian/<cloud>/fiberCloudProperties.

    A cloud that cannot be read (a field missing, truncated, or holding
    fibres the dictionary does not define) is a FatalIOError naming the
    file.

    With contacts on, what the cloud remembers of them between steps (each
    contact point's forces and whether it slides: the constraint model's
    friction state and warm start) goes beside the properties, in
    contactMemory: contactMemoryValues numbers per contact point (first
    fibre, its segment, second fibre, its segment, point, normal force, the
    friction force's three components, sliding 0 or 1; fibre indices those
    of the dictionary), ASCII at 17 digits, so that it reads back bit for
    bit.

SourceFiles
    CloudRestart.C

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_CloudRestart_H
#define fiberFoam_CloudRestart_H

#include "fvMesh.H"
#include "fiberfoam.h"
#include "FiberDictionary.H"

#include <map>
#include <vector>

namespace Foam
{
namespace fiberFoam
{

//- The fibre state read back from a written cloud
struct RestartState
{
    scalar fiberTime;
    //- The fibres this processor owns from now on (by fibre index): their
    //  segments' states, in segment order. In a decomposed case a fibre's
    //  segments may lie in several processors' folders; they are sent to
    //  the processor holding the segment nearest the fibre's middle.
    std::map<label, std::vector<fiberfoam_segment_state>> fibers;
    //- Per fibre index: true when some processor holds segments of it
    boolList written;
    labelList removed;
    //- Fibres stuck to a wall: fibre index, segment, in turn
    labelList stuck;
    //- The turbulent dispersion's state (TurbulentDispersion::state)
    scalarList dispersion;
};

//- What the restart properties say of the run that wrote a cloud
struct RestartRecord
{
    //- Some processor holds the cloud or its properties
    bool found = false;
    //- Written before the run took a step (its initial state)
    bool initial = false;
    //- Fibres of that run's dictionary (-1: not recorded)
    label fibers = -1;
    //- Per fibre of that run: segments, length, centre (3), direction (3)
    scalarList definitions;
};

//- Numbers per fibre in RestartRecord::definitions
const label fiberRecordValues = 8;

//- Write the record of the dictionary's fibres (fiberRecord, in the
//  properties' folder of the current time)
void writeFiberRecord
(
    const fvMesh& mesh,
    const word& cloudName,
    const std::vector<FiberSpec>& specs
);

//- The record of the run that wrote the cloud of the current time folder;
//  false when there is no cloud. Collective
bool readRestartRecord
(
    const fvMesh& mesh,
    const word& cloudName,
    RestartRecord& record
);

//- The name of the restart properties (fiberCloudProperties)
extern const word restartPropertiesName;

//- Their folder, relative to a time folder: uniform/lagrangian/<cloudName>
fileName restartPropertiesLocal(const word& cloudName);

//- The restart properties of a cloud, relative to a time folder
//  (uniform/lagrangian/<cloudName>/fiberCloudProperties)
fileName restartProperties(const word& cloudName);

//- Writes a restart file in ASCII with 17 digits whatever the case's
//  writeFormat and writePrecision, so that it reads back bit for bit
void writeEveryDigit(const regIOobject& object);

//- Numbers per contact point in the contactMemory file
const label contactMemoryValues = 10;

//- The name of the contact memory's file (contactMemory)
extern const word contactMemoryName;

//- Write the contact memory (fibre indices those of the dictionary) into
//  the restart properties' folder of the current time
//- One remembered contact point as the file's contactMemoryValues numbers
//  (also what a decomposed run sends between processors)
void packRememberedContact
(
    const fiberfoam_remembered_contact& m,
    DynamicList<scalar>& out
);

//- The contact points of such numbers appended to memory (not checked:
//  readContactMemory checks a file's)
void unpackRememberedContacts
(
    const UList<scalar>& values,
    std::vector<fiberfoam_remembered_contact>& memory
);

void writeContactMemory
(
    const fvMesh& mesh,
    const word& cloudName,
    const std::vector<fiberfoam_remembered_contact>& memory
);

//- Read the contact memory of the current time folder into memory (fibre
//  indices as written); false when there is no file. A file that is not a
//  list of contactMemoryValues numbers per contact (indices whole and not
//  negative, point 0 to 2, sliding 0 or 1, forces finite) is a
//  FatalIOError naming it; file is set to its path either way
bool readContactMemory
(
    const fvMesh& mesh,
    const word& cloudName,
    std::vector<fiberfoam_remembered_contact>& memory,
    fileName& file
);

//- Read a cloud of this name in the current time folder; each processor
//  ends with the fibres it owns; false when there is none. Segment centres
//  from unwrappedCentre; a cloud without it is read from its positions,
//  unless periodic (the mesh has cyclic translations): then it is a
//  FatalIOError. Collective
bool readRestart
(
    const fvMesh& mesh,
    const word& cloudName,
    const labelUList& fiberSegments,
    const bool periodic,
    RestartState& state
);


} // End namespace fiberFoam
} // End namespace Foam

#endif

// ************************************************************************* //
