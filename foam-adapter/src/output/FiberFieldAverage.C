/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "FiberFieldAverage.H"
#include "CloudRestart.H"
#include "IOdictionary.H"
#include "OStringStream.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::word Foam::fiberFoam::FiberFieldAverage::propertiesName
(
    "fieldAverageProperties"
);


// * * * * * * * * * * * * * * * Local helpers * * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

IOobject meanIO(const fvMesh& mesh, const word& name)
{
    return IOobject
    (
        name,
        mesh.time().timeName(),
        mesh,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
}

//- The file of a Mean field of this type is in the current time folder of
//  every processor
template<class Type>
bool meanFound(const fvMesh& mesh, const word& name)
{
    IOobject io(meanIO(mesh, name));
    return returnReduce
    (
        io.typeHeaderOk<GeometricField<Type, fvPatchField, volMesh>>(true),
        andOp<bool>()
    );
}

//- Its cell values
template<class Type>
void readMean(const fvMesh& mesh, const word& name, Field<Type>& values)
{
    const GeometricField<Type, fvPatchField, volMesh> f
    (
        meanIO(mesh, name), mesh
    );
    values = f.primitiveField();
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * * //

Foam::fiberFoam::FiberFieldAverage::FiberFieldAverage
(
    const fvMesh& mesh,
    const word& name,
    const word& cloudName,
    const FieldAverageSettings& settings
)
:
    mesh_(mesh),
    name_(name),
    cloudName_(cloudName),
    settings_(settings),
    which_(settings.fields),
    totalIter_(0),
    totalTime_(0),
    numberMean_(which_.numberDensity ? mesh.nCells() : 0, Zero),
    volumeMean_(which_.volumeFraction ? mesh.nCells() : 0, Zero),
    lengthMean_(which_.lengths() ? mesh.nCells() : 0, Zero),
    orientationMean_(which_.orientation ? mesh.nCells() : 0, Zero),
    velocityMean_(which_.velocity ? mesh.nCells() : 0, Zero),
    stressMean_(which_.stress ? mesh.nCells() : 0, Zero),
    sums_()
{}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::wordList Foam::fiberFoam::FiberFieldAverage::meanFieldNames() const
{
    wordList names;
    if (which_.numberDensity) names.append("fiberNumberDensityMean");
    if (which_.volumeFraction) names.append("fiberVolumeFractionMean");
    if (which_.orientation) names.append("fiberOrientationMean");
    if (which_.velocity) names.append("fiberVelocityMean");
    if (which_.stress) names.append("fiberStressMean");
    if (which_.lengths()) names.append("fiberLengthDensityMean");
    return names;
}


bool Foam::fiberFoam::FiberFieldAverage::readState(string& reason)
{
    const fileName local(restartPropertiesLocal(cloudName_));
    IOobject io
    (
        propertiesName,
        mesh_.time().timeName(),
        local,
        mesh_,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false
    );
    const bool here = io.typeHeaderOk<IOdictionary>(true);
    if (!returnReduce(here, orOp<bool>()))
    {
        return false;
    }
    const fileName where(fileName(mesh_.time().timeName())/local/propertiesName);
    if (!returnReduce(here, andOp<bool>()))
    {
        reason = where + " is missing on some processors";
        return false;
    }

    const IOdictionary props(io);
    const wordList fields = props.get<wordList>("fields");
    const FieldSelection recorded(fields);
    if
    (
        recorded.numberDensity != which_.numberDensity
     || recorded.volumeFraction != which_.volumeFraction
     || recorded.orientation != which_.orientation
     || recorded.velocity != which_.velocity
     || recorded.stress != which_.stress
    )
    {
        OStringStream os;
        os  << where << " holds the averages of " << fields
            << "; the dictionary asks for " << settings_.fields;
        reason = os.str();
        return false;
    }
    const bool hadStart = props.found("timeStart");
    const scalar start = props.getOrDefault<scalar>("timeStart", 0);
    if
    (
        hadStart != settings_.hasTimeStart
     || (hadStart && start != settings_.timeStart)
    )
    {
        OStringStream os;
        os  << where << " holds averages from ";
        if (hadStart) os << "timeStart " << start; else os << "the first step";
        os  << "; the dictionary asks for them from ";
        if (settings_.hasTimeStart)
        {
            os << "timeStart " << settings_.timeStart;
        }
        else
        {
            os << "the first step (no timeStart)";
        }
        reason = os.str();
        return false;
    }

    for (const word& f : meanFieldNames())
    {
        const bool found =
            f == "fiberOrientationMean" || f == "fiberStressMean"
          ? meanFound<symmTensor>(mesh_, f)
          : f == "fiberVelocityMean" ? meanFound<vector>(mesh_, f)
          : meanFound<scalar>(mesh_, f);
        if (!found)
        {
            reason =
                where + " is there, but not the field "
              + fileName(mesh_.time().timeName())/f
              + (Pstream::parRun() ? " (on every processor)" : "");
            return false;
        }
    }

    if (which_.numberDensity)
    {
        readMean(mesh_, "fiberNumberDensityMean", numberMean_);
    }
    if (which_.volumeFraction)
    {
        readMean(mesh_, "fiberVolumeFractionMean", volumeMean_);
    }
    if (which_.orientation)
    {
        readMean(mesh_, "fiberOrientationMean", orientationMean_);
    }
    if (which_.velocity)
    {
        readMean(mesh_, "fiberVelocityMean", velocityMean_);
    }
    if (which_.stress)
    {
        readMean(mesh_, "fiberStressMean", stressMean_);
    }
    if (which_.lengths())
    {
        readMean(mesh_, "fiberLengthDensityMean", lengthMean_);
    }
    totalIter_ = props.get<label>("totalIter");
    totalTime_ = props.get<scalar>("totalTime");
    return true;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::fiberFoam::FiberFieldAverage::start(const bool restored)
{
    const word& time = mesh_.time().timeName();
    Info<< "fiberCloud " << name_ << ": field averages";
    for (const word& f : meanFieldNames())
    {
        Info<< ' ' << f;
    }
    Info<< ": ";
    const bool there = returnReduce
    (
        IOobject
        (
            propertiesName, time, restartPropertiesLocal(cloudName_), mesh_
        ).typeHeaderOk<IOdictionary>(true),
        orOp<bool>()
    );
    if (there && !restored)
    {
        Info<< "start afresh: the fibres are placed from the dictionary, so"
            << " the averages in " << time << " (of the run that wrote its"
            << " cloud) are not continued" << nl;
        return;
    }
    if (there && settings_.restartOnRestart)
    {
        Info<< "start afresh (restartOnRestart yes): the averages in "
            << time << " are not continued" << nl;
        return;
    }
    string reason;
    if (readState(reason))
    {
        Info<< "continue those of " << time << ": " << totalTime_
            << " s averaged over " << totalIter_ << " steps" << nl;
        return;
    }
    if (reason.empty())
    {
        Info<< "start ";
        if (settings_.hasTimeStart)
        {
            Info<< "with the step ending at fibre time " << settings_.timeStart;
        }
        else
        {
            Info<< "at the first step";
        }
        Info<< nl;
        return;
    }
    Info<< "start afresh" << nl;
    WarningInFunction
        << "fiberCloud " << name_ << ": the fibres are restored from " << time
        << ", but its field averages cannot be continued: " << reason.c_str()
        << ". The averages start afresh (restartOnRestart yes says so"
        << " without this warning)." << endl;
}


void Foam::fiberFoam::FiberFieldAverage::add
(
    const std::vector<fiberfoam_segment_state>& segments,
    const labelUList& cells,
    const std::vector<FiberSpec>& specs,
    const scalar dt
)
{
    const scalarField& V = mesh_.V();
    depositSegments(which_, mesh_.nCells(), segments, cells, specs, sums_);

    ++totalIter_;
    totalTime_ += dt;
    const scalar beta = dt/totalTime_;

    if (which_.numberDensity)
    {
        numberMean_ = (1 - beta)*numberMean_ + beta*(sums_.number/V);
    }
    if (which_.volumeFraction)
    {
        volumeMean_ = (1 - beta)*volumeMean_ + beta*(sums_.volume/V);
    }
    if (which_.stress)
    {
        stressMean_ = (1 - beta)*stressMean_ + beta*(sums_.stress/V);
    }
    if (!which_.lengths())
    {
        return;
    }
    forAll(lengthMean_, celli)
    {
        const scalar l = sums_.length[celli];
        lengthMean_[celli] = (1 - beta)*lengthMean_[celli] + beta*l/V[celli];
        // The cell's weight so far, the time integral of the segment length
        // per volume, and this step's share of it
        const scalar weight = lengthMean_[celli]*totalTime_;
        if (!(l > 0) || !(weight > 0))
        {
            continue;
        }
        const scalar b = dt*l/V[celli]/weight;
        if (which_.orientation)
        {
            orientationMean_[celli] =
                (1 - b)*orientationMean_[celli] + b*sums_.pp[celli]/l;
        }
        if (which_.velocity)
        {
            velocityMean_[celli] =
                (1 - b)*velocityMean_[celli] + b*sums_.lu[celli]/l;
        }
    }
}


void Foam::fiberFoam::FiberFieldAverage::write() const
{
    if (totalIter_ == 0)
    {
        return;
    }
    if (which_.numberDensity)
    {
        writeCellField
        (
            mesh_, "fiberNumberDensityMean", dimless/dimVolume, numberMean_
        );
    }
    if (which_.volumeFraction)
    {
        writeCellField(mesh_, "fiberVolumeFractionMean", dimless, volumeMean_);
    }
    if (which_.orientation)
    {
        writeCellField
        (
            mesh_, "fiberOrientationMean", dimless, orientationMean_
        );
    }
    if (which_.velocity)
    {
        writeCellField(mesh_, "fiberVelocityMean", dimVelocity, velocityMean_);
    }
    if (which_.stress)
    {
        writeCellField(mesh_, "fiberStressMean", dimPressure, stressMean_);
    }
    if (which_.lengths())
    {
        writeCellField
        (
            mesh_, "fiberLengthDensityMean", dimLength/dimVolume, lengthMean_
        );
    }

    IOdictionary props
    (
        IOobject
        (
            propertiesName,
            mesh_.time().timeName(),
            restartPropertiesLocal(cloudName_),
            mesh_,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    props.add("fields", settings_.fields);
    props.add("totalIter", totalIter_);
    props.add("totalTime", totalTime_);
    if (settings_.hasTimeStart)
    {
        props.add("timeStart", settings_.timeStart);
    }
    // Every digit of the averaging time (as functionObjectProperties)
    writeEveryDigit(props);
}


// ************************************************************************* //
