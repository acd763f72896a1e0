/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The adapter's debugging switches: environment variables that are set,
    and not "0" (FIBERFOAM_MESH_WIDE_SAMPLING, FIBERFOAM_OPENFOAM_POINT_VALUES).

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_DebugSwitch_H
#define fiberFoam_DebugSwitch_H

#include <cstdlib>
#include <cstring>

namespace Foam
{
namespace fiberFoam
{

//- The environment variable name is set, and not "0"
inline bool debugSwitch(const char* name)
{
    const char* value = std::getenv(name);
    return value && *value && std::strcmp(value, "0") != 0;
}

} // End namespace fiberFoam
} // End namespace Foam

#endif

// ************************************************************************* //
