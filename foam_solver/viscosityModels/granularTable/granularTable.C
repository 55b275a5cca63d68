/*---------------------------------------------------------------------------*\
    wetgran: granular viscosity models for OpenFOAM v1912
-------------------------------------------------------------------------------
License
    GPL-3.0-or-later, as the OpenFOAM libraries this code links.

\*---------------------------------------------------------------------------*/

#include "granularTable.H"
#include "addToRunTimeSelectionTable.H"
#include "surfaceFields.H"
#include "IFstream.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityModels
{
    defineTypeNameAndDebug(granularTable, 0);

    addToRunTimeSelectionTable
    (
        viscosityModel,
        granularTable,
        dictionary
    );
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::viscosityModels::granularTable::locate
(
    const scalarList& xs,
    const scalar x,
    label& i,
    scalar& w,
    bool& clamped
)
{
    const label n = xs.size();

    if (n == 1 || !(x > xs[0]))
    {
        // Below the table (or a single row/column); NaN cannot reach here
        clamped = clamped || (n > 1 && x < xs[0]);
        i = 0;
        w = 0;
        return;
    }
    if (x >= xs[n-1])
    {
        clamped = clamped || x > xs[n-1];
        i = n - 2;
        w = 1;
        return;
    }

    i = 0;
    while (xs[i+1] < x)
    {
        ++i;
    }
    w = (x - xs[i])/(xs[i+1] - xs[i]);
}


void Foam::viscosityModels::granularTable::readTable()
{
    fileName file(tableFile_);
    file.expand();
    if (!file.isAbsolute())
    {
        file = U_.time().path()/U_.time().constant()/file;
    }

    IFstream is(file);
    if (!is.good())
    {
        FatalIOErrorInFunction(coeffs_)
            << "Cannot read the mu(I, p) table " << file
            << " (key file in " << coeffs_.name() << ")"
            << exit(FatalIOError);
    }
    const dictionary table(is);

    const scalarList I(table.get<scalarList>("I"));
    p_ = table.get<scalarList>("p");
    mu_ = table.get<List<scalarList>>("mu");

    auto fail = [&](const word& key, const string& why)
    {
        FatalIOErrorInFunction(table)
            << "Bad entry " << key << " in the mu(I, p) table " << file
            << nl << "    " << why.c_str() << exit(FatalIOError);
    };

    if (I.empty()) fail("I", "empty; expected I values > 0, increasing");
    if (p_.empty()) fail("p", "empty; expected p values [Pa], increasing");

    lnI_.setSize(I.size());
    forAll(I, j)
    {
        if (!(I[j] > 0) || (j > 0 && !(I[j] > I[j-1])))
        {
            fail("I", "expected values > 0, strictly increasing");
        }
        lnI_[j] = log(I[j]);
    }
    forAll(p_, k)
    {
        if (!std::isfinite(p_[k]) || (k > 0 && !(p_[k] > p_[k-1])))
        {
            fail("p", "expected finite values, strictly increasing");
        }
    }
    if (mu_.size() != p_.size())
    {
        fail
        (
            "mu",
            "expected " + Foam::name(p_.size()) + " rows (one per p), found "
          + Foam::name(mu_.size())
        );
    }
    forAll(mu_, k)
    {
        if (mu_[k].size() != I.size())
        {
            fail
            (
                "mu",
                "row " + Foam::name(k) + " has " + Foam::name(mu_[k].size())
              + " values, expected " + Foam::name(I.size()) + " (one per I)"
            );
        }
        forAll(mu_[k], j)
        {
            if (!std::isfinite(mu_[k][j]) || mu_[k][j] < 0)
            {
                fail("mu", "expected finite values >= 0");
            }
        }
    }

    readStrainRateFactor(table, file);
    checkStressRisesWithRate(file);

    Info<< "granularTable: mu over " << I.size() << " I in [" << I.first()
        << ", " << I.last() << "] and " << p_.size() << " p in ["
        << p_.first() << ", " << p_.last() << "] Pa from " << file
        << ", strainRateFactor " << strainRateFactor_ << endl;
}


void Foam::viscosityModels::granularTable::readStrainRateFactor
(
    const dictionary& table,
    const fileName& file
)
{
    // The table names the strain rate its I was computed with (wetgran-fit table:
    // 0.5 for DEM cells, whose Eq. 16 rate has the 1/2).  It wins over the default;
    // a different factor in the coefficients would put I off by their ratio: an error.
    const bool inCoeffs = coeffs_.found("strainRateFactor");
    scalar inTable = 0;

    if (!table.readIfPresent("strainRateFactor", inTable))
    {
        strainRateFactor_ = regularisation_.strainRateFactor();
        if (!inCoeffs && !warnedNoFactor_)
        {
            WarningInFunction
                << "The mu(I, p) table " << file << " does not say which"
                << " strain rate its I uses (key strainRateFactor), nor does "
                << coeffs_.name() << ": OpenFOAM's is assumed"
                << " (strainRateFactor 1)." << nl
                << "    A table of DEM cells needs 0.5 (paper Eq. 16);"
                << " wetgran-fit table writes it into the table."
                << "  This warning is given once." << endl;
            warnedNoFactor_ = true;
        }
        return;
    }

    if (!(inTable > 0) || !std::isfinite(inTable))
    {
        FatalIOErrorInFunction(table)
            << "Bad entry strainRateFactor " << inTable
            << " in the mu(I, p) table " << file << nl
            << "    expected a number > 0 (the strain rate of the table's I"
            << " over OpenFOAM's; 0.5 for DEM cells)" << exit(FatalIOError);
    }
    const scalar given = regularisation_.strainRateFactor();
    if (inCoeffs && mag(given - inTable) > 1e-6*inTable)
    {
        FatalIOErrorInFunction(coeffs_)
            << "strainRateFactor " << given << " in " << coeffs_.name()
            << " contradicts strainRateFactor " << inTable
            << " of the mu(I, p) table " << file << nl
            << "    the table's I was computed with " << inTable
            << " x OpenFOAM's strain rate: leave the key out of "
            << coeffs_.name() << " (the table's is used) or give the same"
            << exit(FatalIOError);
    }
    strainRateFactor_ = inTable;
}


void Foam::viscosityModels::granularTable::checkStressRisesWithRate
(
    const fileName& file
)
{
    // At a given p, tau = mu p falls as the strain rate rises where mu falls with
    // I: there the table's local power-law index alpha = 1 - dln(mu)/dln(I) is
    // above 1, ill-posed as for granularPowerLaw (Eq. 2 with alpha > 1).
    label falling = 0;
    scalar worstAlpha = -GREAT;
    label worstRow = 0, worstColumn = 0;
    forAll(mu_, k)
    {
        for (label j = 0; j + 1 < lnI_.size(); ++j)
        {
            const scalar mu0 = mu_[k][j], mu1 = mu_[k][j+1];
            if (!(mu1 < mu0)) continue;
            ++falling;
            const scalar alpha =
                mu1 > 0 ? 1 - log(mu1/mu0)/(lnI_[j+1] - lnI_[j]) : GREAT;
            if (alpha > worstAlpha)
            {
                worstAlpha = alpha;
                worstRow = k;
                worstColumn = j;
            }
        }
    }
    if (falling == 0 || warnedSlope_) return;

    const label k = worstRow, j = worstColumn;
    WarningInFunction
        << "mu falls with I in " << falling << " of "
        << mu_.size()*(lnI_.size() - 1) << " steps of the mu(I, p) table "
        << file << " (steepest at p = " << p_[k] << " Pa, I from "
        << exp(lnI_[j]) << " to " << exp(lnI_[j+1]) << ": local alpha = "
        << worstAlpha << ")." << nl
        << "    There the shear stress falls as the strain rate rises, as for a"
        << " power law with alpha > 1 (Schwarze et al. 2013, Eq. 2): ill-posed"
        << " as a continuum model, a shear band narrows to one cell."
        << "  This warning is given once." << endl;
    warnedSlope_ = true;
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * * //

void Foam::viscosityModels::granularTable::readCoeffs()
{
    dP_ = dimensionedScalar("dP", dimLength, coeffs_);
    rhoP_ = dimensionedScalar("rhoP", dimDensity, coeffs_);
    c_ = dimensionedScalar("c", dimPressure, Zero, coeffs_);
    tableFile_ = coeffs_.lookupOrDefault<fileName>("file", "muTable");

    typedef granularRegularisation reg;
    reg::check(coeffs_, "dP", dP_.value(), dP_.value() > 0, "dP > 0 [m]");
    reg::check
    (
        coeffs_, "rhoP", rhoP_.value(), rhoP_.value() > 0, "rhoP > 0 [kg/m3]"
    );
    reg::check(coeffs_, "c", c_.value(), c_.value() >= 0, "c >= 0 [Pa]");

    readTable();
    warnedClamp_ = false;
}


Foam::scalar Foam::viscosityModels::granularTable::mu
(
    const scalar IInv,
    const scalar p,
    bool& clamped
) const
{
    // 1/I = 0 (p = 0) is I = inf: the largest I of the table
    const scalar lnI = IInv > 0 ? -log(IInv) : GREAT;

    label j, k;
    scalar wI, wp;
    locate(lnI_, lnI, j, wI, clamped);
    locate(p_, p, k, wp, clamped);

    const label j1 = min(j + 1, lnI_.size() - 1);
    const label k1 = min(k + 1, p_.size() - 1);

    return
        (1 - wp)*((1 - wI)*mu_[k][j] + wI*mu_[k][j1])
      + wp*((1 - wI)*mu_[k1][j] + wI*mu_[k1][j1]);
}


Foam::tmp<Foam::volScalarField>
Foam::viscosityModels::granularTable::calcNu() const
{
    const volScalarField gammaDot(regularisation_.gammaDot(strainRate()));
    const volScalarField pG(regularisation_.p());

    // 1/I, then replaced by mu(I, p) in place
    volScalarField mu
    (
        sqrt(pG/rhoP_)/(strainRateFactor_*gammaDot*dP_)
    );

    label nClamped = 0;
    auto evaluate = [&](scalarField& f, const scalarField& pf)
    {
        forAll(f, i)
        {
            bool clamped = false;
            f[i] = this->mu(f[i], pf[i], clamped);
            nClamped += clamped;
        }
    };

    evaluate(mu.primitiveFieldRef(), pG.primitiveField());
    volScalarField::Boundary& muBf = mu.boundaryFieldRef();
    forAll(muBf, patchi)
    {
        evaluate(muBf[patchi], pG.boundaryField()[patchi]);
    }

    if (!warnedClamp_ && returnReduce(nClamped, sumOp<label>()) > 0)
    {
        WarningInFunction
            << returnReduce(nClamped, sumOp<label>())
            << " cells/faces lie outside the mu(I, p) table " << tableFile_
            << " (I in [" << exp(lnI_.first()) << ", " << exp(lnI_.last())
            << "], p in [" << p_.first() << ", " << p_.last() << "] Pa):"
            << " mu is clamped to the table's edge there."
            << " This warning is given once." << endl;
        warnedClamp_ = true;
    }

    return regularisation_.nu((mu*pG + c_)/gammaDot);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::viscosityModels::granularTable::granularTable
(
    const word& name,
    const dictionary& viscosityProperties,
    const volVectorField& U,
    const surfaceScalarField& phi
)
:
    granularViscosityModel(typeName, name, viscosityProperties, U, phi),
    dP_("dP", dimLength, Zero),
    rhoP_("rhoP", dimDensity, Zero),
    c_("c", dimPressure, Zero),
    tableFile_("muTable"),
    strainRateFactor_(1),
    warnedClamp_(false),
    warnedNoFactor_(false),
    warnedSlope_(false)
{
    readCoeffs();
    correct();
}


// ************************************************************************* //
