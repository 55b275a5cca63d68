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
    it).  gammaDot, p_G and rho as in granularRegularisation; f below.

    The table file: I ( ... ) increasing and > 0, p ( ... ) increasing [Pa],
    mu ( ( ... ) ... ) one row per p, each over I, and strainRateFactor f, the
    strain rate of the table's I over OpenFOAM's (0.5 for DEM cells: paper
    Eq. 16 has the 1/2), which wetgran-fit table writes.  The table's f is
    used; a strainRateFactor in the coefficients must equal it (it is an error
    otherwise) and is used only for a table without one (default 1, with a
    warning).  Where mu falls with I at a given p (the shear stress falls with
    the rate: ill-posed, as a power law with alpha > 1) a warning says so once.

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

        //- The strain rate of the table's I over OpenFOAM's
        scalar strainRateFactor_;

        //- Warned about points outside the table
        mutable bool warnedClamp_;

        //- Warned that no strainRateFactor was given; that mu falls with I
        bool warnedNoFactor_;
        bool warnedSlope_;


    // Private Member Functions

        //- Read and check the table file
        void readTable();

        //- The table's strainRateFactor, checked against the coefficients'
        void readStrainRateFactor(const dictionary& table, const fileName& file);

        //- Warn (once) where mu falls with I
        void checkStressRisesWithRate(const fileName& file);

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
