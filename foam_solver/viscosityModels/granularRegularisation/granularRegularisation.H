/*---------------------------------------------------------------------------*\
    wetgran: granular viscosity models for OpenFOAM v1912
-------------------------------------------------------------------------------
License
    GPL-3.0-or-later, as the OpenFOAM libraries this code links.

Class
    Foam::granularRegularisation

Description
    The inputs every granular flow rule needs, made safe: the pressure in Pa,
    the strain rate, the bulk density and the bounds of the viscosity.  Read
    from the model's \<typeName\>Coeffs sub-dictionary.

    Pressure: the solver's field \c pName (default \c p) is looked up in the
    registry.  Its dimensions decide how it is read:
    \verbatim
        p in Pa (interFoam: p = p_rgh + rho g h)  ->  p_abs = p + pRef
        p kinematic [m2/s2] (simpleFoam etc.)     ->  p_abs = rho p + pRef
        p_abs += rho g & (x - hydrostaticRef)       (only where g is given)
        pG = max(p_abs, pMin)
    \endverbatim
    \c pRef is the absolute pressure level of the case (for example the
    confining pressure: incompressible solvers fix p only up to a constant),
    \c pMin the pressure floor.  \c g adds the hydrostatic pressure of the
    bulk that a solver without gravity (simpleFoam) does not compute, zero at
    the point \c hydrostaticRef (the free surface or the top ring); leave it
    out where p already holds it (interFoam).  Before the solver has registered p (interFoam
    builds p after its mixture) the pressure is pRef.  \c pName \c none uses
    no solver field at all: pG = max(pRef + rho g & (x - hydrostaticRef), pMin),
    the overburden of the bulk, for a solver whose p also carries a pressure the
    grains do not feel (the air's in a pressure-driven shot: Terzaghi's effective
    stress, total minus pore pressure).

    Strain rate: gammaDot = max(sqrt(2)|symm(grad U)|, gammaDotMin), OpenFOAM's
    strain rate, which is dU/dy in simple shear and U_i/b in a narrow Couette
    gap.  A flow rule fitted with a different definition of the strain rate
    (the paper's Eq. 16 is half of it) names the ratio in \c strainRateFactor:
    the rule is evaluated at strainRateFactor*gammaDot.

    Viscosity: nu = clamp(eta/rho, nuMin, nuMax).

    \table
        Property          | Description                    | Required | Default
        rho               | bulk density [kg/m3]           | no (*)   |
        pName             | name of the pressure field     | no       | p
        pRef              | absolute pressure level [Pa]   | no       | 0
        pMin              | pressure floor [Pa]            | no       | 0
        gammaDotMin       | minimum strain rate [1/s]      | yes      |
        strainRateFactor  | rule's rate / OpenFOAM's rate  | no       | 1
        nuMin             | minimum viscosity [m2/s]       | no       | 0
        nuMax             | maximum viscosity [m2/s]       | yes      |
        g                 | gravity for p_abs [m/s2]       | no       | (0 0 0)
        hydrostaticRef    | where that part is zero [m]    | no       | (0 0 0)
    \endtable
    (*) if absent, the \c rho of the enclosing phase dictionary (interFoam's
    transportProperties) is used.

SourceFiles
    granularRegularisation.C

\*---------------------------------------------------------------------------*/

#ifndef granularRegularisation_H
#define granularRegularisation_H

#include "dimensionedScalar.H"
#include "volFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                   Class granularRegularisation Declaration
\*---------------------------------------------------------------------------*/

class granularRegularisation
{
    // Private data

        //- The velocity, whose mesh and registry hold the pressure
        const volVectorField& U_;

        word pName_;
        dimensionedScalar rho_;
        dimensionedScalar pRef_;
        dimensionedScalar pMin_;
        dimensionedVector g_;
        dimensionedVector hydrostaticRef_;
        dimensionedScalar gammaDotMin_;
        scalar strainRateFactor_;
        dimensionedScalar nuMin_;
        dimensionedScalar nuMax_;

        //- Said once that p is not registered yet
        mutable bool warnedNoPressure_;


public:

    // Constructors

        //- Construct from the model's coefficients and the phase dictionary
        granularRegularisation
        (
            const dictionary& coeffs,
            const dictionary& viscosityProperties,
            const volVectorField& U
        );


    // Member Functions

        //- Re-read the same keys as the constructor
        void read
        (
            const dictionary& coeffs,
            const dictionary& viscosityProperties
        );

        //- Bulk density, converting eta to nu
        const dimensionedScalar& rho() const
        {
            return rho_;
        }

        //- Strain rate factor of the flow rule
        scalar strainRateFactor() const
        {
            return strainRateFactor_;
        }

        //- Absolute pressure [Pa], floored at pMin
        tmp<volScalarField> p() const;

        //- Strain rate [1/s], floored at gammaDotMin (OpenFOAM's definition)
        tmp<volScalarField> gammaDot(const volScalarField& strainRate) const;

        //- nu = eta/rho clamped to [nuMin, nuMax]
        tmp<volScalarField> nu(const volScalarField& eta) const;


    // Checks shared by the models

        //- FatalIOError naming the dictionary and key unless ok
        static void check
        (
            const dictionary& dict,
            const word& key,
            const scalar value,
            const bool ok,
            const char* allowed
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
