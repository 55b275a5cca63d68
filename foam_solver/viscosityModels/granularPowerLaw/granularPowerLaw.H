/*---------------------------------------------------------------------------*\
    wetgran: granular viscosity models for OpenFOAM v1912
-------------------------------------------------------------------------------
License
    GPL-3.0-or-later, as the OpenFOAM libraries this code links.

Class
    Foam::viscosityModels::granularPowerLaw

Description
    The apparent-viscosity power law of Schwarze et al. (2013), Eq. 2 and
    Table 1, with the units made explicit by a reference rate:

    \f[
        \eta = K \left(\frac{f\,\dot\gamma}{\dot\gamma_{ref}}\right)^{-\alpha},
        \qquad \nu = \frac{f\,\eta}{\rho}
    \f]

    or, with \c variable \c I, in the inertial number (the paper's Fig. 3,
    eta ~ I^-alpha):

    \f[
        \eta = K \left(\frac{I}{I_{ref}}\right)^{-\alpha},\qquad
        I = \frac{f\,\dot\gamma\,d_P}{\sqrt{p_G/\rho_P}}
    \f]

    gammaDot is the floored strain rate, f the strainRateFactor (the rule's
    |tau| = eta f gammaDot is kept), p_G the floored pressure in Pa and rho
    the bulk density (see granularRegularisation); nu is clamped to
    [nuMin, nuMax].  With K the eta at gammaDotRef = 1/s, K and alpha are
    the paper's Table 1 numbers.  The I form is evaluated in 1/I, finite for
    p_G = 0.  alpha = 1 - n for a power-law fluid of index n.

    alpha > 1 (Table 1 has 1.07-1.11) makes the shear stress eta gammaDot fall
    as the rate rises, which is ill-posed as a continuum model (shear bands
    narrow to one cell): the model says so once, when it reads alpha.

    \verbatim
    granularPowerLawCoeffs
    {
        K           K [1 -1 -1 0 0 0 0] 2084;
        alpha       0.90;
        gammaDotRef gammaDotRef [0 0 -1 0 0 0 0] 1;

        variable    gammaDot;       // or I: needs IRef, dP, rhoP, pressure keys
        rho         rho [1 -3 0 0 0 0 0] 1400;
        gammaDotMin gammaDotMin [0 0 -1 0 0 0 0] 1e-3;
        nuMax       nuMax [0 2 -1 0 0 0 0] 1e3;
    }
    \endverbatim

SourceFiles
    granularPowerLaw.C

\*---------------------------------------------------------------------------*/

#ifndef viscosityModels_granularPowerLaw_H
#define viscosityModels_granularPowerLaw_H

#include "granularViscosityModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityModels
{

/*---------------------------------------------------------------------------*\
                      Class granularPowerLaw Declaration
\*---------------------------------------------------------------------------*/

class granularPowerLaw
:
    public granularViscosityModel
{
    // Private data

        dimensionedScalar K_;
        dimensionedScalar alpha_;
        dimensionedScalar gammaDotRef_;

        //- Power law in I instead of gammaDot
        bool inI_;
        dimensionedScalar IRef_;
        dimensionedScalar dP_;
        dimensionedScalar rhoP_;

        //- Warned that alpha > 1 (once per run)
        bool warnedAlpha_;


protected:

    // Protected Member Functions

        //- Read and check the coefficients (constructor and read())
        virtual void readCoeffs();

        //- Calculate and return the laminar viscosity
        virtual tmp<volScalarField> calcNu() const;


public:

    //- Runtime type information
    TypeName("granularPowerLaw");


    // Constructors

        //- Construct from components
        granularPowerLaw
        (
            const word& name,
            const dictionary& viscosityProperties,
            const volVectorField& U,
            const surfaceScalarField& phi
        );


    //- Destructor
    virtual ~granularPowerLaw() = default;


    // Member Functions
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace viscosityModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
