/*---------------------------------------------------------------------------*\
    wetgran: boundary conditions for the core-box filling, OpenFOAM v1912
-------------------------------------------------------------------------------
License
    GPL-3.0-or-later, as the OpenFOAM libraries this code links.

\*---------------------------------------------------------------------------*/

#include "screenedVentFvPatchScalarField.H"
#include "screenPressureLoss.H"
#include "addToRunTimeSelectionTable.H"
#include "fvPatchFieldMapper.H"
#include "volFields.H"
#include "surfaceFields.H"
#include "gravityMeshObject.H"
#include "uniformDimensionedFields.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

namespace Foam
{
namespace
{

// A bad coefficient stops the solver, naming the file, the patch and the key
void checkRange
(
    const dictionary& dict,
    const word& patchName,
    const word& key,
    const scalar value,
    const scalar lo,
    const scalar hi,
    const char* allowed
)
{
    if (!(value > lo && value <= hi))
    {
        FatalIOErrorInFunction(dict)
            << "Bad entry " << key << " = " << value << " of the screenedVent"
            << " condition on patch " << patchName << " in " << dict.name()
            << nl << "    allowed: " << allowed << nl << exit(FatalIOError);
    }
}

} // End anonymous namespace
} // End namespace Foam


void Foam::screenedVentFvPatchScalarField::readCoefficients
(
    const dictionary& dict
)
{
    const word& name = patch().name();
    p0_ = dict.lookupOrDefault<scalar>("p0", 0);
    openAreaFraction_ = dict.get<scalar>("openAreaFraction");
    lossCoefficient_ = dict.get<scalar>("lossCoefficient");
    rhoAir_ = dict.get<scalar>("rhoAir");
    betaMin_ = dict.lookupOrDefault<scalar>("betaMin", 1e-6);
    alphaCovered_ = dict.lookupOrDefault<scalar>("alphaCovered", 0.9);
    uLin_ = dict.lookupOrDefault<scalar>("uLin", 1e-3);
    alphaName_ = dict.lookupOrDefault<word>("alpha", "alpha.sand");
    rhoName_ = dict.lookupOrDefault<word>("rho", "rho");
    phiName_ = dict.lookupOrDefault<word>("phi", "phi");

    checkRange
    (
        dict, name, "openAreaFraction", openAreaFraction_, 0, 1,
        "0 < openAreaFraction <= 1 (open area of the screen / vent area)"
    );
    checkRange
    (
        dict, name, "lossCoefficient", lossCoefficient_, 0, GREAT,
        "lossCoefficient > 0 (zeta, referred to the velocity in the openings)"
    );
    checkRange(dict, name, "rhoAir", rhoAir_, 0, GREAT, "rhoAir > 0 [kg/m^3]");
    checkRange
    (
        dict, name, "betaMin", betaMin_, 0, 0.1,
        "0 < betaMin <= 0.1 (the least uncovered fraction of a vent)"
    );
    checkRange(dict, name, "uLin", uLin_, 0, 1, "0 < uLin <= 1 [m/s]");
    checkRange
    (
        dict, name, "alphaCovered", alphaCovered_, 0.5, 1,
        "0.5 < alphaCovered <= 1 (the sand fraction at which a vent is covered)"
    );
}


