/*---------------------------------------------------------------------------*\
    wetgran: granular viscosity models for OpenFOAM v1912
-------------------------------------------------------------------------------
License
    GPL-3.0-or-later, as the OpenFOAM libraries this code links.

\*---------------------------------------------------------------------------*/

#include "granularPowerLaw.H"
#include "addToRunTimeSelectionTable.H"
#include "surfaceFields.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityModels
{
    defineTypeNameAndDebug(granularPowerLaw, 0);

    addToRunTimeSelectionTable
    (
        viscosityModel,
        granularPowerLaw,
        dictionary
    );
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::viscosityModels::granularPowerLaw::readCoeffs()
{
    const dictionary& dict = coeffs_;

    K_ = dimensionedScalar("K", dimDynamicViscosity, dict);
    alpha_ = dimensionedScalar("alpha", dimless, dict);
    gammaDotRef_ = dimensionedScalar
    (
        "gammaDotRef", dimless/dimTime, scalar(1), dict
    );

    const word variable(dict.lookupOrDefault<word>("variable", "gammaDot"));
    if (variable != "gammaDot" && variable != "I")
    {
        FatalIOErrorInFunction(dict)
            << "Bad value variable = " << variable << " in dictionary "
            << dict.name() << nl << "    allowed: gammaDot or I"
            << exit(FatalIOError);
    }
    inI_ = (variable == "I");

    typedef granularRegularisation reg;
    reg::check(dict, "K", K_.value(), K_.value() > 0, "K > 0 [Pa s]");
    reg::check
    (
        dict, "gammaDotRef", gammaDotRef_.value(), gammaDotRef_.value() > 0,
        "gammaDotRef > 0 [1/s]"
    );

    if (inI_)
    {
        IRef_ = dimensionedScalar("IRef", dimless, scalar(1), dict);
        dP_ = dimensionedScalar("dP", dimLength, dict);
        rhoP_ = dimensionedScalar("rhoP", dimDensity, dict);
        reg::check(dict, "IRef", IRef_.value(), IRef_.value() > 0, "IRef > 0");
        reg::check(dict, "dP", dP_.value(), dP_.value() > 0, "dP > 0 [m]");
        reg::check
        (
            dict, "rhoP", rhoP_.value(), rhoP_.value() > 0, "rhoP > 0 [kg/m3]"
        );
    }

    regularisation_.read(dict, viscosityProperties_);

    // Eq. 2 with Eq. 1: tau = eta gammaDot ~ gammaDot^(1 - alpha) falls as the rate
    // rises where alpha > 1 (the paper's Table 1 has 1.07-1.11); in I the same at a
    // given pressure.  Said once per run, not per time step.
    if (alpha_.value() > 1 && !warnedAlpha_)
    {
        WarningInFunction
            << "alpha = " << alpha_.value() << " > 1 in " << dict.name()
            << ": the shear stress tau = eta gammaDot ~ gammaDot^(1 - alpha)"
            << " falls as the strain rate rises (Schwarze et al. 2013, Eq. 2)."
            << nl << "    Such a flow rule is ill-posed as a continuum model:"
            << " a layer that shears faster carries less stress, so a shear"
            << " band narrows to one cell and the solution depends on the mesh"
            << " (or does not converge).  This warning is given once." << endl;
        warnedAlpha_ = true;
    }
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::viscosityModels::granularPowerLaw::calcNu() const
{
    const scalar f = regularisation_.strainRateFactor();
    const volScalarField gammaDot(regularisation_.gammaDot(strainRate()));

    if (inI_)
    {
        // (I/IRef)^-alpha = (IRef/I)^alpha, 1/I finite where p = 0
        const volScalarField IInv
        (
            sqrt(regularisation_.p()/rhoP_)/(f*gammaDot*dP_)
        );
        return regularisation_.nu(f*K_*pow(IRef_*IInv, alpha_));
    }

    return regularisation_.nu
    (
        f*K_*pow(f*gammaDot/gammaDotRef_, -alpha_)
    );
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::viscosityModels::granularPowerLaw::granularPowerLaw
(
    const word& name,
    const dictionary& viscosityProperties,
    const volVectorField& U,
    const surfaceScalarField& phi
)
:
    granularViscosityModel(typeName, name, viscosityProperties, U, phi),
    K_("K", dimDynamicViscosity, Zero),
    alpha_("alpha", dimless, Zero),
    gammaDotRef_("gammaDotRef", dimless/dimTime, scalar(1)),
    inI_(false),
    IRef_("IRef", dimless, scalar(1)),
    dP_("dP", dimLength, scalar(1)),
    rhoP_("rhoP", dimDensity, scalar(1)),
    warnedAlpha_(false)
{
    readCoeffs();
    correct();
}


// ************************************************************************* //
