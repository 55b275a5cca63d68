/*---------------------------------------------------------------------------*\
    wetgran: granular viscosity models for OpenFOAM v1912
-------------------------------------------------------------------------------
License
    GPL-3.0-or-later, as the OpenFOAM libraries this code links.

Class
    Foam::viscosityModels::granularTable

Description
    The friction coefficient mu = |tau|/p tabulated over (I, p) from the DEM
    cells (the muTable that rheology/ writes, docs/file-formats.md):

    \f[
        \nu = \frac{\mu(I, p_G)\,p_G + c}{\rho\,\dot\gamma},\qquad
        I = \frac{f\,\dot\gamma\,d_P}{\sqrt{p_G/\rho_P}}
    \f]

    mu is interpolated bilinearly in (ln I, p) (the I bins span decades) and
    clamped to the table's edge outside it; the first time a cell falls
    outside, a warning says how many and where (once per run).  c, default 0,
    adds a cohesion the table does not hold (the DEM's mu already includes
    it).  gammaDot, p_G, f and rho as in granularRegularisation.

    The table file: I ( ... ) increasing and > 0, p ( ... ) increasing [Pa],
    mu ( ( ... ) ... ) one row per p, each over I.

    \verbatim
    granularTableCoeffs
    {
        file        "muTable";          // relative to constant/
        dP          dP [0 1 0 0 0 0 0] 1.8e-4;
        rhoP        rhoP [1 -3 0 0 0 0 0] 2650;
        // c        c [1 -1 -2 0 0 0 0] 0;

        rho         rho [1 -3 0 0 0 0 0] 1400;
        gammaDotMin gammaDotMin [0 0 -1 0 0 0 0] 1e-3;
        nuMax       nuMax [0 2 -1 0 0 0 0] 1e3;
    }
    \endverbatim

SourceFiles
    granularTable.C

\*---------------------------------------------------------------------------*/

#ifndef viscosityModels_granularTable_H
#define viscosityModels_granularTable_H

#include "granularViscosityModel.H"
#include "scalarList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace viscosityModels
{

/*---------------------------------------------------------------------------*\
                       Class granularTable Declaration
\*---------------------------------------------------------------------------*/

class granularTable
:
    public granularViscosityModel
{
    // Private data

        dimensionedScalar dP_;
        dimensionedScalar rhoP_;
        dimensionedScalar c_;

        //- The table file, as read
        fileName tableFile_;

        //- ln I of the columns, p [Pa] of the rows, mu[row][column]
        scalarList lnI_;
        scalarList p_;
        List<scalarList> mu_;

        //- Warned about points outside the table
        mutable bool warnedClamp_;


    // Private Member Functions

        //- Read and check the table file
        void readTable();

        //- Index and weight of x in the increasing list xs (clamped)
        static void locate
        (
            const scalarList& xs,
            const scalar x,
            label& i,
            scalar& w,
            bool& clamped
        );


protected:

    // Protected Member Functions

        //- Read and check the coefficients (constructor and read())
        virtual void readCoeffs();

        //- Calculate and return the laminar viscosity
        virtual tmp<volScalarField> calcNu() const;


public:

    //- Runtime type information
    TypeName("granularTable");


    // Constructors

        //- Construct from components
        granularTable
        (
            const word& name,
            const dictionary& viscosityProperties,
            const volVectorField& U,
            const surfaceScalarField& phi
        );


    //- Destructor
    virtual ~granularTable() = default;


    // Member Functions

        //- Interpolated mu at 1/I and p [Pa]; clamped set where outside
        scalar mu(const scalar IInv, const scalar p, bool& clamped) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace viscosityModels
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
