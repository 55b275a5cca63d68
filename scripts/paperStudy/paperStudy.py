#!/usr/bin/env python3
"""The numbers and figure data of the paper study (issue 13, docs/paper-study.md).

    paperStudy.py KEEP WORK > table.md

KEEP is the kept-results folder of workflow/paperStudy.smk (cases/paperStudy/results/):
one folder per run with cells.csv, shearBands.csv, run.log, flowRule.json (mu_m through
the origin) and flowRule-affine.json (|tau| = mu_m p + c), the two halves of its averaging
window in KEEP/halves/NAME/{first,second}/, and the piecewise eta(I) fit that
makeFigures.sh wrote into WORK/NAME-viscosity/flowRule.json. The script prints the
Markdown tables of docs/paper-study.md and writes the gnuplot data files into WORK.

Every uncertainty is one standard error. Two numbers "agree" when they differ by less
than two combined standard errors. Only the standard library is used.
"""
import json
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "validation"))
from analyseFields import read, through_origin  # noqa: E402
from bandTable import band_rows, find_parameter, verdict  # noqa: E402

# The runs and what they are, in the paper's words. Fig. 10 shows dry, 4.2 nl 0 deg and
# 42 nl 20 deg; Figs. 11-13 the rest.
MATERIALS = [
    ("dry", "dry"),
    ("wet-4.2nl-0deg", "V_b 4.2 nl, θ 0°"),
    ("wet-42nl-0deg", "V_b 42 nl, θ 0°"),
    ("wet-42nl-10deg", "V_b 42 nl, θ 10°"),
    ("wet-42nl-20deg", "V_b 42 nl, θ 20°"),
    ("wet-42nl-0deg-full", "V_b 42 nl, θ 0°, full Willett"),
]
CHECKS = [("dry-0.01Hz", "dry at 0.01 Hz (the paper's rate)"),
          ("wet-4.2nl-0deg-0.01Hz", "V_b 4.2 nl, θ 0° at 0.01 Hz"), ("dry-sector90", "dry, 90° sector"),
          ("dry-seed2", "dry, poured with another seed")]
SHEARED = 0.1  # the sheared zone: gammadot >= 0.1 x its largest value (rule fit, demRuns.smk)


def read_cells(folder):
    """From one read of cells.csv: the cells without a flag (finite eta), and every cell
    with enough particles, off the wall layer and finite (flags & 13 == 0: Fig. 9 shows
    the slow ones too)."""
    cells = read(os.path.join(folder, "cells.csv"))
    return ([c for c in cells if int(c["flags"]) == 0 and math.isfinite(c["eta"])],
            [c for c in cells if int(c["flags"]) & 13 == 0])


def sheared(unflagged, fraction=SHEARED):
    """The sheared zone: the cells whose gammadot is at least `fraction` of the largest."""
    gmax = max(c["gammadot"] for c in unflagged)
    return [c for c in unflagged if c["gammadot"] >= fraction * gmax]


def parameter(path, name):
    """(value, standard error) of a fitted parameter in a flowRule.json, or None."""
    if not os.path.exists(path):
        return None
    p = find_parameter(json.load(open(path)), [name])
    return (p["value"], p["standardError"]) if p else None


def pm(v, digits=3):
    if v is None:
        return "–"
    return f"{v[0]:.{digits}f} ± {v[1]:.{digits}f}"


def within(d, e):
    """The agreement criterion: a difference d within two of its standard errors e."""
    return "yes" if abs(d) <= 2 * e else "**no**"


def agree(a, b):
    if a is None or b is None:
        return "–"
    return within(a[0] - b[0], math.hypot(a[1], b[1]))


def mean_se(xs):
    n = len(xs)
    m = sum(xs) / n
    sd = math.sqrt(sum((x - m) ** 2 for x in xs) / (n - 1)) if n > 1 else float("nan")
    return m, sd / math.sqrt(n)


def band_difference(a, b, key):
    """Mean over the heights fitted in both runs of a(z) - b(z) for R_c or W [mm], with
    its standard error: the larger of the scatter's and the fits' own."""
    rows_b = {round(float(r["z"]), 6): r for r in b}
    diffs, errs = [], []
    for r in a:
        o = rows_b.get(round(float(r["z"]), 6))
        if o:
            diffs.append(1e3 * (float(r[key]) - float(o[key])))
            errs.append(1e3 * math.hypot(float(r[key + "Error"]), float(o[key + "Error"])))
    if len(diffs) < 2:
        return None
    m, se = mean_se(diffs)
    return m, max(se, math.sqrt(sum(e * e for e in errs)) / len(errs))


