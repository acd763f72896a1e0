/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "DictionaryReading.H"
#include "Switch.H"
#include "token.H"

#include <algorithm>
#include <cmath>
#include <vector>

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * * //

namespace Foam
{
namespace fiberFoam
{

//- Stop with a message naming the entry, the value and what is allowed
void badEntry
(
    const dictionary& dict,
    const word& key,
    const string& value,
    const string& allowed
)
{
    FatalIOErrorInFunction(dict)
        << "Entry '" << key << "' = " << value.c_str() << " in dictionary "
        << dict.name() << " is not allowed: " << allowed.c_str() << nl
        << exit(FatalIOError);
}

bool isFinite(const scalar x)
{
    return std::isfinite(x);
}

const dictionary& getSubDict
(
    const dictionary& dict,
    const word& key,
    const string& allowed
)
{
    if (!dict.isDict(key))
    {
        badEntry(dict, key, "(not a dictionary)", allowed);
    }
    return dict.subDict(key);
}

//- A scalar in (lo, hi] (or [lo, hi] when loClosed), mandatory
scalar getScalar
(
    const dictionary& dict,
    const word& key,
    const scalar lo,
    const bool loClosed,
    const scalar hi
)
{
    const scalar v = dict.get<scalar>(key, keyType::LITERAL);
    const bool ok = isFinite(v) && (loClosed ? v >= lo : v > lo) && v <= hi;
    if (!ok)
    {
        string allowed = "a finite number " + word(loClosed ? ">= " : "> ")
            + show(lo);
        if (hi < std::numeric_limits<scalar>::max())
        {
            allowed += " and <= " + show(hi);
        }
        badEntry(dict, key, show(v), allowed);
    }
    return v;
}

//- As getScalar, optional with a default; a non-default value is logged
scalar getScalarOr
(
    const dictionary& dict,
    const word& key,
    const scalar deflt,
    const scalar lo,
    const bool loClosed,
    const scalar hi
)
{
    if (!dict.found(key, keyType::LITERAL))
    {
        return deflt;
    }
    const scalar v = getScalar(dict, key, lo, loClosed, hi);
    if (v != deflt)
    {
        Info<< "    " << key << ' ' << v << " (default " << deflt << ')' << nl;
    }
    return v;
}

//- An integer in [lo, hi], optional with a default
label getLabelOr
(
    const dictionary& dict,
    const word& key,
    const label deflt,
    const label lo,
    const label hi
)
{
    if (!dict.found(key, keyType::LITERAL))
    {
        return deflt;
    }
    const label v = dict.get<label>(key, keyType::LITERAL);
    if (v < lo || v > hi)
    {
        badEntry
        (
            dict, key, show(v),
            "an integer from " + show(lo) + " to " + show(hi)
        );
    }
    if (v != deflt)
    {
        Info<< "    " << key << ' ' << v << " (default " << deflt << ')' << nl;
    }
    return v;
}

//- A switch (yes/no, on/off, true/false), optional with a default
int32_t getSwitchOr(const dictionary& dict, const word& key, const bool deflt)
{
    if (!dict.found(key, keyType::LITERAL))
    {
        return deflt ? 1 : 0;
    }
    const word w = dict.get<word>(key, keyType::LITERAL);
    const Switch sw(w, true);
    if (!sw.valid())
    {
        badEntry(dict, key, w, "yes/no, on/off or true/false");
    }
    const bool v = sw;
    if (v != deflt)
    {
        Info<< "    " << key << ' ' << w << " (default "
            << (deflt ? "yes" : "no") << ')' << nl;
    }
    return v ? 1 : 0;
}

//- The largest component magnitude: mag() of (1e200 0 0) overflows (and
//  traps with FOAM_SIGFPE), this does not
scalar largestComponent(const vector& v)
{
    return cmptMax(cmptMag(v));
}

//- A non-zero finite vector, scaled so that its largest component is 1
vector getDirection(const dictionary& dict, const word& key)
{
    const vector v = dict.get<vector>(key, keyType::LITERAL);
    if
    (
        !isFinite(v.x()) || !isFinite(v.y()) || !isFinite(v.z())
     || !(largestComponent(v) > 0)
    )
    {
        badEntry(dict, key, show(v), "a finite, non-zero vector");
    }
    return v/largestComponent(v);
}

vector getPoint(const dictionary& dict, const word& key)
{
    const vector v = dict.get<vector>(key, keyType::LITERAL);
    if (!isFinite(v.x()) || !isFinite(v.y()) || !isFinite(v.z()))
    {
        badEntry(dict, key, show(v), "a point with finite coordinates");
    }
    return v;
}

void copyVector(const vector& v, double out[3])
{
    out[0] = v.x();
    out[1] = v.y();
    out[2] = v.z();
}

//- The dictionary that holds key: the fibre's own, else the shared properties
const dictionary& source
(
    const dictionary& fiberDict,
    const dictionary& propsDict,
    const word& key
)
{
    return fiberDict.found(key, keyType::LITERAL) ? fiberDict : propsDict;
}

//- True when the entry is the word 'random' (else it must be a list)
bool isRandom(const dictionary& dict, const word& key)
{
    if (!dict.found(key, keyType::LITERAL))
    {
        return true;
    }
    ITstream& is = dict.lookup(key, keyType::LITERAL);
    token t(is);
    is.rewind();
    if (t.isWord())
    {
        if (t.wordToken() != "random")
        {
            badEntry
            (
                dict, key, t.wordToken(),
                "'random' or a list of " + word(key == "positions"
                ? "points" : "vectors") + " of length 'number'"
            );
        }
        return true;
    }
    return false;
}

wordList join(const wordList& a, const wordList& b)
{
    wordList all(a);
    all.append(b);
    return all;
}

//- Levenshtein distance, for the nearest known entry
label editDistance(const std::string& a, const std::string& b)
{
    std::vector<label> row(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) row[j] = label(j);
    for (size_t i = 0; i < a.size(); ++i)
    {
        label prev = row[0];
        row[0] = label(i + 1);
        for (size_t j = 0; j < b.size(); ++j)
        {
            const label cur = row[j + 1];
            row[j + 1] = std::min
            (
                prev + (a[i] == b[j] ? 0 : 1),
                std::min(row[j] + 1, cur + 1)
            );
            prev = cur;
        }
    }
    return row[b.size()];
}

//- FatalIOError for the first entry of dict that is not in known, listing the
//  known ones and suggesting the nearest
void checkKnownEntries
(
    const dictionary& dict,
    const wordList& known,
    const string& what
)
{
    for (const entry& e : dict)
    {
        const word key(e.keyword());
        if (known.found(key))
        {
            continue;
        }
        word nearest;
        label best = labelMax;
        for (const word& k : known)
        {
            const label d = editDistance(key, k);
            if (d < best)
            {
                best = d;
                nearest = k;
            }
        }
        const label len = label(std::max(key.size(), nearest.size()));
        OStringStream hint;
        if (best > 0 && best <= (len + 2)/3)
        {
            hint<< " (did you mean '" << nearest << "'?)";
        }
        OStringStream list;
        forAll(known, i)
        {
            list<< (i ? ", " : "") << known[i];
        }
        FatalIOErrorInFunction(dict)
            << "Unknown entry '" << key << "' in " << what.c_str()
            << hint.str().c_str() << "." << nl
            << "    The entries of " << what.c_str() << " are: "
            << list.str().c_str() << nl
            << exit(FatalIOError);
    }
}

} // End namespace fiberFoam
} // End namespace Foam


// ************************************************************************* //
