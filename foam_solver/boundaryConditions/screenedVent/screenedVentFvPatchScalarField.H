/*---------------------------------------------------------------------------*\
    wetgran: boundary conditions for the core-box filling, OpenFOAM v1912
-------------------------------------------------------------------------------
License
    GPL-3.0-or-later, as the OpenFOAM libraries this code links.

Class
    Foam::screenedVentFvPatchScalarField

Group
    grpOutletBoundaryConditions

Description
    A screened core-box vent for interFoam's p_rgh: the screen passes the air
    with the pressure loss of screenPressureLoss.H and holds the sand.

    Air: the pressure on the vent face is the outside pressure p0 plus the
    screen's loss,

    \f[
        p_b = p_0 + \zeta\,\frac{\rho_a}{2}\left(\frac{u_n}{f\,\beta}\right)^2
        \mathrm{sign}(u_n), \qquad p_{rgh,b} = p_b - \rho_b\,g\cdot h_b
    \f]

    imposed implicitly as a Robin condition: the face velocity is eliminated
    with the discrete momentum balance of the pressure equation,
    u_n = u_H - r delta (p_rgh,b - p_rgh,c) (u_H the face's phiHbyA per area,
    r its rAUf, delta its deltaCoeff), so that with the linearised loss
    Delta p ~ offset + R u_n

    \f[
        w = \frac{1}{1 + R\,r\,\delta},\qquad
        p_{ref} = p_0 + \mathrm{offset} - \rho_b\,g\cdot h_b + R\,u_H
    \f]

    are the mixed condition's valueFraction and refValue (refGrad 0).  For
    R -> infinity this is the zero-flux condition, for R = 0 a fixed p0.

    Sand: beta = max(1 - alpha_c/alphaCovered, betaMin), alpha_c the sand
    fraction of the cell in front of the face, so a face covered by sand
    closes (R grows as 1/beta^2); alpha.sand on the vent is fixedValue 0: what
    passes the screen is air.  The face drains at most half the air of that
    cell in a time step (a resistance of at least the driving pressure over
    that velocity), so that the cell is not packed beyond alpha = 1.  So a box whose vents are covered by sand builds up pressure, and
    air that no open vent can reach stays as a pocket (the air is
    incompressible in interFoam).

    Outside the pressure equation (where phiHbyA and rAUf are not in the
    database) the condition is the explicit p0 + Delta p(u_n) of the present
    flux, a fixed value.

    \verbatim
    "vent.*"
    {
        type            screenedVent;
        p0              0;          // outside pressure [Pa], gauge
        openAreaFraction 0.2;       // f, in (0, 1]
        lossCoefficient 2.1;        // zeta, > 0 (Idelchik, see screenPressureLoss.H)
        rhoAir          1.2;        // [kg/m^3], > 0
        alpha           alpha.sand; // sand phase fraction (default)
        betaMin         1e-6;       // floor of beta, in (0, 0.1] (default)
        alphaCovered    0.9;        // covered at this alpha_c, in (0.5, 1] (default)
        uLin            1e-3;       // linearisation floor [m/s], > 0 (default)
        value           uniform 0;
    }
    \endverbatim

    with U pressureInletOutletVelocity and alpha.sand fixedValue 0 on the
    same patch.

SourceFiles
    screenedVentFvPatchScalarField.C

\*---------------------------------------------------------------------------*/

#ifndef screenedVentFvPatchScalarField_H
#define screenedVentFvPatchScalarField_H

#include "mixedFvPatchFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                 Class screenedVentFvPatchScalarField Declaration
\*---------------------------------------------------------------------------*/

class screenedVentFvPatchScalarField
:
    public mixedFvPatchScalarField
{
    // Private data

        //- Outside pressure [Pa]
        scalar p0_;

        //- Open-area fraction of the screen f
        scalar openAreaFraction_;

        //- Loss coefficient zeta, referred to the velocity in the openings
        scalar lossCoefficient_;

        //- Air density in the loss law [kg/m^3]
        scalar rhoAir_;

        //- Floor of the uncovered fraction beta
        scalar betaMin_;

        //- Sand fraction of the cell in front at which the vent is covered
        scalar alphaCovered_;

        //- Floor of the linearisation velocity [m/s]
        scalar uLin_;

        //- Names of the sand fraction, mixture density and flux fields
        word alphaName_;
        word rhoName_;
        word phiName_;


    // Private Member Functions

        //- Read and check the coefficients (constructor from dictionary)
        void readCoefficients(const dictionary& dict);

        //- rho_b g.h_b of the patch faces [Pa], as interFoam's p_rgh = p - rho gh
        tmp<scalarField> rhoGh() const;


public:

    //- Runtime type information
    TypeName("screenedVent");


    // Constructors

        //- Construct from patch and internal field
        screenedVentFvPatchScalarField
        (
            const fvPatch&,
            const DimensionedField<scalar, volMesh>&
        );

        //- Construct from patch, internal field and dictionary
        screenedVentFvPatchScalarField
        (
            const fvPatch&,
            const DimensionedField<scalar, volMesh>&,
            const dictionary&
        );

        //- Construct by mapping onto a new patch
        screenedVentFvPatchScalarField
        (
            const screenedVentFvPatchScalarField&,
            const fvPatch&,
            const DimensionedField<scalar, volMesh>&,
            const fvPatchFieldMapper&
        );

        //- Construct as copy
        screenedVentFvPatchScalarField
        (
            const screenedVentFvPatchScalarField&
        );

        //- Construct and return a clone
        virtual tmp<fvPatchScalarField> clone() const
        {
            return tmp<fvPatchScalarField>
            (
                new screenedVentFvPatchScalarField(*this)
            );
        }

        //- Construct as copy setting internal field reference
        screenedVentFvPatchScalarField
        (
            const screenedVentFvPatchScalarField&,
            const DimensionedField<scalar, volMesh>&
        );

        //- Construct and return a clone setting internal field reference
        virtual tmp<fvPatchScalarField> clone
        (
            const DimensionedField<scalar, volMesh>& iF
        ) const
        {
            return tmp<fvPatchScalarField>
            (
                new screenedVentFvPatchScalarField(*this, iF)
            );
        }


    // Member Functions

        //- Update the Robin coefficients from the flux and the sand in front
        virtual void updateCoeffs();

        //- Write
        virtual void write(Ostream&) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
