/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberFoam::SizeDistribution

Description
    The distribution of one property of injected fibres (length, Young's
    modulus), read from a dictionary of the injector:

        lengthDistribution { type fixed;   value 1e-3; }
        lengthDistribution { type uniform; min 1e-3; max 2e-3; }
        lengthDistribution { type normal;  mean 2e-3; sigma 2e-4; }   // min, max
        lengthDistribution { type list;    values (1e-3 2e-3); weights (3 1); }

    normal is truncated to (min, max], min 0 by default (a value <= 0 is
    drawn again); its interval must hold at least 1e-3 of the probability.
    list draws one of its values with probability in proportion to its
    weight (equal weights without 'weights'). Every value is checked
    against the property's own range (length > 0, Young's modulus >= 0);
    a bad entry is a FatalIOError naming it.

SourceFiles
    SizeDistribution.C

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_SizeDistribution_H
#define fiberFoam_SizeDistribution_H

#include "dictionary.H"
#include "scalarList.H"
#include "InjectionRandom.H"

namespace Foam
{
namespace fiberFoam
{

class SizeDistribution
{
public:

    enum class Kind { none, fixed, uniform, normal, list };

private:

    Kind kind_;
    //- fixed: value; uniform: min, max; normal: mean, sigma, min, max
    scalar a_;
    scalar b_;
    scalar lo_;
    scalar hi_;
    scalarList values_;
    //- list: cumulative weights, the last 1
    scalarList cumulative_;


public:

    //- None: draw() is not to be called
    SizeDistribution();

    //- Read parent's sub-dictionary key; values must be > lowest (>= when
    //  lowestClosed)
    SizeDistribution
    (
        const dictionary& parent,
        const word& key,
        const scalar lowest,
        const bool lowestClosed
    );

    bool given() const { return kind_ != Kind::none; }

    //- One value (a normal draw outside (min, max] is drawn again)
    scalar draw(InjectionStream& stream) const;

    //- The smallest value it can give (normal: its min)
    scalar smallest() const;

    //- In words, for the log
    string describe() const;
};


} // End namespace fiberFoam
} // End namespace Foam

#endif

// ************************************************************************* //
