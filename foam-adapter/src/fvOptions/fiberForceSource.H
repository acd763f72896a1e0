/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fv::fiberForceSource

Description
    The fibres' force on the fluid in the momentum equation: the fvOption
    of two-way coupling. A fiberCloud function object with coupling twoWay
    deposits the force its segments gave the fluid in its last step into
    the registered field fiberForce (N/m3, coupling/FiberForceDeposit);
    this option adds it to the equation of U of every solver that calls
    fvOptions(U) (pisoFoam, pimpleFoam, simpleFoam):
    - explicit (default): the source fiberForce;
    - semiImplicit yes: fiberForce + K U - fvm::Sp(K, U), K the drag's
      isotropic coefficient per volume (fiberForceCoeff), with U the
      current velocity: the same source at convergence, with the drag's
      dependence on the fluid's velocity taken implicitly (KinematicCloud's
      SU), which keeps heavy loadings and small cells stable.
    The incompressible solvers' momentum equation is kinematic (divided by
    the density): the source is then divided by the cloud's rhoInf. With a
    density (addSup with rho, compressible solvers) it is added as it is.

    Time: a function object runs after the solver's time step, so the
    force deposited at the end of step n (the fibres stepped to t_n in the
    flow of t_n-1... t_n) enters the momentum equation of step n+1: the
    source lags one fluid time step (first order in the coupling).

    Steady solvers (ddt steadyState, simpleFoam): the source is relaxed
    between iterations, S_k = S_k-1 + relaxation (deposit_k - S_k-1)
    (KinematicCloud's relaxSources), relaxation 0.7 by default (1 for
    transient solvers, where a value below 1 lags the source further).

    Errors that name the fix: no fiberCloud with coupling twoWay deposits
    the field (the option would add nothing); entries it does not know.

Usage
    In constant/fvOptions (or system/fvOptions):
    \verbatim
    fibres
    {
        type            fiberForceSource;
        libs            ("libfiberFoam.so");
        fields          (U);
        semiImplicit    no;          // yes: the drag's coefficient implicit
        // field        fiberForce;  // the cloud's forceField
        // relaxation   0.7;         // steady solvers; (0, 1]
    }
    \endverbatim

SourceFiles
    fiberForceSource.C

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_fiberForceSource_H
#define fiberFoam_fiberForceSource_H

#include "fvOption.H"
#include "volFields.H"

namespace Foam
{
namespace fiberFoam
{
    class FiberForceDeposit;
}

namespace fv
{

class fiberForceSource
:
    public option
{
    // Private data

        //- The deposited force field's name
        word field_;

        //- With the drag's coefficient implicit
        bool semiImplicit_;

        //- Relaxation of the source between iterations
        scalar relaxation_;

        //- The relaxed source and coefficient (relaxation < 1), and the
        //  time index they are of
        vectorField force_;
        scalarField coeff_;
        label relaxedIndex_;
        bool relaxedStarted_;


    // Private Member Functions

        //- The deposit; a fatal error naming the fix when there is none
        fiberFoam::FiberForceDeposit& deposit() const;

        //- The source and coefficient this iteration (relaxed), per volume
        void current
        (
            fiberFoam::FiberForceDeposit& d,
            const vectorField*& force,
            const scalarField*& coeff
        );

        //- Add the source (divided by rho: the kinematic form, rho null)
        void add
        (
            fvMatrix<vector>& eqn,
            const label fieldi,
            const volScalarField* rho
        );


public:

    TypeName("fiberForceSource");


    // Constructors

        fiberForceSource
        (
            const word& name,
            const word& modelType,
            const dictionary& dict,
            const fvMesh& mesh
        );


    // Member Functions

        //- The kinematic momentum equation (incompressible solvers)
        virtual void addSup(fvMatrix<vector>& eqn, const label fieldi);

        //- The momentum equation with a density
        virtual void addSup
        (
            const volScalarField& rho,
            fvMatrix<vector>& eqn,
            const label fieldi
        );

        virtual bool read(const dictionary& dict);
};


} // End namespace fv
} // End namespace Foam

#endif

// ************************************************************************* //
