#!/usr/bin/env bash
# Regenerates the SYNTHETIC rheometer curves of this folder from the published fit
# parameters of the paper's Table 1 (Schwarze et al. 2013): eta_g = K gammadot_g^-alpha
# with 5 % multiplicative noise, 81 log-spaced rates over 0.4-200 1/s, fixed seeds.
#   cases/rheometer/make-curves.sh [path/to/wetgran-fit]
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
fit=${1:-$here/../../build/bin/wetgran-fit}
common=(--points 81 --noise 0.05 --gammadot-min 0.4 --gammadot-max 200)
"$fit" synthesize "${common[@]}" --seed 1 \
  --curve 2084,0.90,4000 --curve 3291,1.07,8000 \
  --comment "F35 + synthetic resin binder, m_SR/m_F = 0.01 (paper Table 1)" \
  -o "$here/F35_resin_1pct.csv"
"$fit" synthesize "${common[@]}" --seed 2 \
  --curve 1807,1.11,4000 --curve 2603,1.10,8000 \
  --comment "F35 + sodium silicate binder, m_SS/m_F = 0.02 (paper Table 1)" \
  -o "$here/F35_sodium_silicate_2pct.csv"
