#!/usr/bin/env python3
"""Validation numbers from one coarse-grained run (docs/validation.md).

Reads RUN/cells.csv and RUN/shearBands.csv (docs/file-formats.md) and prints
  - mu_m of |tau| = mu_m p through the origin over the sheared zone, with its standard error,
  - the affine fit |tau| = mu_m p + c (cohesion c), with standard errors,
  - R_c and W at the free surface (highest row whose Eq. 21 fit converged),
  - with --by-depth, mu_m through the origin of the sheared cells of each depth band
    (issue 10 item 9: does mu fall with depth?),
and writes RUN/validation-sheared.dat (p tau gammadot of the cells used) for gnuplot.
The sheared zone: cells without flags whose gammadot is at least --fraction of the largest.
Only the standard library is used.
"""
import argparse
import csv
import math
import os


def read(path):
    with open(path, newline="") as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]


def through_origin(p, t):
    spp = sum(x * x for x in p)
    mu = sum(x * y for x, y in zip(p, t)) / spp
    res = sum((y - mu * x) ** 2 for x, y in zip(p, t))
    return mu, math.sqrt(res / (len(p) - 1) / spp)


def affine(p, t):
    n = len(p)
    mp, mt = sum(p) / n, sum(t) / n
    sxx = sum((x - mp) ** 2 for x in p)
    mu = sum((x - mp) * (y - mt) for x, y in zip(p, t)) / sxx
    c = mt - mu * mp
    s2 = sum((y - mu * x - c) ** 2 for x, y in zip(p, t)) / (n - 2)
    return mu, math.sqrt(s2 / sxx), c, math.sqrt(s2 * (1.0 / n + mp * mp / sxx))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run", help="run folder holding cells.csv and shearBands.csv")
    ap.add_argument("--fraction", type=float, default=0.1,
                    help="sheared zone: gammadot >= fraction * max gammadot (default 0.1)")
    ap.add_argument("--by-depth", type=float, metavar="MM", default=0.0,
                    help="also fit mu_m per band of MM millimetres in z")
    args = ap.parse_args()
    cells = read(os.path.join(args.run, "cells.csv"))
    good = [c for c in cells if int(c["flags"]) == 0]
    if not good:
        raise SystemExit(f"{args.run}/cells.csv: no unflagged cells")
    gmax = max(c["gammadot"] for c in good)
    sheared = [c for c in good if c["gammadot"] >= args.fraction * gmax]
    p = [c["p"] for c in sheared]
    t = [c["tau"] for c in sheared]
    print(f"cells: {len(cells)}, unflagged: {len(good)}, sheared zone (gammadot >= {args.fraction:g} x "
          f"{gmax:.4g} 1/s): {len(sheared)}")
    if len(sheared) >= 3:
        mu, e = through_origin(p, t)
        print(f"mu_m (through origin) = {mu:.4f} +- {e:.4f}")
        mu2, e2, c, ec = affine(p, t)
        print(f"affine: mu_m = {mu2:.4f} +- {e2:.4f}, c = {c:.3f} +- {ec:.3f} Pa")
        print(f"p range {min(p):.3g} .. {max(p):.3g} Pa, mean mu = {sum(x / y for x, y in zip(t, p)) / len(p):.4f}")
    if args.by_depth > 0:
        h = args.by_depth * 1e-3
        for k in range(int(max(c["z"] for c in sheared) / h) + 1):
            band = [c for c in sheared if k * h <= c["z"] < (k + 1) * h]
            if len(band) < 3:
                continue
            mu, e = through_origin([c["p"] for c in band], [c["tau"] for c in band])
            print(f"z = {k * args.by_depth:4.0f}-{(k + 1) * args.by_depth:<4.0f} mm: mu_m = {mu:.4f} +- {e:.4f} "
                  f"({len(band)} cells, p = {min(c['p'] for c in band):.0f}-{max(c['p'] for c in band):.0f} Pa, "
                  f"I median {sorted(c['I'] for c in band)[len(band) // 2]:.3g})")
    with open(os.path.join(args.run, "validation-sheared.dat"), "w") as f:
        f.write("# p[Pa] tau[Pa] gammadot[1/s] r[m] z[m]\n")
        for c in sheared:
            f.write(f"{c['p']} {c['tau']} {c['gammadot']} {c['r']} {c['z']}\n")
    bands = read(os.path.join(args.run, "shearBands.csv"))
    ok = [b for b in bands if int(b["status"]) == 0]
    for b in ok:
        print(f"z = {b['z'] * 1e3:6.1f} mm: R_c = {b['Rc'] * 1e3:7.2f} +- {b['RcError'] * 1e3:5.2f} mm, "
              f"W = {b['W'] * 1e3:6.2f} +- {b['WError'] * 1e3:5.2f} mm, A = {b['A']:.3f}, B = {b['B']:.3f}, "
              f"points {int(b['points'])}")
    if ok:
        top = ok[-1]
        print(f"free surface (highest converged row, z = {top['z'] * 1e3:.1f} mm): "
              f"R_c = {top['Rc'] * 1e3:.2f} +- {top['RcError'] * 1e3:.2f} mm, "
              f"W = {top['W'] * 1e3:.2f} +- {top['WError'] * 1e3:.2f} mm")


if __name__ == "__main__":
    main()
