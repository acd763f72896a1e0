/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberFoam::FiberForceDeposit

Description
    Two-way coupling's meeting point of a fiberCloud (coupling twoWay) and
    the fvOption fiberForceSource, registered on the mesh as
    <field>Deposit. It holds:
    - <field> (default fiberForce, a volVectorField, N/m3): the force the
      segments gave the fluid in the cloud's last step, per unit volume:
      each segment's impulse (minus the time integral of the drag the
      fluid exerted on it, summed over its sub-steps, plus its share of
      the fibre's drag torques carried as forces: the core's
      step/carried_moments.rs) over the step,
      spread to the cells with the exact transpose of the cellPoint
      interpolation the segments sample U with (CellPointSpreading), over
      the cell volume;
    - <field>Coeff (a volScalarField, kg/(m3 s)): the drag's isotropic
      coefficient (a third of the trace of the time integral of its
      translational resistance, over the step), spread alike: the
      semi-implicit part, as KinematicCloud's UCoeff.
    Both are written with the cloud at the write times. The segments are
    spread where they are after the step (each in its cell on the
    processor holding it), which is where they sample U at the next step.

    The fvOption marks each time it reads the force (markRead); the cloud
    checks at its second deposit that one did (a twoWay cloud whose force
    nothing reads would be one-way without saying so).

    Debugging switch: the environment variable FIBERFOAM_CHECK_SPREADING=1
    makes every deposit check, in the log, the adjointness of the spreading
    and the interpolation on a test field (boundary values equal to their
    cells': CellPointSpreading) and the deposited total against the
    segments'.

SourceFiles
    FiberForceDeposit.C

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_FiberForceDeposit_H
#define fiberFoam_FiberForceDeposit_H

#include "regIOobject.H"
#include "volFields.H"
#include "CellPointSpreading.H"

namespace Foam
{
namespace fiberFoam
{

class FiberForceDeposit
:
    public regIOobject
{
    // Private data

        const fvMesh& mesh_;
        const word cloudName_;
        const scalar rhoInf_;
        volVectorField force_;
        volScalarField coeff_;
        CellPointSpreading spreading_;

        //- Deposits made, and reads of the force by a fiberForceSource
        label deposits_;
        label reads_;

        //- FIBERFOAM_CHECK_SPREADING set
        const bool check_;

        //- The segments' locations of the last deposit
        List<TetLocation> located_;


    // Private Member Functions

        //- The adjointness and the totals, in the log (collective)
        void checkSpreading
        (
            const UList<vector>& forces,
            const vectorField& sums
        ) const;


public:

    TypeName("fiberForceDeposit");


    // Constructors

        //- The fields zero, registered as field and field + "Coeff"
        FiberForceDeposit
        (
            const fvMesh& mesh,
            const word& cloudName,
            const word& field,
            const scalar rhoInf
        );


    // Member Functions

        //- The registry name of the deposit of a force field
        static word depositName(const word& field)
        {
            return field + "Deposit";
        }

        //- The deposit of a force field (nullptr: none)
        static FiberForceDeposit* find(const fvMesh& mesh, const word& field);

        //- The segments here (points in the mesh, their cells on this
        //  processor, and where known their locations in the cells'
        //  tetrahedra, as the sampling found them; a location of cell -1 is
        //  searched in the cell): the force each gave the fluid [N] and its
        //  isotropic drag coefficient [kg/s], both averaged over the step,
        //  spread into the fields (which they replace). Collective
        void deposit
        (
            const UList<point>& points,
            const labelUList& cells,
            const UList<TetLocation>& located,
            const UList<vector>& forces,
            const UList<scalar>& coefficients
        );

        //- A fiberForceSource read the force
        void markRead() { ++reads_; }

        //- Fatal error, naming the fix, when no fiberForceSource read the
        //  force though the solver has solved with it (call before a
        //  deposit; from the second on). Collective
        void checkRead() const;

        const word& cloudName() const { return cloudName_; }
        scalar rhoInf() const { return rhoInf_; }
        const volVectorField& force() const { return force_; }
        const volScalarField& coefficient() const { return coeff_; }

        //- The fields into the current time folder
        void writeFields() const;

        //- Nothing of its own to write
        virtual bool writeData(Ostream&) const { return true; }
};


} // End namespace fiberFoam
} // End namespace Foam

#endif

// ************************************************************************* //
