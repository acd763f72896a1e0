/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "SizeDistribution.H"
#include "DictionaryReading.H"
#include "FiberSchema.H"
#include "OStringStream.H"

#include <algorithm>
#include <cmath>
#include <limits>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::fiberFoam::SizeDistribution::SizeDistribution()
:
    kind_(Kind::none),
    a_(0),
    b_(0),
    lo_(0),
    hi_(0),
    values_(),
    cumulative_()
{}


Foam::fiberFoam::SizeDistribution::SizeDistribution
(
    const dictionary& parent,
    const word& key,
    const scalar lowest,
    const bool lowestClosed
)
:
    SizeDistribution()
{
    if (!parent.found(key, keyType::LITERAL))
    {
        return;
    }
    const dictionary& d = getSubDict
    (
        parent, key, "a dictionary { type fixed | uniform | normal | list; ... }"
    );
    static const Enum<Kind> names
    ({
        {Kind::fixed, "fixed"},
        {Kind::uniform, "uniform"},
        {Kind::normal, "normal"},
        {Kind::list, "list"}
    });
    if (!d.found("type", keyType::LITERAL))
    {
        FatalIOErrorInFunction(d)
            << "No entry 'type' in " << d.name() << ": give type fixed"
            << " (value), uniform (min max), normal (mean sigma, optional min"
            << " max) or list (values, optional weights)" << nl
            << exit(FatalIOError);
    }
    kind_ = getKeywordOr
    (
        d, "type", names, Kind::fixed, "fixed, uniform, normal or list"
    );
    const string what = "'" + key + "' (type " + names.get(kind_) + ")";
    switch (kind_)
    {
        case Kind::fixed:
            checkKnownEntries(d, distributionFixedEntries, what);
            a_ = getScalar(d, "value", lowest, lowestClosed);
            lo_ = hi_ = a_;
            break;
        case Kind::uniform:
            checkKnownEntries(d, distributionUniformEntries, what);
            a_ = getScalar(d, "min", lowest, lowestClosed);
            b_ = getScalar(d, "max", a_, true);
            lo_ = a_;
            hi_ = b_;
            break;
        case Kind::normal:
        {
            checkKnownEntries(d, distributionNormalEntries, what);
            a_ = getScalar(d, "mean", lowest, lowestClosed);
            b_ = getScalar(d, "sigma", 0, true);
            lo_ = d.found("min", keyType::LITERAL)
                ? getScalar(d, "min", lowest, lowestClosed) : lowest;
            hi_ = d.found("max", keyType::LITERAL)
                ? getScalar(d, "max", lo_, false)
                : std::numeric_limits<scalar>::max();
            // The probability of (lo, hi]: a truncation that leaves almost
            // nothing would draw (nearly) for ever
            const scalar s = std::max(b_, VSMALL);
            const scalar mass =
                0.5*std::erfc((lo_ - a_)/(s*std::sqrt(2.0)))
              - 0.5*std::erfc((std::min(hi_, 1e300) - a_)/(s*std::sqrt(2.0)));
            const bool inside = a_ > lo_ && a_ <= hi_;
            if (b_ == 0 ? !inside : mass < 1e-3)
            {
                FatalIOErrorInFunction(d)
                    << "The normal distribution of " << d.name() << " (mean "
                    << a_ << ", sigma " << b_ << ") holds "
                    << (b_ == 0 ? 0 : mass) << " of its probability in ("
                    << lo_ << ", ";
                if (hi_ < std::numeric_limits<scalar>::max())
                {
                    FatalIOError<< hi_;
                }
                else
                {
                    FatalIOError<< "inf";
                }
                FatalIOError
                    << "]: give min and max around the"
                    << " mean (at least 1e-3 of the probability between them)"
                    << nl << exit(FatalIOError);
            }
            break;
        }
        case Kind::list:
        {
            checkKnownEntries(d, distributionListEntries, what);
            values_ = d.get<scalarList>("values", keyType::LITERAL);
            if (values_.empty())
            {
                badEntry(d, "values", "()", "a non-empty list of values");
            }
            scalarList weights(values_.size(), 1.0);
            if (d.found("weights", keyType::LITERAL))
            {
                weights = d.get<scalarList>("weights", keyType::LITERAL);
                if (weights.size() != values_.size())
                {
                    badEntry
                    (
                        d, "weights", show(weights),
                        "one weight per value (" + show(values_.size())
                      + " values)"
                    );
                }
            }
            scalar sum = 0;
            forAll(values_, i)
            {
                const scalar v = values_[i];
                if (!isFinite(v) || (lowestClosed ? v < lowest : v <= lowest))
                {
                    badEntry
                    (
                        d, "values", show(values_), "finite values "
                      + word(lowestClosed ? ">= " : "> ") + show(lowest)
                    );
                }
                if (!isFinite(weights[i]) || weights[i] < 0)
                {
                    badEntry
                    (
                        d, "weights", show(weights),
                        "finite weights >= 0, not all 0"
                    );
                }
                sum += weights[i];
            }
            if (!(sum > 0))
            {
                badEntry
                (
                    d, "weights", show(weights), "finite weights >= 0, not all 0"
                );
            }
            cumulative_.setSize(values_.size());
            scalar running = 0;
            forAll(weights, i)
            {
                running += weights[i];
                cumulative_[i] = running/sum;
            }
            cumulative_.last() = 1;
            lo_ = values_[0];
            hi_ = values_[0];
            for (const scalar v : values_)
            {
                lo_ = std::min(lo_, v);
                hi_ = std::max(hi_, v);
            }
            break;
        }
        case Kind::none:
            break;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::fiberFoam::SizeDistribution::draw
(
    InjectionStream& stream
) const
{
    switch (kind_)
    {
        case Kind::fixed:
            return a_;
        case Kind::uniform:
            return a_ + (b_ - a_)*stream.uniform();
        case Kind::normal:
        {
            // Truncated by drawing again: the interval holds at least 1e-3
            // of the probability (checked), so 1e5 draws miss it with
            // probability below 1e-43
            for (label i = 0; i < 100000; ++i)
            {
                const scalar v = a_ + b_*stream.normal();
                if (v > lo_ && v <= hi_)
                {
                    return v;
                }
            }
            return a_;
        }
        case Kind::list:
        {
            const scalar u = stream.uniform();
            const label i = label
            (
                std::upper_bound(cumulative_.begin(), cumulative_.end(), u)
              - cumulative_.begin()
            );
            return values_[std::min(i, values_.size() - 1)];
        }
        case Kind::none:
            break;
    }
    return 0;
}


Foam::scalar Foam::fiberFoam::SizeDistribution::smallest() const
{
    return lo_;
}


Foam::string Foam::fiberFoam::SizeDistribution::describe() const
{
    OStringStream os;
    switch (kind_)
    {
        case Kind::fixed:
            os  << "fixed " << a_;
            break;
        case Kind::uniform:
            os  << "uniform in [" << a_ << ", " << b_ << ")";
            break;
        case Kind::normal:
            os  << "normal, mean " << a_ << ", sigma " << b_
                << ", truncated to (" << lo_ << ", ";
            if (hi_ < std::numeric_limits<scalar>::max())
            {
                os  << hi_;
            }
            else
            {
                os  << "inf";
            }
            os  << "]";
            break;
        case Kind::list:
            os  << "one of " << values_ << " with weights (cumulative) "
                << cumulative_;
            break;
        case Kind::none:
            os  << "none";
            break;
    }
    return os.str();
}


// ************************************************************************* //
