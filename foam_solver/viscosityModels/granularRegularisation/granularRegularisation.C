/*---------------------------------------------------------------------------*\
    wetgran: granular viscosity models for OpenFOAM v1912
-------------------------------------------------------------------------------
License
    GPL-3.0-or-later, as the OpenFOAM libraries this code links.

\*---------------------------------------------------------------------------*/

#include "granularRegularisation.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::granularRegularisation::granularRegularisation
(
    const dictionary& coeffs,
    const dictionary& viscosityProperties,
    const volVectorField& U
)
:
    U_(U),
    pName_("p"),
    rho_("rho", dimDensity, Zero),
    pRef_("pRef", dimPressure, Zero),
    pMin_("pMin", dimPressure, Zero),
    g_("g", dimAcceleration, Zero),
    hydrostaticRef_("hydrostaticRef", dimLength, Zero),
    gammaDotMin_("gammaDotMin", dimless/dimTime, Zero),
    strainRateFactor_(1),
    nuMin_("nuMin", dimViscosity, Zero),
    nuMax_("nuMax", dimViscosity, Zero),
    warnedNoPressure_(false)
{
    read(coeffs, viscosityProperties);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::granularRegularisation::check
(
    const dictionary& dict,
    const word& key,
    const scalar value,
    const bool ok,
    const char* allowed
)
{
    if (!ok)
    {
        FatalIOErrorInFunction(dict)
            << "Bad coefficient " << key << " = " << value
            << " in dictionary " << dict.name() << nl
            << "    allowed: " << allowed << nl
            << exit(FatalIOError);
    }
}


void Foam::granularRegularisation::read
(
    const dictionary& coeffs,
    const dictionary& viscosityProperties
)
{
    // The bulk density: the case's key, else the interFoam phase's rho
    if (coeffs.found("rho"))
    {
        rho_ = dimensionedScalar("rho", dimDensity, coeffs);
    }
    else if (viscosityProperties.found("rho"))
    {
        rho_ = dimensionedScalar("rho", dimDensity, viscosityProperties);
    }
    else
    {
        FatalIOErrorInFunction(coeffs)
            << "Missing key rho (bulk density [kg/m3]) in dictionary "
            << coeffs.name() << nl
            << "    it converts eta to nu and a kinematic pressure to Pa"
            << exit(FatalIOError);
    }

    pName_ = coeffs.lookupOrDefault<word>("pName", "p");
    pRef_ = dimensionedScalar("pRef", dimPressure, Zero, coeffs);
    pMin_ = dimensionedScalar("pMin", dimPressure, Zero, coeffs);
    g_ = dimensionedVector("g", dimAcceleration, Zero, coeffs);
    hydrostaticRef_ =
        dimensionedVector("hydrostaticRef", dimLength, Zero, coeffs);
    gammaDotMin_ = dimensionedScalar("gammaDotMin", dimless/dimTime, coeffs);
    strainRateFactor_ = coeffs.lookupOrDefault<scalar>("strainRateFactor", 1);
    nuMin_ = dimensionedScalar("nuMin", dimViscosity, Zero, coeffs);
    nuMax_ = dimensionedScalar("nuMax", dimViscosity, coeffs);

    check(coeffs, "rho", rho_.value(), rho_.value() > 0, "rho > 0");
    check(coeffs, "pMin", pMin_.value(), pMin_.value() >= 0, "pMin >= 0");
    check
    (
        coeffs, "gammaDotMin", gammaDotMin_.value(),
        gammaDotMin_.value() > 0, "gammaDotMin > 0"
    );
    check
    (
        coeffs, "strainRateFactor", strainRateFactor_,
        strainRateFactor_ > 0, "strainRateFactor > 0"
    );
    check(coeffs, "nuMin", nuMin_.value(), nuMin_.value() >= 0, "nuMin >= 0");
    check
    (
        coeffs, "nuMax", nuMax_.value(),
        nuMax_.value() > nuMin_.value(), "nuMax > nuMin"
    );
}


Foam::tmp<Foam::volScalarField> Foam::granularRegularisation::p() const
{
    const fvMesh& mesh = U_.mesh();
    // pName none: the granular pressure is the level alone (below), whatever
    // pressure the solver has, e.g. the overburden of the sand where the
    // solver's pressure also carries the air's (a pressure-driven shot)
    const volScalarField* pPtr =
        pName_ == "none" ? nullptr : mesh.findObject<volScalarField>(pName_);

    // The level: pRef plus the hydrostatic part the solver does not compute
    const volScalarField pLevel
    (
        IOobject
        (
            "pGranularLevel",
            mesh.time().timeName(),
            mesh,
            IOobject::NO_READ,
            IOobject::NO_WRITE,
            false
        ),
        pRef_ + rho_*(g_ & (mesh.C() - hydrostaticRef_))
    );

    if (!pPtr)
    {
        // interFoam builds p after the mixture: use the level until then
        if (!warnedNoPressure_ && pName_ != "none")
        {
            Info<< "granularRegularisation: no field " << pName_
                << " registered yet, using pRef = " << pRef_.value()
                << " Pa (and g, if given)" << endl;
            warnedNoPressure_ = true;
        }

        return max(pLevel, pMin_);
    }

    const volScalarField& p = *pPtr;

    if (p.dimensions() == dimPressure)
    {
        return max(p + pLevel, pMin_);
    }
    else if (p.dimensions() == dimPressure/dimDensity)
    {
        return max(rho_*p + pLevel, pMin_);
    }

    FatalErrorInFunction
        << "Field " << pName_ << " has dimensions " << p.dimensions()
        << "; expected a pressure in Pa " << dimPressure
        << " or a kinematic pressure " << dimPressure/dimDensity
        << exit(FatalError);

    return nullptr;
}


Foam::tmp<Foam::volScalarField> Foam::granularRegularisation::gammaDot
(
    const volScalarField& strainRate
) const
{
    return max(strainRate, gammaDotMin_);
}


Foam::tmp<Foam::volScalarField> Foam::granularRegularisation::nu
(
    const volScalarField& eta
) const
{
    return max(nuMin_, min(nuMax_, eta/rho_));
}


// ************************************************************************* //
