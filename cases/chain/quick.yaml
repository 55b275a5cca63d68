# The chain on the quick preset (README's main command; workflow/chain.smk,
# docs/chain.md): about 5 min on 2 busy cores. Paths are from the checkout.
name: quick

dem:
  # Two DEM runs side by side (one thread each, --cores 2): the dry quick preset fixes
  # mu(I) (Bo = 0), its wet variant (V_b = 42 nl, theta = 0) the cohesion c* (Bo > 0).
  # Why both: `wetgran-fit dimensionless` refuses dry runs alone (nothing fixes c*),
  # and a wet run alone would leave mu(I) and c* to the same cells (docs/chain.md).
  runs:
    dry: cases/dem/quick.toml
    wet: cases/dem/quick_wet_42nl_0deg.toml
  threads: 1
  # reuse: a run folder with fields.h5 and cells.csv in place of the DEM run, e.g.
  #   reuse: {dry: runs/quick}
  reuse: {}

# the rheometer's material and its data: F35 + synthetic resin 1 % (paper Table 1),
# whose 4 kPa power law (alpha = 0.90 < 1) is well-posed in the core box
target: cases/targets/F35_resin.toml
rheometer: cases/rheometer/F35_resin_1pct.csv

# both flow curves (viscometer and rheometer) are fitted with these options
powerlaw_fit: "--gammadot-min 0.4 --gammadot-max 200"

viscometer:
  pe: [4000, 8000]
  rates: [0.4, 1.9, 8.9, 42, 200]
  parameters:            # key=value of cases/couetteViscometer/parameters
    iterations: 1500

corebox:
  rheometer_pe: 4000     # the rheometer's power law at this p_e runs in the core box
  options: "-cellSize 2 -endTime 0.3"   # Allrun options (2 mm cells, 0.3 s of shot; docs/core-box-filling.md)

# the first-time estimates of each stage's wall time [s] on 2 busy cores (progress
# lines); after a run, the stage's last measured time is used instead
estimates_s:
  dem: 240
  viscometer: 150
  corebox: 90
