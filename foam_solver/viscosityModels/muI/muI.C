/*---------------------------------------------------------------------------*\
    wetgran: granular viscosity models for OpenFOAM v1912
-------------------------------------------------------------------------------
License
    GPL-3.0-or-later, as the OpenFOAM libraries this code links.

\*---------------------------------------------------------------------------*/

#include "muI.H"
#include "addToRunTimeSelectionTable.H"
#include "surfaceFields.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityModels
{
    defineTypeNameAndDebug(muI, 0);

    addToRunTimeSelectionTable
    (
        viscosityModel,
        muI,
        dictionary
    );
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::viscosityModels::muI::muJop(const scalar I) const
{
    // Jop et al. (2006), written in I/(I0 + I) so that large I stays finite
    return muS_.value() + (mu2_.value() - muS_.value())*I/(I0_.value() + I);
}


Foam::scalar Foam::viscosityModels::muI::dMuJop(const scalar I) const
{
    return
        (mu2_.value() - muS_.value())*I0_.value()
       /sqr(I0_.value() + I);
}


Foam::scalar Foam::viscosityModels::muI::illPosedness(const scalar I) const
{
    // Barker, Schaeffer, Bohorquez & Gray (2015), with Q = I mu'/mu
    const scalar mu = muJop(I);
    const scalar Q = I*dMuJop(I)/mu;

    return 4*sqr(Q) - 4*Q + sqr(mu)*(1 - Q/2);
}


Foam::scalar Foam::viscosityModels::muI::lowerWellPosedI() const
{
    // Scan upward in log I for the first well-posed point, then bisect
    scalar lo = 1e-12;

    if (illPosedness(lo) <= 0)
    {
        return lo;
    }

    for (scalar hi = 10*lo; hi < 1e3; hi *= 10)
    {
        if (illPosedness(hi) <= 0)
        {
            for (label iter = 0; iter < 200; ++iter)
            {
                const scalar mid = sqrt(lo*hi);
                (illPosedness(mid) > 0 ? lo : hi) = mid;
            }
            return hi;
        }
        lo = hi;
    }

    FatalIOErrorInFunction(coeffs_)
        << "partialRegularisation: the mu(I) law of " << coeffs_.name()
        << " (muS = " << muS_.value() << ", mu2 = " << mu2_.value()
        << ", I0 = " << I0_.value() << ") is ill-posed for every I;" << nl
        << "    set IN (the I below which mu is regularised) explicitly"
        << exit(FatalIOError);

    return 0;
}


void Foam::viscosityModels::muI::readCoeffs()
{
    muS_ = dimensionedScalar("muS", dimless, coeffs_);
    mu2_ = dimensionedScalar("mu2", dimless, coeffs_);
    I0_ = dimensionedScalar("I0", dimless, coeffs_);
    c_ = dimensionedScalar("c", dimPressure, coeffs_);
    dP_ = dimensionedScalar("dP", dimLength, coeffs_);
    rhoP_ = dimensionedScalar("rhoP", dimDensity, coeffs_);

    typedef granularRegularisation reg;
    reg::check(coeffs_, "muS", muS_.value(), muS_.value() >= 0, "muS >= 0");
    reg::check
    (
        coeffs_, "mu2", mu2_.value(), mu2_.value() >= muS_.value(),
        "mu2 >= muS (the friction rises with I)"
    );
    reg::check(coeffs_, "I0", I0_.value(), I0_.value() > 0, "I0 > 0");
    reg::check(coeffs_, "c", c_.value(), c_.value() >= 0, "c >= 0 [Pa]");
    reg::check(coeffs_, "dP", dP_.value(), dP_.value() > 0, "dP > 0 [m]");
    reg::check
    (
        coeffs_, "rhoP", rhoP_.value(), rhoP_.value() > 0,
        "rhoP > 0 [kg/m3]"
    );


    partialRegularisation_ =
        coeffs_.lookupOrDefault<Switch>("partialRegularisation", false);

    IN_ = 0;
    a_ = 0;
    A_ = 0;
    if (partialRegularisation_)
    {
        if (mu2_.value() <= muS_.value())
        {
            FatalIOErrorInFunction(coeffs_)
                << "partialRegularisation needs mu2 > muS in "
                << coeffs_.name() << exit(FatalIOError);
        }

        IN_ =
            coeffs_.found("IN")
          ? coeffs_.get<scalar>("IN")
          : lowerWellPosedI();
        reg::check(coeffs_, "IN", IN_, IN_ > 0, "IN > 0");

        // mu and mu' continuous at I_N (Barker & Gray 2017)
        const scalar muN = muJop(IN_);
        const scalar dMuN = dMuJop(IN_);
        a_ = pow3(muN)/(2*IN_*dMuN);
        A_ = IN_*exp(muN/(2*IN_*dMuN));

        Info<< "muI: partial regularisation below I_N = " << IN_
            << " (mu_N = " << muN << ")" << endl;
    }
}


Foam::scalar Foam::viscosityModels::muI::muOfInverseI
(
    const scalar IInv
) const
{
    if (partialRegularisation_ && IInv*IN_ > 1)
    {
        // I < I_N: ln(A/I) = ln(A IInv) > a/mu_N^2 > 0
        return sqrt(a_/log(A_*IInv));
    }

    // Jop et al. (2006) in 1/I: mu2 at 1/I = 0 (p = 0), muS as 1/I -> inf
    return muS_.value() + (mu2_.value() - muS_.value())/(I0_.value()*IInv + 1);
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * * //

Foam::tmp<Foam::volScalarField>
Foam::viscosityModels::muI::calcNu() const
{
    const volScalarField gammaDot(regularisation_.gammaDot(strainRate()));
    const volScalarField pG(regularisation_.p());

    // 1/I = sqrt(p/rhoP)/(f gammaDot dP): finite, >= 0
    volScalarField mu
    (
        sqrt(pG/rhoP_)/(regularisation_.strainRateFactor()*gammaDot*dP_)
    );

    scalarField& muCells = mu.primitiveFieldRef();
    forAll(muCells, celli)
    {
        muCells[celli] = muOfInverseI(muCells[celli]);
    }

    volScalarField::Boundary& muBf = mu.boundaryFieldRef();
    forAll(muBf, patchi)
    {
        scalarField& muPatch = muBf[patchi];
        forAll(muPatch, facei)
        {
            muPatch[facei] = muOfInverseI(muPatch[facei]);
        }
    }

    // |tau| = mu(I) p + c, eta = |tau|/gammaDot
    return regularisation_.nu((mu*pG + c_)/gammaDot);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::viscosityModels::muI::muI
(
    const word& name,
    const dictionary& viscosityProperties,
    const volVectorField& U,
    const surfaceScalarField& phi
)
:
    granularViscosityModel(typeName, name, viscosityProperties, U, phi),
    muS_("muS", dimless, Zero),
    mu2_("mu2", dimless, Zero),
    I0_("I0", dimless, Zero),
    c_("c", dimPressure, Zero),
    dP_("dP", dimLength, Zero),
    rhoP_("rhoP", dimDensity, Zero),
    partialRegularisation_(false),
    IN_(0),
    a_(0),
    A_(0)
{
    readCoeffs();
    correct();
}


// ************************************************************************* //
