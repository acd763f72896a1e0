/*---------------------------------------------------------------------------*\
    fiberfoam: flexible fibres in OpenFOAM
    License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "fiberForceSource.H"
#include "FiberForceDeposit.H"
#include "DictionaryReading.H"
#include "fvMatrices.H"
#include "fvmSup.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * * //

namespace Foam
{
namespace fv
{
    defineTypeNameAndDebug(fiberForceSource, 0);
    addToRunTimeSelectionTable(option, fiberForceSource, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructor * * * * * * * * * * * * * * * //

Foam::fv::fiberForceSource::fiberForceSource
(
    const word& name,
    const word& modelType,
    const dictionary& dict,
    const fvMesh& mesh
)
:
    option(name, modelType, dict, mesh),
    field_("fiberForce"),
    semiImplicit_(false),
    relaxation_(1),
    force_(),
    coeff_(),
    relaxedIndex_(-1),
    relaxedStarted_(false)
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::fv::fiberForceSource::read(const dictionary& dict)
{
    using namespace fiberFoam;
    // The option's entries (fv::option: type, active, selection of
    // nothing: it acts on all cells), at the top or in fiberForceSourceCoeffs
    const dictionary& coeffs = dict.optionalSubDict(typeName + "Coeffs");
    checkKnownEntries
    (
        coeffs,
        wordList
        ({
            "type", "libs", "active", "fields", "field", "semiImplicit",
            "relaxation", typeName + "Coeffs"
        }),
        "the fvOption " + name_ + " (fiberForceSource)"
    );
    if (!coeffs.found("fields", keyType::LITERAL))
    {
        FatalIOErrorInFunction(coeffs)
            << "fvOption " << name_ << " (fiberForceSource): entry 'fields'"
            << " missing: fields (U); (the velocity the fibres sample)"
            << exit(FatalIOError);
    }
    coeffs.readEntry("fields", fieldNames_);
    if (fieldNames_.size() != 1)
    {
        badEntry
        (
            coeffs, "fields", show(fieldNames_),
            "one velocity field, e.g. fields (U);"
        );
    }
    applied_.setSize(fieldNames_.size(), false);
    field_ = coeffs.getOrDefault<word>("field", "fiberForce");
    semiImplicit_ = getSwitchOr(coeffs, "semiImplicit", false) == 1;

    word ddtScheme("unknown");
    {
        ITstream& is = mesh_.ddtScheme("ddt(" + fieldNames_[0] + ')');
        token t(is);
        if (t.isWord())
        {
            ddtScheme = t.wordToken();
        }
        is.rewind();
    }
    const bool steady = ddtScheme == "steadyState";
    relaxation_ = getScalarOr(coeffs, "relaxation", steady ? 0.7 : 1, 0, false, 1);
    if (!steady && relaxation_ < 1)
    {
        WarningInFunction
            << "fvOption " << name_ << ": relaxation " << relaxation_
            << " under a transient solver lags the fibres' force by more"
            << " than the time step the coupling already lags it by" << endl;
    }
    Info<< "fvOption " << name_ << " (fiberForceSource): the force " << field_
        << " of the fibres on " << fieldNames_[0] << ", "
        << (semiImplicit_ ? "semi-implicit (" + field_ + "Coeff implicit)" : std::string("explicit")).c_str();
    if (relaxation_ < 1)
    {
        Info<< ", relaxed by " << relaxation_ << " between iterations";
    }
    Info<< endl;
    return true;
}


Foam::fiberFoam::FiberForceDeposit& Foam::fv::fiberForceSource::deposit() const
{
    fiberFoam::FiberForceDeposit* d =
        fiberFoam::FiberForceDeposit::find(mesh_, field_);
    if (!d)
    {
        FatalErrorInFunction
            << "fvOption " << name_ << " (fiberForceSource): no fiberCloud"
            << " deposits the force '" << field_ << "': the option would add"
            << " nothing." << nl
            << "    Set 'coupling twoWay;' in the fiberCloud function object"
            << " of system/controlDict"
            << (field_ == "fiberForce" ? std::string() : " (with forceField " + field_ + ";)").c_str()
            << ", or remove the fiberForceSource from fvOptions for a one-way"
            << " run" << exit(FatalError);
    }
    return *d;
}


void Foam::fv::fiberForceSource::current
(
    fiberFoam::FiberForceDeposit& d,
    const vectorField*& force,
    const scalarField*& coeff
)
{
    force = &d.force().primitiveField();
    coeff = &d.coefficient().primitiveField();
    if (relaxation_ >= 1)
    {
        return;
    }
    // Once per iteration: the relaxed source moves towards the deposit
    const label index = mesh_.time().timeIndex();
    if (index != relaxedIndex_)
    {
        relaxedIndex_ = index;
        if (!relaxedStarted_)
        {
            relaxedStarted_ = true;
            force_ = *force;
            coeff_ = *coeff;
        }
        else
        {
            force_ += relaxation_*(*force - force_);
            coeff_ += relaxation_*(*coeff - coeff_);
        }
    }
    force = &force_;
    coeff = &coeff_;
}


void Foam::fv::fiberForceSource::add
(
    fvMatrix<vector>& eqn,
    const label fieldi,
    const volScalarField* rho
)
{
    fiberFoam::FiberForceDeposit& d = deposit();
    d.markRead();
    const vectorField* force = nullptr;
    const scalarField* coeff = nullptr;
    current(d, force, coeff);

    const volVectorField& U = eqn.psi();
    // Per volume, in the equation's units: the kinematic form divides by
    // the cloud's density
    const dimensionSet forceDims(d.force().dimensions());
    const dimensionSet coeffDims(d.coefficient().dimensions());
    tmp<scalarField> scale;
    if (rho)
    {
        scale = tmp<scalarField>::New(mesh_.nCells(), 1.0);
    }
    else
    {
        scale = tmp<scalarField>::New(mesh_.nCells(), 1.0/d.rhoInf());
    }
    const dimensionSet divideBy(rho ? dimless : dimDensity);

    DimensionedField<vector, volMesh> S
    (
        IOobject(name_ + ":source", mesh_.time().timeName(), mesh_),
        mesh_,
        dimensionedVector(forceDims/divideBy, Zero)
    );
    S.field() = (*force)*scale();
    if (semiImplicit_)
    {
        DimensionedField<scalar, volMesh> K
        (
            IOobject(name_ + ":coefficient", mesh_.time().timeName(), mesh_),
            mesh_,
            dimensionedScalar(coeffDims/divideBy, Zero)
        );
        K.field() = (*coeff)*scale();
        S.field() += K.field()*U.primitiveField();
        eqn += S;
        eqn -= fvm::Sp(K, U);
    }
    else
    {
        eqn += S;
    }
    setApplied(fieldi);
}


void Foam::fv::fiberForceSource::addSup
(
    fvMatrix<vector>& eqn,
    const label fieldi
)
{
    add(eqn, fieldi, nullptr);
}


void Foam::fv::fiberForceSource::addSup
(
    const volScalarField& rho,
    fvMatrix<vector>& eqn,
    const label fieldi
)
{
    add(eqn, fieldi, &rho);
}


// ************************************************************************* //
