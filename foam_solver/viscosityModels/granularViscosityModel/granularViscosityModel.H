/*---------------------------------------------------------------------------*\
    wetgran: granular viscosity models for OpenFOAM v1912
-------------------------------------------------------------------------------
License
    GPL-3.0-or-later, as the OpenFOAM libraries this code links.

Class
    Foam::viscosityModels::granularViscosityModel

Description
    Abstract base of the granular laws (muI, granularPowerLaw, granularTable):
    holds the \<typeName\>Coeffs sub-dictionary, the shared regularisation
    (granularRegularisation: pressure, strain rate, density, bounds) and the
    viscosity field, and implements the viscosityModel interface.  A law
    supplies calcNu() and readCoeffs(); the constructor and read() both call
    readCoeffs(), so they read the same keys.

SourceFiles
    granularViscosityModel.C

\*---------------------------------------------------------------------------*/

#ifndef viscosityModels_granularViscosityModel_H
#define viscosityModels_granularViscosityModel_H

#include "viscosityModel.H"
#include "dimensionedScalar.H"
#include "volFields.H"
#include "granularRegularisation.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityModels
{

/*---------------------------------------------------------------------------*\
                  Class granularViscosityModel Declaration
\*---------------------------------------------------------------------------*/

class granularViscosityModel
:
    public viscosityModel
{
protected:

    // Protected data

        //- The law's coefficients, \<typeName\>Coeffs
        dictionary coeffs_;

        //- Pressure, strain rate, density and bounds
        granularRegularisation regularisation_;

        volScalarField nu_;


    // Protected Member Functions

        //- Read and check the law's own coefficients from coeffs_
        virtual void readCoeffs() = 0;

        //- Calculate and return the laminar viscosity
        virtual tmp<volScalarField> calcNu() const = 0;


public:

    // Constructors

        //- Construct from components; the law's constructor then calls
        //- readCoeffs() and correct()
        granularViscosityModel
        (
            const word& lawName,
            const word& name,
            const dictionary& viscosityProperties,
            const volVectorField& U,
            const surfaceScalarField& phi
        );


    //- Destructor
    virtual ~granularViscosityModel() = default;


    // Member Functions

        //- Return the laminar viscosity
        virtual tmp<volScalarField> nu() const
        {
            return nu_;
        }

        //- Return the laminar viscosity for patch
        virtual tmp<scalarField> nu(const label patchi) const
        {
            return nu_.boundaryField()[patchi];
        }

        //- Correct the laminar viscosity
        virtual void correct()
        {
            nu_ = calcNu();
        }

        //- Read transportProperties dictionary
        virtual bool read(const dictionary& viscosityProperties);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace viscosityModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
