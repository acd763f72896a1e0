/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::fiberFoam::InjectionStream

Description
    The random numbers of one injected fibre: a stream of its own, seeded
    from the injector's seed, the injector's index in the dictionary, the
    fibre's number within the injector and the stream's purpose (positions,
    properties). The k-th fibre of an injector therefore depends on nothing
    else: not on the fibres before it, the number of processors, the step
    it is injected in, nor on a restart in between (which needs only the
    count injected so far, not a generator's state).

    SplitMix64 (Steele, Lea & Flood, OOPSLA 2014): a 64-bit counter through
    a mixing function; uniform doubles in [0, 1) from its upper 53 bits,
    normal deviates by Box-Muller from two uniforms each (no cached second
    deviate, so that every draw consumes a fixed count).

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_InjectionRandom_H
#define fiberFoam_InjectionRandom_H

#include <cmath>
#include <cstdint>

namespace Foam
{
namespace fiberFoam
{

class InjectionStream
{
    uint64_t state_;

    static uint64_t mix(uint64_t z)
    {
        z = (z ^ (z >> 30))*0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27))*0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }

public:

    //- Purposes of a fibre's streams
    enum Purpose : uint64_t { positions = 1, properties = 2 };

    InjectionStream
    (
        const uint64_t seed,
        const uint64_t injector,
        const uint64_t fibre,
        const Purpose purpose
    )
    :
        state_
        (
            mix
            (
                mix(mix(mix(seed + 0x9e3779b97f4a7c15ULL) ^ injector) ^ fibre)
              ^ uint64_t(purpose)
            )
        )
    {}

    uint64_t next()
    {
        state_ += 0x9e3779b97f4a7c15ULL;
        return mix(state_);
    }

    //- Uniform in [0, 1)
    double uniform()
    {
        return double(next() >> 11)*(1.0/9007199254740992.0);
    }

    //- Standard normal (two uniforms)
    double normal()
    {
        const double u1 = 1.0 - uniform();     // (0, 1]
        const double u2 = uniform();
        return std::sqrt(-2.0*std::log(u1))*std::cos(6.283185307179586*u2);
    }
};

} // End namespace fiberFoam
} // End namespace Foam

#endif

// ************************************************************************* //
