# The calibration campaign of F35 + sodium silicate, m_SS/m_F = 0.02 (issue 16;
# workflow/calibration.smk, docs/calibration.md): which DEM parameters make the quick
# lid geometry's material flow, carried through the Couette viscometer, like the
# rheometer's curves at 4 and 8 kPa (cases/rheometer/F35_sodium_silicate_2pct.csv,
# synthetic from the paper's Table 1).
#
#   nice -n 10 snakemake -s workflow/calibration.smk --cores 2 --config preset=cases/calibration/F35_sodium_silicate.yaml
name: F35_sodium_silicate

rheometer: cases/rheometer/F35_sodium_silicate_2pct.csv
target: cases/targets/F35_sodium_silicate.toml
# p_e levels of the DEM runs and of the viscometer [Pa]; empty: the rheometer CSV's levels
pe: []

dem:
  preset: cases/calibration/lid_fast_short.toml
  threads: 1
  # match: the DEM liquid's surface tension is set so that the DEM's Bond number
  # Bo = F_c / (p d^2) equals the target's at every p_e (F_c = 2 pi R gamma cos theta):
  # the carry then needs no extrapolation in Bo (docs/calibration.md). A number: that
  # surface tension [N/m] for every run.
  surface_tension: match

# The DEM parameters varied, coded -1 (low) to +1 (high). mu_c: sliding friction
# (the paper's 0.01 gives mu_m ~ 0.1-0.14; the rheometer asks for |tau|/p ~ 0.3-0.5);
# mu_r: rolling friction coefficient (angular grains; its spring k_r = k_t);
# vb_nl: bridge volume (V_b/R^3 = vb_nl/1000 for the 2 mm grains; the target's
# m_SS/m_F = 0.02 over 6 bridges gives V_b/R^3 = 0.049); theta_deg: contact angle.
# mu_c on a log scale: the DEM material's friction rises steeply from mu_C = 0.01 and
# hardly moves above ~0.15 (docs/calibration.md, "Why a log scale for mu_C"); its centre
# is 0.2. mu_r up to 0.4: the level of the measured curves lies beyond mu_r = 0.2 (the
# first campaign, with mu_c 0.1-0.5 linear and mu_r 0-0.2, ended on that edge).
factors:
  mu_c: {low: 0.05, high: 0.8, scale: log}
  mu_r: {low: 0.0, high: 0.4}
  vb_nl: {low: 20, high: 80}
  theta_deg: {low: 0, high: 30}

# The budget's design: five of the eight corners of the 2^(4-1) half fraction
# (I = x1 x2 x3 x4) and the centre, 6 points x 2 p_e = 12 DEM runs. The whole half
# fraction (design.type fractional_factorial) is 18 runs, about 2 h here at 12-13 min per
# run (two side by side, nice 10, on 2 cores shared with other work); the five are a
# D-optimal subset of its corners for the linear surface with the centre
# (det X^T X = 1536, the largest any five of them reach; the first such subset in the
# half fraction's order that holds the three corners the campaign had run first).
design:
  type: points
  points:
    - [-1, -1, -1, -1]
    - [-1, -1, 1, 1]
    - [-1, 1, -1, 1]
    - [1, -1, -1, 1]
    - [1, 1, -1, -1]
  centre_points: 1

# the surrogate's terms (rheology/calibration/responseSurface): six points carry the
# linear surface (5 terms, 1 residual degree of freedom); the centre's curvature is in
# that residual (a 'linear+curvature' surface would need a seventh point)
surrogate:
  terms: linear

# four speeds over the measured 0.4-200 1/s on a coarser mesh than the case's 40 x 35:
# 14 sweeps are the campaign's second cost after the DEM, and the DEM's scatter between
# points, not the viscometer's mesh, limits the surrogate
viscometer:
  rates: [0.4, 3, 25, 200]
  parameters:            # key=value of cases/couetteViscometer/parameters
    nr: 16
    nz: 16
    iterations: 800

powerlaw_fit: "--gammadot-min 0.4 --gammadot-max 200"
