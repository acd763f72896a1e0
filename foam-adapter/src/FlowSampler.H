/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberFoam::FlowSampler

Description
    Locates points (the segment centres) in the mesh and interpolates U and
    grad(U) there with interpolationCellPoint.

    Cells are searched from each point's previous cell (kept per "slot", one
    slot per segment), then its neighbours, and only then by a mesh-wide
    findCell. grad(U) is computed once per time step (fvc::grad), or taken from
    a registered field grad(<U>) that is up to date for the current time step.

    In parallel every processor interpolates at the points it holds; the
    values are summed over the processors with a count of the processors
    that found each point (a point on a processor boundary may be found
    twice), so every processor ends with the same lists. A count of zero
    marks a point outside the mesh.

SourceFiles
    FlowSampler.C

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_FlowSampler_H
#define fiberFoam_FlowSampler_H

#include "fvMesh.H"
#include "volFields.H"

namespace Foam
{
namespace fiberFoam
{

class FlowSampler
{
    // Private data

        const fvMesh& mesh_;
        const word UName_;

        //- Last cell (on this processor) of each slot, -1 when not here
        labelList cellHint_;


    // Private Member Functions

        label locateOne(const point& p, const label hint) const;


public:

    // Constructors

        FlowSampler(const fvMesh& mesh, const word& UName);


    // Member Functions

        //- Fatal error unless the velocity field exists
        void checkFields() const;

        //- Cells (on this processor, -1 elsewhere) of the points;
        //  updates the hints of the given slots
        void locate
        (
            const UList<point>& points,
            const labelUList& slots,
            labelList& cells
        );

        //- U and grad(U) (OpenFOAM's component order) at the points, the same
        //  on every processor; found[i] = number of processors holding point i
        void sample
        (
            const UList<point>& points,
            const labelUList& slots,
            List<vector>& U,
            List<tensor>& gradU,
            labelList& found
        );
};


} // End namespace fiberFoam
} // End namespace Foam

#endif
