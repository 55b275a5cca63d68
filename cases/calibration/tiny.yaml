# The calibration's test preset (ctest calibration.recoversKnownParameters,
# tests/calibration/calibrationTiny.sh; docs/calibration.md): the whole campaign at the
# smallest size, on a flow curve the chain itself made with known parameters (`truth`):
# the tiny DEM run (tiny.toml) at those parameters, carried to F35 + sodium silicate
# and through a coarse viscometer, is the "rheometer"; the campaign must find them again
# within the uncertainty it reports. Two factors, a full 2^2 with a centre; mu_r and theta
# held; the flow curves over 8.9-200 1/s. Not a result to quote.
# mu_C on a log scale over 0.01-0.16: the DEM material's friction rises steeply with mu_C
# from 0.01 and hardly moves above ~0.15 (on this ring K went 186 -> 434 -> 417-511 Pa s for
# mu_C = 0.02, 0.16, 0.3 at 4 kPa), so a linear surface over a wider box is wrong where it
# matters (docs/calibration.md, "Why a log scale for mu_C").
name: tiny

rheometer: truth
truth:
  mu_c: 0.07
  vb_nl: 41
target: cases/targets/F35_sodium_silicate.toml
pe: [4000, 8000]

dem:
  preset: cases/calibration/tiny.toml
  threads: 1
  surface_tension: match

factors:
  mu_c: {low: 0.01, high: 0.16, scale: log}
  vb_nl: {low: 20, high: 80}
fixed:
  mu_r: 0.0
  theta_deg: 0.0

design:
  type: factorial
  centre_points: 1

surrogate:
  terms: linear

# the rates where the tiny runs' I lies (their cells reach I ~ 2e-4 to 1.5e-2; F35's
# I = 0.5 gammadot d / sqrt(p/rho_P) is 5e-4 to 1.5e-2 over 8.9-200 1/s): below, the
# carried mu(I) is an extrapolation of the runs' scatter
viscometer:
  rates: [8.9, 42, 200]
  parameters:
    nr: 12
    nz: 12
    iterations: 600

powerlaw_fit: "--gammadot-min 8 --gammadot-max 200"
