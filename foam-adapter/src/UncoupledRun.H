/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    How the fiberCloud function object knows that it runs under
    uncoupledFiberFoam, the frozen-flow tracker
    (applications/uncoupledFiberFoam): the application registers an
    IOdictionary of the name uncoupledRunName on the mesh before the
    function objects start. Under it the velocity field is read once and
    never solved (the flow is frozen by construction: the function object
    takes flow frozen whatever its dictionary says) and the run's time is
    the fibres' physical time, whatever the ddt scheme of system/fvSchemes
    says (a case copied from simpleFoam says steadyState).

    Header only: the application does not link libfiberFoam.so, it only
    shares this name with it.

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_UncoupledRun_H
#define fiberFoam_UncoupledRun_H

#include "objectRegistry.H"
#include "IOdictionary.H"

namespace Foam
{
namespace fiberFoam
{

//- The application that registers the marker (for the log)
static const char* const uncoupledRunApplication = "uncoupledFiberFoam";

//- The name of the marker the application registers on the mesh
static const char* const uncoupledRunName = "fiberFoamUncoupledRun";

//- Whether the run is uncoupledFiberFoam's (the marker is on the mesh)
inline bool isUncoupledRun(const objectRegistry& mesh)
{
    return mesh.foundObject<IOdictionary>(uncoupledRunName);
}

} // End namespace fiberFoam
} // End namespace Foam

#endif

// ************************************************************************* //