def band_mean(rows, key):
    return sum(1e3 * float(r[key]) for r in rows) / len(rows)


def cohesion_at_dry_friction(cells, mu):
    """c of |tau| = mu p + c at the dry run's mu: the dry line moved up (paper Fig. 10)."""
    return mean_se([c["tau"] - mu * c["p"] for c in cells])


def below_line(cells, mu, c, p_split=100.0):
    """The mean residual tau - (mu p + c) [Pa] below and above p_split, and the fraction
    of cells below the line at p < p_split (paper: wet data drop below it there)."""
    lo = [x["tau"] - (mu * x["p"] + c) for x in cells if x["p"] < p_split]
    hi = [x["tau"] - (mu * x["p"] + c) for x in cells if x["p"] >= p_split]
    frac = sum(1 for r in lo if r < 0) / len(lo) if lo else float("nan")
    return (mean_se(lo) if len(lo) > 1 else None), (mean_se(hi) if len(hi) > 1 else None), frac, len(lo)


def log_bins(cells, lo=1e-4, per_decade=4):
    """Median ln(eta) per logarithmic bin of I: {bin: (median ln eta, count)}."""
    bins = {}
    for c in cells:
        if c["I"] <= 0:
            continue
        k = math.floor(per_decade * math.log10(c["I"] / lo))
        bins.setdefault(k, []).append(math.log(c["eta"]))
    out = {}
    for k, v in bins.items():
        v.sort()
        out[k] = (v[len(v) // 2], len(v))
    return out


def viscosity_ratio(wet, dry, min_count=3):
    """eta_wet / eta_dry at equal I: the geometric mean over the I bins both runs fill
    (at least min_count cells each) of the ratio of their median eta, with its error."""
    bw, bd = log_bins(wet), log_bins(dry)
    logs = [bw[k][0] - bd[k][0] for k in bw if k in bd and bw[k][1] >= min_count and bd[k][1] >= min_count]
    if len(logs) < 2:
        return None
    m, se = mean_se(logs)
    return math.exp(m), math.exp(m) * se, len(logs)


def write_dat(path, header, rows):
    with open(path, "w") as f:
        f.write("# " + header + "\n")
        for r in rows:
            f.write(" ".join(f"{x:.6g}" for x in r) + "\n")


def write_band(path, rows):
    write_dat(path, "z[mm] Rc[mm] RcErr W WErr",
              [tuple(1e3 * float(b[k]) for k in ("z", "Rc", "RcError", "W", "WError")) for b in rows])


def main(keep, work):
    os.makedirs(work, exist_ok=True)
    runs = {}
    for name, label in MATERIALS + CHECKS:
        folder = os.path.join(keep, name)
        if not os.path.isdir(folder):
            continue
        unflagged, usable = read_cells(folder)
        r = {"label": label, "unflagged": unflagged, "cells": sheared(unflagged), "band": band_rows(folder),
             "verdict": verdict(folder),
             "mu": parameter(os.path.join(folder, "flowRule.json"), "muM"),
             # wetgran-fit refuses a negative cohesion and writes no rule; its log still
             # holds the fitted values (the dry runs: c < 0 by a fraction of a pascal).
             "muAffine": parameter(os.path.join(folder, "flowRule-affine.json"), "muM")
             or from_log(os.path.join(folder, "fit-affine.log"), "muM"),
             "c": parameter(os.path.join(folder, "flowRule-affine.json"), "c")
             or from_log(os.path.join(folder, "fit-affine.log"), "c")}
        visc = os.path.join(work, name + "-viscosity", "flowRule.json")
        r["alpha"] = [parameter(visc, f"alpha{k}") for k in (1, 2)]
        r["break"] = parameter(visc, "break1")
        r["halves"] = {}
        for h in ("first", "second"):
            hf = os.path.join(keep, "halves", name, h)
            if os.path.isdir(hf):
                # keepHalves keeps the fit's log, not its flowRule.json.
                r["halves"][h] = {"band": band_rows(hf), "mu": from_log(os.path.join(hf, "fit-origin.log"), "muM")}
        runs[name] = r
        write_dat(os.path.join(work, name + "-cells.dat"), "p[Pa] tau[Pa] gammadot[1/s] I eta[Pa s] r[mm] z[mm]",
                  [(c["p"], c["tau"], c["gammadot"], c["I"], c["eta"], 1e3 * c["r"], 1e3 * c["z"]) for c in r["cells"]])
        write_band(os.path.join(work, name + "-band.dat"), r["band"])
        for h, half in r["halves"].items():
            write_band(os.path.join(work, f"{name}-{h}-band.dat"), half["band"])
        write_dat(os.path.join(work, name + "-field.dat"), "r[mm] z[mm] gammadot[1/s] (every cell but the wall's)",
                  [(1e3 * c["r"], 1e3 * c["z"], c["gammadot"]) for c in usable])
    if "dry" not in runs:
        raise SystemExit(f"{keep}/dry: the dry run's results are missing; nothing to compare with")
    dry = runs["dry"]

    print("## The runs\n")
    print("| run | material | verdict | cells | μ_m (origin) | affine μ_m | affine c [Pa] | "
          "R_c bottom / surface [mm] | W surface [mm] | α (low I) | α (high I) | I at the break |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for name, r in runs.items():
        b = r["band"]
        rc = f"{1e3 * float(b[0]['Rc']):.1f} / {1e3 * float(b[-1]['Rc']):.1f}" if b else "no fit"
        w = f"{1e3 * float(b[-1]['W']):.1f} ± {1e3 * float(b[-1]['WError']):.1f}" if b else "–"
        brk = f"{r['break'][0]:.2g} ± {r['break'][1]:.1g}" if r["break"] else "–"
        print(f"| {name} | {r['label']} | {r['verdict']} | {len(r['cells'])} | {pm(r['mu'])} | {pm(r['muAffine'])} | "
              f"{pm(r['c'], 2)} | {rc} | {w} | {pm(r['alpha'][0], 2)} | {pm(r['alpha'][1], 2)} | {brk} |")

    # The windows' halves: per run the first minus the second half, then over all runs
    # whether they drift one way (steady: the mean is zero within its error) and how far
    # a whole window's value moves with the time it is averaged over (sd_time: half the
    # rms difference of the halves, pooled over the runs).
    halves = {k: [] for k in ("mu", "Rc", "W")}
    print("\n## Is the window steady? First against second half\n")
    print("| run | μ_m first | μ_m second | Δμ_m | ΔR_c(z) [mm] | ΔW(z) [mm] |")
    print("|---|---|---|---|---|---|")
    for name, r in runs.items():
        h = r["halves"]
        if "first" not in h or "second" not in h or not h["first"]["mu"] or not h["second"]["mu"]:
            continue
        a, b = h["first"]["mu"], h["second"]["mu"]
        dmu = (a[0] - b[0], math.hypot(a[1], b[1]))
        drc = band_difference(h["first"]["band"], h["second"]["band"], "Rc")
        dw = band_difference(h["first"]["band"], h["second"]["band"], "W")
        halves["mu"].append(dmu[0])
        for key, d in (("Rc", drc), ("W", dw)):
            if d:
                halves[key].append(d[0])
        print(f"| {name} | {pm(a)} | {pm(b)} | {pm(dmu)} | {pm(drc, 2)} | {pm(dw, 2)} |")
    sd_time = {k: math.sqrt(sum(x * x for x in v) / len(v)) / 2 if v else 0.0 for k, v in halves.items()}
    if halves["mu"]:
        drift = {k: mean_se(v) if len(v) > 1 else None for k, v in halves.items()}
        print(f"| **mean over {len(halves['mu'])} runs** (drift) | | | {pm(drift['mu'])} | {pm(drift['Rc'], 2)} | "
              f"{pm(drift['W'], 2)} |")
        print(f"\nTime scatter of one window's value (half the rms of the halves' differences, pooled): "
              f"μ_m ± {sd_time['mu']:.3f}, mean R_c ± {sd_time['Rc']:.2f} mm, mean W ± {sd_time['W']:.2f} mm.")

    def compare(a, b, key):
        """(a - b, its fit error, its error with the time scatter of both runs)."""
        if key == "mu":
            if not a["mu"] or not b["mu"]:
                return None
            d, e = a["mu"][0] - b["mu"][0], math.hypot(a["mu"][1], b["mu"][1])
        else:
            diff = band_difference(a["band"], b["band"], key)
            if not diff:
                return None
            d, e = diff
        return d, e, math.hypot(e, math.sqrt(2) * sd_time[key])

    def compare_row(what, c, digits):
        if not c:
            print(f"| {what} | – | – | – | – |")
            return
        d, e, et = c
        print(f"| {what} | {d:+.{digits}f} ± {e:.{digits}f} | ± {et:.{digits}f} | {within(d, e)} | {within(d, et)} |")

    print("\n## Is the experiment sound? Rate, sector, packing\n")
    print("| check | difference ± fit error | ± with the time scatter | agree (fit errors) | agree (with the time scatter) |")
    print("|---|---|---|---|---|")
    for name, ref, what in (("dry-0.01Hz", "dry", "dry, 0.01 Hz − 0.1 Hz"),
                            ("wet-4.2nl-0deg-0.01Hz", "wet-4.2nl-0deg", "V_b 4.2 nl θ 0°, 0.01 Hz − 0.1 Hz"),
                            ("dry-sector90", "dry", "dry, 90° − 30° sector"),
                            ("dry-seed2", "dry", "dry, seed 2 − the preset's seed")):
        if name in runs and ref in runs:
            for key, q, digits in (("mu", "μ_m", 3), ("Rc", "R_c(z) [mm]", 2), ("W", "W(z) [mm]", 2)):
                compare_row(f"{what}: {q}", compare(runs[name], runs[ref], key), digits)

    # Each material against the dry run at its own rate.
    pairs = [(n, "dry") for n, _ in MATERIALS] + [("dry-0.01Hz", "dry-0.01Hz"), ("wet-4.2nl-0deg-0.01Hz", "dry-0.01Hz")]
    pairs = [(n, ref) for n, ref in pairs if n in runs and ref in runs]
    print("\n## Wet against dry: friction and cohesion (Fig. 10)\n")
    print("| material | μ_m (origin) | affine μ_m | affine c [Pa] | c at the dry slope [Pa] | "
          "τ − line at p < 100 Pa: affine / dry slope [Pa] | same at p ≥ 100 Pa [Pa] | "
          "cells below the dry-slope line at p < 100 Pa |")
    print("|---|---|---|---|---|---|---|---|")
    for name, ref in pairs:
        # The dry line unweighted, as c and the residuals below (wetgran-fit weights the
        # cells by their time-series errors; cells.csv does not carry them).
        r, cref = runs[name], runs[ref]["cells"]
        mu_ref = through_origin([c["p"] for c in cref], [c["tau"] for c in cref])[0]
        c0 = cohesion_at_dry_friction(r["cells"], mu_ref)
        lo = hi = None
        if r["muAffine"] and r["c"] and r["c"][0] > 0:
            lo, hi, _, _ = below_line(r["cells"], r["muAffine"][0], r["c"][0])
        lo0, hi0, frac0, n0 = below_line(r["cells"], mu_ref, c0[0])
        print(f"| {name} | {pm(r['mu'])} | {pm(r['muAffine'])} | {pm(r['c'], 2)} | {pm(c0, 2)} | "
              f"{pm(lo, 2)} / {pm(lo0, 2)} | {pm(hi, 2)} / {pm(hi0, 2)} | {100 * frac0:.0f} % of {n0} |")

    print("\nμ_m and the affine fit: `wetgran-fit friction` (cells weighted by their time-series errors). "
          "The dry slope: |τ| = μ p through the origin over the dry run's cells, unweighted; c at it: the mean "
          "of |τ| − μ p over the material's cells; the residuals: |τ| minus either line, mean over the cells "
          "below and above p = 100 Pa.")
    print("\n## Wet against dry: viscosity and shear band (Figs. 11–13)\n")
    print("| material | η/η_dry at equal I | α (low I) | α (high I) | ΔR_c(z) [mm] | ΔW(z) [mm] | W averaged over z [mm] |")
    print("|---|---|---|---|---|---|---|")
    for name, ref in pairs:
        r, d = runs[name], runs[ref]
        same = name == ref
        ratio = None if same else viscosity_ratio(r["cells"], d["cells"])
        rat = f"{ratio[0]:.2f} ± {ratio[1]:.2f} ({ratio[2]} bins)" if ratio else ("1" if same else "–")
        dr = None if same else compare(r, d, "Rc")
        dw = None if same else compare(r, d, "W")
        fmt = lambda c: f"{c[0]:+.2f} ± {c[2]:.2f}" if c else "0"  # noqa: E731
        print(f"| {name} | {rat} | {pm(r['alpha'][0], 2)} | {pm(r['alpha'][1], 2)} | {fmt(dr)} | {fmt(dw)} | "
              f"{band_mean(r['band'], 'W'):.1f} |")
    print("\nEach material against the dry run at its own rate (the 0.01 Hz runs against dry-0.01Hz). "
          "ΔR_c, ΔW: the mean over the heights fitted in both runs of wet − dry, ± the fit "
          "errors and the time scatter of both runs.")

    # Why dry mu_m differs from the paper's 0.14: the rate (the sheared cells' I) and the
    # choice of cells the line is fitted to (docs/paper-study.md, "Where this code disagrees").
    print("\n## Dry μ_m by the sheared zone's threshold (unweighted, through the origin)\n")
    fractions = (0.01, 0.05, 0.1, 0.2, 0.4)
    print("| run | I of the sheared cells: median / largest | "
          + " | ".join(f"γ̇ ≥ {f:g} of its largest" for f in fractions) + " |")
    print("|---|---|" + "---|" * len(fractions))
    for name in ("dry", "dry-0.01Hz"):
        if name not in runs:
            continue
        shear = sorted(c["I"] for c in runs[name]["cells"])
        cols = []
        for f in fractions:
            sel = sheared(runs[name]["unflagged"], f)
            mu, e = through_origin([c["p"] for c in sel], [c["tau"] for c in sel])
            cols.append(f"{mu:.3f} ± {e:.3f} ({len(sel)} cells)")
        print(f"| {name} | {shear[len(shear) // 2]:.2g} / {shear[-1]:.2g} | " + " | ".join(cols) + " |")

    simple, full = runs.get("wet-42nl-0deg"), runs.get("wet-42nl-0deg-full")
    if simple and full:
        print("\n## Willett's simple form (Eq. 11) against the full one, V_b 42 nl, θ 0°\n")
        print("| quantity | full − simple ± fit error | ± with the time scatter | agree (fit errors) | "
              "agree (with the time scatter) |")
        print("|---|---|---|---|---|")
        for key, q, digits in (("mu", "μ_m (origin)", 3), ("Rc", "R_c(z) [mm]", 2), ("W", "W(z) [mm]", 2)):
            compare_row(q, compare(full, simple, key), digits)
        for key, q, digits in (("muAffine", "affine μ_m", 3), ("c", "affine c [Pa]", 2)):
            a, b = simple[key], full[key]
            if a and b:
                d, e = b[0] - a[0], math.hypot(a[1], b[1])
                print(f"| {q} | {d:+.{digits}f} ± {e:.{digits}f} | – | {agree(a, b)} | – |")
        ratio = viscosity_ratio(full["cells"], simple["cells"])
        if ratio:
            print(f"| η_full/η_simple at equal I | {ratio[0]:.2f} ± {ratio[1]:.2f} ({ratio[2]} bins) | – | "
                  f"{agree((ratio[0], ratio[1]), (1.0, 0.0))} | – |")

    # The lines of Figs. 8 and 10 for gnuplot: name mu c (the affine fit for the wet runs).
    with open(os.path.join(work, "lines.dat"), "w") as f:
        for name, r in runs.items():
            mu, c = (r["muAffine"][0], r["c"][0]) if name.startswith("wet") and r["c"] else (r["mu"][0], 0.0)
            f.write(f"{name} {mu:.6g} {c:.6g}\n")


def from_log(path, name):
    """A parameter and its error from a wetgran-fit log (its row of the Markdown table)."""
    if not os.path.exists(path):
        return None
    for line in open(path):
        cols = [c.strip() for c in line.split("|")]
        if len(cols) > 3 and cols[1] == name:
            try:
                return float(cols[2]), float(cols[3])
            except ValueError:  # "fixed"
                return None
    return None


if __name__ == "__main__":
    if len(sys.argv) != 3:
        raise SystemExit(__doc__)
    main(sys.argv[1], sys.argv[2])
