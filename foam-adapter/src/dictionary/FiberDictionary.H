/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberFoam::FiberDictionary

Description
    Reads and checks the dictionary of the fiberCloud function object (see
    fiberCloudFunctionObject.H for the entries and their defaults) and turns it
    into the parameter structs of the fiberfoam C ABI.

    Every configuration mistake stops the run with a FatalIOError that names the
    entry, the value given and what is allowed. Every entry set to a value other
    than its default is logged once.

SourceFiles
    FiberDictionary.C

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_FiberDictionary_H
#define fiberFoam_FiberDictionary_H

#include "fvMesh.H"
#include "dictionary.H"
#include "fiberfoam.h"

#include <vector>

namespace Foam
{
namespace fiberFoam
{

//- What happens to a fibre with a segment centre outside the mesh
enum class OutOfMeshPolicy
{
    remove,     //!< the fibre is removed, with a warning and a record
    fatal       //!< the run stops, naming fibre, segment and position
};

//- Whether to restore the fibres from the cloud in the start time folder
enum class RestartPolicy
{
    automatic,  //!< auto: when it holds a cloud an advanced run wrote
    always,     //!< yes: from the cloud there (an error when none)
    never       //!< no: from the dictionary, whatever is there
};

//- The time averages of the Eulerian fields (entry fieldAverage)
struct FieldAverageSettings
{
    //- The fields averaged (FiberFields::names); empty: none
    wordList fields;
    //- Given: the steps that end at or after timeStart (fibre time, to
    //  half a step) are averaged; else every step of the run
    bool hasTimeStart = false;
    scalar timeStart = 0;
    //- A restart starts the averages afresh instead of continuing them
    bool restartOnRestart = false;
};


//- One fibre to place: its name (for messages) and its parameters
struct FiberSpec
{
    word name;
    fiberfoam_fiber_params params;
};


class FiberDictionary
{
    // Private data

        word UName_;
        word cloudName_;
        fiberfoam_cloud_params cloudParams_;
        std::vector<FiberSpec> fibers_;
        label dictionaryFibers_;
        OutOfMeshPolicy outOfMeshPolicy_;
        bool flowFrozen_;
        //- Run by uncoupledFiberFoam (UncoupledRun.H): U frozen by
        //  construction, the run's time physical
        bool uncoupled_;
        bool steady_;
        scalar fiberDeltaT_;     // <= 0: use the solver's time step
        bool writeVTK_;
        label maxFiberFiles_;
        label seriesInterval_;   // 0: at the solver's write times
        wordList fields_;        // Eulerian fields written at write times
        FieldAverageSettings fieldAverage_;
        RestartPolicy restart_;
        bool writeAtStart_;      // the cloud into the start time folder too
        bool twoWay_;            // coupling twoWay: the fibres' force on the flow
        bool selfInteractionCorrected_; // twoWay: the drag consistent with the spreading
        word forceField_;        // the field it is deposited into
        fiberfoam_contact_params contacts_;  // off unless 'contacts' is given


    // Private Member Functions

        void readFluid(const fvMesh& mesh, const dictionary& dict);
        void readPhysics(const dictionary& dict);
        void readSubstepping(const dictionary& dict);
        void readTimeStep(const fvMesh& mesh, const dictionary& dict);
        void readFields(const dictionary& dict);
        void readCoupling(const dictionary& dict);
        void readContacts(const dictionary& dict);
        void readFibers(const fvMesh& mesh, const dictionary& dict);
        void readGenerated
        (
            const fvMesh& mesh,
            const dictionary& genDict,
            const dictionary& propsDict
        );


public:

    // Constructors

        //- Read and check the function object's dictionary
        FiberDictionary
        (
            const fvMesh& mesh,
            const dictionary& dict,
            const word& functionObjectName
        );


    // Member Functions

        const word& UName() const { return UName_; }
        const word& cloudName() const { return cloudName_; }
        const fiberfoam_cloud_params& cloudParams() const { return cloudParams_; }
        //- Every fibre of the run by its index: the dictionary's (fibers,
        //  generate) first, then those injected (FiberInjection), which
        //  are appended as they come
        const std::vector<FiberSpec>& fibers() const { return fibers_; }

        //- The fibres of the dictionary (fibers, generate): the first of
        //  fibers()
        label dictionaryFibers() const { return dictionaryFibers_; }

        //- Append a fibre that joins during the run (injected); its index
        label addFiber(const FiberSpec& spec);

        //- A fibre's parameters from its own dictionary, each entry else
        //  from propsDict (the shared fiberProperties)
        fiberfoam_fiber_params readFiberParams
        (
            const dictionary& fiberDict,
            const dictionary& propsDict
        ) const;
        OutOfMeshPolicy outOfMeshPolicy() const { return outOfMeshPolicy_; }

        //- flow frozen: U is copied once and never sampled anew (always
        //  under uncoupledFiberFoam)
        bool flowFrozen() const { return flowFrozen_; }

        //- Run by uncoupledFiberFoam, the frozen-flow tracker
        bool uncoupled() const { return uncoupled_; }

        //- The solver's ddt scheme is steadyState (never under
        //  uncoupledFiberFoam: its time is physical time)
        bool steady() const { return steady_; }

        //- Physical time the fibres advance per solver time step
        //  (the solver's deltaT unless fiberDeltaT is given)
        scalar fiberDeltaT(const scalar solverDeltaT) const
        {
            return fiberDeltaT_ > 0 ? fiberDeltaT_ : solverDeltaT;
        }

        bool writeVTK() const { return writeVTK_; }
        label maxFiberFiles() const { return maxFiberFiles_; }

        //- Time steps between rows of the time series (0: a row at each of
        //  the solver's write times)
        label seriesInterval() const { return seriesInterval_; }

        //- The Eulerian fields asked for (FiberFields::names)
        const wordList& fields() const { return fields_; }

        //- Their time averages (fieldAverage)
        const FieldAverageSettings& fieldAverage() const
        {
            return fieldAverage_;
        }

        RestartPolicy restart() const { return restart_; }

        //- The cloud (and fields) into the start time folder too: the
        //  solver's input, left alone by default
        bool writeAtStart() const { return writeAtStart_; }

        //- coupling twoWay: the segments' force on the fluid is deposited
        //  into forceField() for the fvOption fiberForceSource
        bool twoWay() const { return twoWay_; }
        //- twoWay: the segments' drag is slender-body theory's out to the
        //  spreading's radius (selfInteraction corrected, the default)
        bool selfInteractionCorrected() const
        {
            return selfInteractionCorrected_;
        }
        const word& forceField() const { return forceField_; }

        //- Contacts between fibres (model FIBERFOAM_CONTACTS_NONE: off)
        const fiberfoam_contact_params& contacts() const { return contacts_; }
        bool contactsOn() const
        {
            return contacts_.model != FIBERFOAM_CONTACTS_NONE;
        }
};


} // End namespace fiberFoam
} // End namespace Foam

#endif