Foam::tmp<Foam::scalarField>
Foam::screenedVentFvPatchScalarField::rhoGh() const
{
    const scalarField& rhob =
        patch().lookupPatchField<volScalarField, scalar>(rhoName_);

    const uniformDimensionedVectorField& g =
        meshObjects::gravity::New(db().time());

    // interFoam's gh = g.(x - hRef (the direction of g)), as in readhRef.H
    scalar ghRef = 0;
    if (mag(g.value()) > SMALL && db().foundObject<uniformDimensionedScalarField>("hRef"))
    {
        const scalar hRef =
            db().lookupObject<uniformDimensionedScalarField>("hRef").value();
        ghRef = g.value() & (cmptMag(g.value())/mag(g.value()))*hRef;
    }

    return rhob*((g.value() & patch().Cf()) - ghRef);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::screenedVentFvPatchScalarField::screenedVentFvPatchScalarField
(
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF
)
:
    mixedFvPatchScalarField(p, iF),
    p0_(0),
    openAreaFraction_(1),
    lossCoefficient_(1),
    rhoAir_(1.2),
    betaMin_(1e-6),
    alphaCovered_(0.9),
    uLin_(1e-3),
    alphaName_("alpha.sand"),
    rhoName_("rho"),
    phiName_("phi")
{
    refValue() = Zero;
    refGrad() = Zero;
    valueFraction() = 1;
}


Foam::screenedVentFvPatchScalarField::screenedVentFvPatchScalarField
(
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF,
    const dictionary& dict
)
:
    mixedFvPatchScalarField(p, iF)
{
    readCoefficients(dict);

    refGrad() = Zero;
    valueFraction() = 1;
    if (dict.found("value"))
    {
        fvPatchScalarField::operator=(scalarField("value", dict, p.size()));
    }
    else
    {
        fvPatchScalarField::operator=(p0_);
    }
    refValue() = *this;
}


Foam::screenedVentFvPatchScalarField::screenedVentFvPatchScalarField
(
    const screenedVentFvPatchScalarField& ptf,
    const fvPatch& p,
    const DimensionedField<scalar, volMesh>& iF,
    const fvPatchFieldMapper& mapper
)
:
    mixedFvPatchScalarField(ptf, p, iF, mapper),
    p0_(ptf.p0_),
    openAreaFraction_(ptf.openAreaFraction_),
    lossCoefficient_(ptf.lossCoefficient_),
    rhoAir_(ptf.rhoAir_),
    betaMin_(ptf.betaMin_),
    alphaCovered_(ptf.alphaCovered_),
    uLin_(ptf.uLin_),
    alphaName_(ptf.alphaName_),
    rhoName_(ptf.rhoName_),
    phiName_(ptf.phiName_)
{}


Foam::screenedVentFvPatchScalarField::screenedVentFvPatchScalarField
(
    const screenedVentFvPatchScalarField& ptf
)
:
    mixedFvPatchScalarField(ptf),
    p0_(ptf.p0_),
    openAreaFraction_(ptf.openAreaFraction_),
    lossCoefficient_(ptf.lossCoefficient_),
    rhoAir_(ptf.rhoAir_),
    betaMin_(ptf.betaMin_),
    alphaCovered_(ptf.alphaCovered_),
    uLin_(ptf.uLin_),
    alphaName_(ptf.alphaName_),
    rhoName_(ptf.rhoName_),
    phiName_(ptf.phiName_)
{}


Foam::screenedVentFvPatchScalarField::screenedVentFvPatchScalarField
(
    const screenedVentFvPatchScalarField& ptf,
    const DimensionedField<scalar, volMesh>& iF
)
:
    mixedFvPatchScalarField(ptf, iF),
    p0_(ptf.p0_),
    openAreaFraction_(ptf.openAreaFraction_),
    lossCoefficient_(ptf.lossCoefficient_),
    rhoAir_(ptf.rhoAir_),
    betaMin_(ptf.betaMin_),
    alphaCovered_(ptf.alphaCovered_),
    uLin_(ptf.uLin_),
    alphaName_(ptf.alphaName_),
    rhoName_(ptf.rhoName_),
    phiName_(ptf.phiName_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::screenedVentFvPatchScalarField::updateCoeffs()
{
    if (updated())
    {
        return;
    }

    const scalarField& magSf = patch().magSf();
    const scalarField u0
    (
        patch().lookupPatchField<surfaceScalarField, scalar>(phiName_)/magSf
    );
    const scalarField alphac
    (
        patch().lookupPatchField<volScalarField, scalar>(alphaName_)
       .patchInternalField()
    );
    const scalarField rhoGhb(rhoGh());

    // During interFoam's pressure equation the momentum balance of the face
    // is in the database: impose the loss implicitly (Robin)
    const bool implicit =
        db().foundObject<surfaceScalarField>("phiHbyA")
     && db().foundObject<surfaceScalarField>("rAUf");
    scalarField uH(size(), Zero);
    scalarField rDelta(size(), Zero);
    if (implicit)
    {
        const label patchi = patch().index();
        uH = db().lookupObject<surfaceScalarField>("phiHbyA")
            .boundaryField()[patchi]/magSf;
        rDelta = db().lookupObject<surfaceScalarField>("rAUf")
            .boundaryField()[patchi]*patch().deltaCoeffs();
    }

    // The air a face may drain in one time step is the air of the cell in
    // front of it: the screen passes air only, so draining more would pack the
    // cell beyond alpha = 1.  The face velocity is kept below half of that
    // (uDrain) by a resistance of at least the driving pressure over uDrain.
    const fvMesh& mesh = patch().boundaryMesh().mesh();
    const labelUList& cells = patch().faceCells();
    const scalar deltaT = db().time().deltaTValue();
    const scalarField pc(patchInternalField());

    scalarField& w = valueFraction();
    scalarField& pRef = refValue();
    forAll(*this, facei)
    {
        const scalar beta = max(1 - alphac[facei]/alphaCovered_, betaMin_);
        const scalar a = screenPressureLoss::coefficient
        (
            lossCoefficient_, rhoAir_, openAreaFraction_, beta
        );
        if (implicit)
        {
            const scalar uDrain =
                0.5*beta*mesh.V()[cells[facei]]/(magSf[facei]*deltaT);
            const scalar drive = mag(pc[facei] - (p0_ - rhoGhb[facei]));
            const scalar Rscreen =
                screenPressureLoss::resistance(a, u0[facei], uLin_);
            const bool drainLimited = drive > Rscreen*uDrain;
            const scalar R = drainLimited ? drive/uDrain : Rscreen;
            const scalar dp0 =
                drainLimited
              ? 0
              : screenPressureLoss::offset(a, u0[facei], uLin_);
            w[facei] = 1/(1 + R*rDelta[facei]);
            pRef[facei] = p0_ + dp0 - rhoGhb[facei] + R*uH[facei];
        }
        else
        {
            w[facei] = 1;
            pRef[facei] =
                p0_ + screenPressureLoss::pressureLoss(a, u0[facei])
              - rhoGhb[facei];
        }
    }
    refGrad() = Zero;

    mixedFvPatchScalarField::updateCoeffs();
}


void Foam::screenedVentFvPatchScalarField::write(Ostream& os) const
{
    fvPatchScalarField::write(os);
    os.writeEntry("p0", p0_);
    os.writeEntry("openAreaFraction", openAreaFraction_);
    os.writeEntry("lossCoefficient", lossCoefficient_);
    os.writeEntry("rhoAir", rhoAir_);
    os.writeEntry("betaMin", betaMin_);
    os.writeEntry("uLin", uLin_);
    os.writeEntry("alphaCovered", alphaCovered_);
    os.writeEntryIfDifferent<word>("alpha", "alpha.sand", alphaName_);
    os.writeEntryIfDifferent<word>("rho", "rho", rhoName_);
    os.writeEntryIfDifferent<word>("phi", "phi", phiName_);
    writeEntry("value", os);
}


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
    makePatchTypeField
    (
        fvPatchScalarField,
        screenedVentFvPatchScalarField
    );
}

// ************************************************************************* //
