/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "fiberCloudFunctionObject.H"
#include "FiberCoupling.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(fiberCloud, 0);
    addToRunTimeSelectionTable(functionObject, fiberCloud, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * * //

Foam::functionObjects::fiberCloud::fiberCloud
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    coupling_()
{
    fvMeshFunctionObject::read(dict);
    coupling_.reset(new fiberFoam::FiberCoupling(mesh_, name, dict));
}


Foam::functionObjects::fiberCloud::~fiberCloud()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::fiberCloud::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    if (coupling_)
    {
        coupling_->read(dict);
    }
    return true;
}


bool Foam::functionObjects::fiberCloud::execute()
{
    coupling_->execute(log);
    return true;
}


bool Foam::functionObjects::fiberCloud::write()
{
    coupling_->write();
    return true;
}


bool Foam::functionObjects::fiberCloud::end()
{
    coupling_->end();
    return true;
}


// ************************************************************************* //
