/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Reading dictionary entries strictly: each reader checks the value, and a
    value that is not allowed is a FatalIOError on the dictionary naming the
    entry, the value and what is allowed (badEntry). An optional entry set
    to a value other than its default is logged. checkKnownEntries refuses
    entries a dictionary does not know, with the nearest known one
    suggested (a misspelt optional entry would otherwise be ignored and its
    default used).

    Nothing here knows the fiberCloud dictionary: its entries are in
    FiberSchema, its reading in FiberDictionary.

SourceFiles
    DictionaryReading.C

\*---------------------------------------------------------------------------*/

#ifndef fiberFoam_DictionaryReading_H
#define fiberFoam_DictionaryReading_H

#include "dictionary.H"
#include "Enum.H"
#include "OStringStream.H"
#include "vector.H"
#include "wordList.H"

#include <cstdint>
#include <limits>
#include <string>

namespace Foam
{
namespace fiberFoam
{

//- A value as OpenFOAM writes it
template<class T>
string show(const T& value)
{
    OStringStream os;
    os << value;
    return os.str();
}

//- Stop with a message naming the entry, the value and what is allowed
void badEntry
(
    const dictionary& dict,
    const word& key,
    const string& value,
    const string& allowed
);

//- Log an entry set to a non-default value (once, at construction)
template<class T>
void logChoice(const dictionary& dict, const word& key, const T& value)
{
    if (dict.found(key, keyType::LITERAL))
    {
        Info<< "    " << key << ' ' << value << nl;
    }
}

bool isFinite(const scalar x);

//- The sub-dictionary key of dict, which must be one (else a badEntry with
//  allowed, an example of what it holds)
const dictionary& getSubDict
(
    const dictionary& dict,
    const word& key,
    const string& allowed
);

//- A scalar in (lo, hi] (or [lo, hi] when loClosed), mandatory
scalar getScalar
(
    const dictionary& dict,
    const word& key,
    const scalar lo,
    const bool loClosed,
    const scalar hi = std::numeric_limits<scalar>::max()
);

//- As getScalar, optional with a default; a non-default value is logged
scalar getScalarOr
(
    const dictionary& dict,
    const word& key,
    const scalar deflt,
    const scalar lo,
    const bool loClosed,
    const scalar hi = std::numeric_limits<scalar>::max()
);

//- An integer in [lo, hi], optional with a default
label getLabelOr
(
    const dictionary& dict,
    const word& key,
    const label deflt,
    const label lo,
    const label hi
);

//- A switch (yes/no, on/off, true/false), optional with a default; 1 or 0
int32_t getSwitchOr(const dictionary& dict, const word& key, const bool deflt);

//- A keyword-valued entry: the value of its word in names (OpenFOAM's
//  Enum), deflt when the entry is absent; a word names does not hold is a
//  badEntry with allowed
template<class EnumType>
EnumType getKeywordOr
(
    const dictionary& dict,
    const word& key,
    const Enum<EnumType>& names,
    const EnumType deflt,
    const string& allowed
)
{
    if (!dict.found(key, keyType::LITERAL))
    {
        return deflt;
    }
    const word w = dict.get<word>(key, keyType::LITERAL);
    if (!names.found(w))
    {
        badEntry(dict, key, w, allowed);
    }
    return names.get(w);
}

//- The largest component magnitude: mag() of (1e200 0 0) overflows (and
//  traps with FOAM_SIGFPE), this does not
scalar largestComponent(const vector& v);

//- A non-zero finite vector, scaled so that its largest component is 1
vector getDirection(const dictionary& dict, const word& key);

//- A point with finite coordinates
vector getPoint(const dictionary& dict, const word& key);

void copyVector(const vector& v, double out[3]);

//- The dictionary that holds key: the fibre's own, else the shared properties
const dictionary& source
(
    const dictionary& fiberDict,
    const dictionary& propsDict,
    const word& key
);

//- True when the entry is absent or the word 'random' (else it must be a
//  list)
bool isRandom(const dictionary& dict, const word& key);

wordList join(const wordList& a, const wordList& b);

//- Levenshtein distance, for the nearest known entry
label editDistance(const std::string& a, const std::string& b);

//- FatalIOError for the first entry of dict that is not in known, listing the
//  known ones and suggesting the nearest
void checkKnownEntries
(
    const dictionary& dict,
    const wordList& known,
    const string& what
);

} // End namespace fiberFoam
} // End namespace Foam

#endif

// ************************************************************************* //
