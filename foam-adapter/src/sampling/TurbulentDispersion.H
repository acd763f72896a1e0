/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberFoam::TurbulentDispersion

Description
    Turbulent dispersion of the fibres in a RANS flow: the discrete random
    walk of OpenFOAM's StochasticDispersionRAS (stochastic) or
    GradientDispersionRAS (gradient), from k and epsilon, off by default.

    Per fibre, at its middle segment's cell: an eddy lives
    tTurbLoc = min(k/epsilon, cps k^1.5/(epsilon |U_fibre - U - u'|)),
    cps = 0.16432; while it lives the fibre feels the fluctuation u', drawn
    when the eddy starts: sqrt(2k/3) |g| along a direction uniform on the
    sphere (stochastic) or along -grad(k) (gradient; g signed on a
    two-dimensional mesh), g standard normal. A step longer than the eddy
    feels none (OpenFOAM's rule). On a two-dimensional mesh the component
    across the layer is dropped. Unlike OpenFOAM's parcels, whose first
    eddy starts only after one has elapsed, a fibre draws its first eddy at
    its first step.

    The fluctuation acts on the whole fibre: the same u' is added to the
    flow sampled at every segment. The eddies that carry a fibre (of the
    integral scale, k^1.5/epsilon, larger than the fibre in the flows this
    model is for) move all of it alike; a random velocity drawn per segment
    would differ by sqrt(2k/3) between neighbours a segment apart, a strain
    of about sqrt(2k/3)/l that the connectivity forces would have to resist
    (axial forces of zeta sqrt(2k/3) L) and the bending would not: it would
    crumple and tear the fibre in a way no eddy of that size does.

    The draws are a function of the seed, the fibre and the eddy count
    alone (a counter-based generator), and each fibre's eddy state is kept
    on every processor: a decomposed run draws what the serial run draws,
    and a fibre handed to another processor keeps its eddy. The state goes
    into the restart properties.

    k and epsilon: the fields of the solver's turbulence model (k and
    epsilon, or k and omega with epsilon = 0.09 k omega), else read once
    from the start time folder (a frozen flow, or the tracker).

    \verbatim
    dispersion      stochastic;     // none (default), stochastic, gradient
    dispersionSeed  1;              // default 1
    \endverbatim

SourceFiles
    TurbulentDispersion.C

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_TurbulentDispersion_H
#define fiberFoam_TurbulentDispersion_H

#include "fvMesh.H"
#include "volFields.H"
#include "Enum.H"
#include "PeriodicImages.H"
#include "CellSearch.H"
#include "fiberfoam.h"

#include <memory>
#include <vector>

namespace Foam
{
namespace fiberFoam
{

class TurbulentDispersion
{
public:

    enum class Model { none, stochastic, gradient };

    static const Enum<Model> modelNames;

    //- What one local fibre gives and gets
    struct FiberSample
    {
        //- Global fibre index
        label fiber;
        //- The middle segment's centre (unwrapped) and velocity
        point centre;
        vector velocity;
        //- The flow sampled there
        vector flow;
        //- Its cell here as the sampling located it (-1: not known, the
        //  fibre was just handed here: searched for)
        label cell;
    };


private:

    // Private data

        const fvMesh& mesh_;
        const Model model_;
        const label seed_;
        const PeriodicImages images_;
        CellSearch cells_;

        //- The start time, where k and epsilon are read from when no
        //  turbulence model registers them
        const word startTime_;

        //- k and epsilon read from the start time (when no turbulence
        //  model registers them)
        std::unique_ptr<volScalarField> kRead_;
        std::unique_ptr<volScalarField> epsilonRead_;
        std::unique_ptr<volScalarField> omegaRead_;
        bool checked_;

        //- Per global fibre: the eddy's age and length, fluctuation, and the
        //  eddies drawn (the same on every processor)
        scalarList age_;
        List<vector> uTurb_;
        labelList draws_;


    // Private Member Functions

        //- The named field: the registry's, else read from the start time
        const volScalarField* field
        (
            const word& name,
            std::unique_ptr<volScalarField>& read
        );

        //- Uniform in [0, 1) from (seed, fibre, draw, k)
        scalar uniform(const label fiber, const label draw, const label k) const;

        void resize(const label nFibers);


public:

    // Constructors

        //- From the fiberCloud dictionary (dispersion, dispersionSeed)
        TurbulentDispersion(const fvMesh& mesh, const dictionary& dict);


    // Member Functions

        bool active() const { return model_ != Model::none; }

        //- The fluctuation of each local fibre for a step of dt (fibres:
        //  this processor's), in the order given; nFibers the global count.
        //  Collective
        void update
        (
            const scalar dt,
            const label nFibers,
            const UList<FiberSample>& fibres,
            List<vector>& fluctuation
        );

        //- The state for restarts: per fibre age, u' (3), draws
        scalarList state() const;

        //- Continue from a restart's state
        void restore(const scalarList& state);
};


} // End namespace fiberFoam
} // End namespace Foam

#endif

// ************************************************************************* //
