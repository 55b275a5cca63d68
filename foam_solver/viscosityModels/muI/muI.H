/*---------------------------------------------------------------------------*\
    wetgran: granular viscosity models for OpenFOAM v1912
-------------------------------------------------------------------------------
License
    GPL-3.0-or-later, as the OpenFOAM libraries this code links.

Class
    Foam::viscosityModels::muI

Description
    The local mu(I) rheology with cohesion (Jop, Forterre & Pouliquen 2006;
    the cohesive form of Schwarze et al. 2013, |tau| = mu p + c):

    \f[
        \nu = \frac{\mu(I)\,p_G + c}{\rho\,\dot\gamma},\qquad
        \mu(I) = \mu_s + \frac{\mu_2 - \mu_s}{I_0/I + 1},\qquad
        I = \frac{f\,\dot\gamma\,d_P}{\sqrt{p_G/\rho_P}}
    \f]

    with p_G the absolute, floored pressure in Pa, gammaDot the floored strain
    rate, f the strainRateFactor and rho the bulk density (see
    granularRegularisation).  nu is clamped to [nuMin, nuMax].  I is never
    formed: the law is evaluated in 1/I, which is finite for p_G = 0 (where
    mu = mu2), so nu is finite for every p and U.

    Optional partial regularisation of Barker & Gray (2017): below I_N, where
    the mu(I) rheology is ill-posed (Barker et al. 2015: ill-posed where
    4Q^2 - 4Q + mu^2 (1 - Q/2) > 0, Q = I mu'/mu), mu is replaced by
    \f[
        \mu(I) = \sqrt{\frac{a}{\ln(A/I)}},\quad
        a = \frac{\mu_N^3}{2 I_N \mu'_N},\quad
        A = I_N \exp\left(\frac{\mu_N}{2 I_N \mu'_N}\right),
    \f]
    continuous in mu and mu' at I_N.  I_N is the lower root of the criterion,
    or the key IN.

    \verbatim
    muICoeffs
    {
        // the flow rule, as rheology/ writes it (#include "flowRule")
        muS         0.38;
        mu2         0.64;
        I0          0.28;
        c           c [1 -1 -2 0 0 0 0] 5;           // cohesion [Pa]
        dP          dP [0 1 0 0 0 0 0] 1.8e-4;       // grain diameter
        rhoP        rhoP [1 -3 0 0 0 0 0] 2650;      // density in I

        // the case's regularisation (granularRegularisation)
        rho         rho [1 -3 0 0 0 0 0] 1400;
        pRef        pRef [1 -1 -2 0 0 0 0] 4000;
        pMin        pMin [1 -1 -2 0 0 0 0] 10;
        gammaDotMin gammaDotMin [0 0 -1 0 0 0 0] 1e-3;
        nuMax       nuMax [0 2 -1 0 0 0 0] 1e3;

        partialRegularisation  false;   // Barker & Gray (2017)
        // IN        1e-3;              // default: from the criterion
    }
    \endverbatim

SourceFiles
    muI.C

\*---------------------------------------------------------------------------*/

#ifndef viscosityModels_muI_H
#define viscosityModels_muI_H

#include "granularViscosityModel.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityModels
{

/*---------------------------------------------------------------------------*\
                            Class muI Declaration
\*---------------------------------------------------------------------------*/

class muI
:
    public granularViscosityModel
{
    // Private data

        dimensionedScalar muS_;
        dimensionedScalar mu2_;
        dimensionedScalar I0_;
        dimensionedScalar c_;
        dimensionedScalar dP_;
        dimensionedScalar rhoP_;

        Switch partialRegularisation_;

        //- Lower bound of well-posedness, and the constants a, A below it
        scalar IN_;
        scalar a_;
        scalar A_;


    // Private Member Functions

        //- Jop et al. mu(I) and its derivative
        scalar muJop(const scalar I) const;
        scalar dMuJop(const scalar I) const;

        //- Barker et al. (2015) criterion, > 0 where ill-posed
        scalar illPosedness(const scalar I) const;

        //- Lower root of illPosedness, the I_N of Barker & Gray (2017)
        scalar lowerWellPosedI() const;


protected:

    // Protected Member Functions

        //- Read and check the coefficients (constructor and read())
        virtual void readCoeffs();

        //- Calculate and return the laminar viscosity
        virtual tmp<volScalarField> calcNu() const;


public:

    //- Runtime type information
    TypeName("muI");


    // Constructors

        //- Construct from components
        muI
        (
            const word& name,
            const dictionary& viscosityProperties,
            const volVectorField& U,
            const surfaceScalarField& phi
        );


    //- Destructor
    virtual ~muI() = default;


    // Member Functions

        //- Friction coefficient at 1/I (finite for 1/I = 0, i.e. p = 0)
        scalar muOfInverseI(const scalar IInv) const;

        //- I_N of the partial regularisation (0 when not used)
        scalar IN() const
        {
            return partialRegularisation_ ? IN_ : 0;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace viscosityModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
