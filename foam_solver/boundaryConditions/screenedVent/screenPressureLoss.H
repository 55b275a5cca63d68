/*---------------------------------------------------------------------------*\
    wetgran: boundary conditions for the core-box filling, OpenFOAM v1912
-------------------------------------------------------------------------------
License
    GPL-3.0-or-later, as the OpenFOAM libraries this code links.

Namespace
    Foam::screenPressureLoss

Description
    The pressure loss of air through a vent screen (a perforated plate or the
    slotted nozzle of a core-box vent), the quadratic loss law of Idelchik,
    Handbook of Hydraulic Resistance (3rd ed., 1994), chapter 8:

    \f[
        \Delta p = \zeta\,\frac{\rho_a}{2}\left(\frac{u_n}{f\,\beta}\right)^2
        \mathrm{sign}(u_n)
    \f]

    u_n the velocity normal to the vent face (its volume flux per face area),
    f the open-area fraction of the screen, beta the fraction of the face not
    yet covered by sand (1 - alpha of the cell in front of it, so the air
    passes only through the part of the openings sand has not closed) and zeta
    the loss coefficient referred to the velocity in the openings,
    u_n/(f beta).  For a thin sharp-edged perforated plate Idelchik gives
    (Diagram 8-1, high Reynolds number, written from the formula as
    published) zeta = (0.707 (1 - f)^0.375 + 1 - f)^2, e.g. 2.10 at f = 0.2.

    The law is used linearised about the last face velocity u_0 (Newton:
    Delta p(u) ~ Delta p(u_0) + Delta p'(u_0)(u - u_0)), so that a boundary
    condition can impose it implicitly; the slope is floored at the velocity
    uLin, so that a vent at rest still resists (and a covered one closes).

SourceFiles
    screenedVentFvPatchScalarField.C (its only user)

\*---------------------------------------------------------------------------*/

#ifndef screenPressureLoss_H
#define screenPressureLoss_H

#include "scalar.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace screenPressureLoss
{

//- Coefficient a of Delta p = a u_n |u_n| [Pa s^2/m^2]
inline scalar coefficient
(
    const scalar zeta,
    const scalar rhoAir,
    const scalar openFraction,
    const scalar uncovered
)
{
    const scalar fb = openFraction*uncovered;
    return 0.5*zeta*rhoAir/(fb*fb);
}

//- Delta p at the face velocity u [Pa]
inline scalar pressureLoss(const scalar a, const scalar u)
{
    return a*u*mag(u);
}

//- The slope d(Delta p)/du of the linearisation about u0, floored at uLin
//  [Pa s/m]
inline scalar resistance(const scalar a, const scalar u0, const scalar uLin)
{
    return 2*a*max(mag(u0), uLin);
}

//- The offset of the linearisation: Delta p ~ offset + resistance u [Pa]
inline scalar offset(const scalar a, const scalar u0, const scalar uLin)
{
    return pressureLoss(a, u0) - resistance(a, u0, uLin)*u0;
}

} // End namespace screenPressureLoss
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
