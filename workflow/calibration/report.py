#!/usr/bin/env python3
"""The calibration's report page (workflow/calibration.smk, rule report; docs/calibration.md):
the measured flow curves beside the calibrated ones, the calibrated parameters with their
uncertainties and what the data cannot separate, the limits, the design table and what the
campaign cost. Markdown and self-contained HTML, figures by gnuplot, in the document
model of the chain's report (workflow/chain/report.py), which it imports.

    report.py MANIFEST.json

MANIFEST (written by the rule): the preset, the results folder, the rheometer CSV, the
p_e levels, the design points and the factors' boxes.
"""
import glob
import json
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "chain"))
from report import Document, g, gnuplot, load, pm, q, read_rheometer  # noqa: E402


def read_table(path):
    """A CSV with '#' comments: header and rows of strings."""
    lines = [l for l in open(path).read().splitlines() if l.strip() and not l.startswith("#")]
    header = lines[0].split(",")
    return header, [l.split(",") for l in lines[1:]]


def power_law(path):
    for fit in load(path)["fits"]:
        if fit.get("law") == "powerLaw":
            p = fit["parameters"]
            return p["K"]["value"], p["K"]["standardError"], p["alpha"]["value"], p["alpha"]["standardError"]
    return None


def run_seconds(run_log):
    """The wall time of a DEM run from its run.log's last line ('... steps in 12m27s ...')."""
    if not os.path.exists(run_log):
        return None
    m = re.search(r"steps in (?:(\d+)h)?(?:(\d+)m)?(\d+)s", open(run_log).read().splitlines()[-1])
    if not m:
        return None
    h, mi, s = (int(x) if x else 0 for x in m.groups())
    return 3600 * h + 60 * mi + s


def write_curve(path, rows):
    with open(path, "w") as f:
        for gd, eta in rows:
            f.write(f"{gd} {eta}\n")


def main():
    m = load(sys.argv[1])
    out, rep = m["out"], os.path.join(m["out"], "report")
    os.makedirs(rep, exist_ok=True)
    # with the confirmation run (calibration/), else the surrogate's proposal alone
    # (surrogate/: a campaign stopped before its confirmation, said on the page)
    final = os.path.join(out, "calibration", "calibration.json")
    if m.get("page") == "proposal" or not os.path.exists(final):
        final = os.path.join(out, "surrogate", "calibration.json")
    cal = load(final)
    confirmed = "confirmation" in cal
    no_confirmation = [{"K": float("nan"), "alpha": float("nan"), "KStandardError": float("nan"),
                        "alphaStandardError": float("nan"), "lnKDeviationSigma": float("nan"),
                        "alphaDeviationSigma": float("nan")}] * len(cal["levels"])
    conf_levels = cal["confirmation"]["levels"] if confirmed else no_confirmation
    names = [f[0] for f in m["factors"]]
    units = {"mu_c": "", "mu_r": "", "vb_nl": "nl", "theta_deg": "°"}
    meaning = {"mu_c": "sliding friction μ_C", "mu_r": "rolling friction μ_r", "vb_nl": "bridge volume V_b",
               "theta_deg": "contact angle θ"}
    measured = read_rheometer(m["rheometer"])
    doc = Document()
    title = f"Calibration {m['name']}: DEM parameters for {os.path.basename(m['rheometer'])}"
    doc.h(1, title)
    doc.p(f"Which DEM parameters make the DEM material (`{os.path.relpath(m['demPreset'], m['root'])}`), carried to "
          f"the target `{os.path.relpath(m['target'], m['root'])}` and through the Couette viscometer, flow like the "
          f"measured curves `{os.path.relpath(m['rheometer'], m['root'])}` (least squares in ln η_g over "
          f"{cal['measuredPoints']} measured points; docs/calibration.md). {len(m['points'])} design points × "
          f"{len(m['pe'])} p_e levels, a response surface of ln K and α per level, its best point run to confirm it."
          + ("" if confirmed else " **The confirmation run has not been made (yet): the calibrated curves below are "
                                  "the surrogate's prediction only.**"))

    # --- the flow curves side by side, one figure per level
    doc.h(2, "Measured and calibrated flow curves")
    for level, conf in zip(cal["levels"], conf_levels):
        pe = int(round(level["pe"]))
        data = os.path.join(rep, f"measured-pe{pe}.dat")
        write_curve(data, [(gd, eta) for gd, eta, p in measured if abs(p - pe) <= 0.05 * pe])
        confirm_curve = os.path.join(out, "viscometer", "confirm", f"pe{pe}", "flowCurve.csv")
        cdata = os.path.join(rep, f"calibrated-pe{pe}.dat")
        write_curve(cdata, [(float(r[0]), float(r[2])) for r in read_table(confirm_curve)[1]] if confirmed else [])
        calibrated_plot = (f" {q(cdata)} w p pt 5 ps 1.1 lc rgb '#b03a2e' title \"calibrated (confirmation run, "
                           f"viscometer)\", Kc*x**(-ac) w l lw 2 lc rgb '#b03a2e' title sprintf(\"calibrated fit: "
                           f"K = %.4g, α = %.3f\", Kc, ac),") if confirmed else ""
        design_plots = []
        for point in m["points"]:
            path = os.path.join(out, "viscometer", point, f"pe{pe}", "flowCurve.csv")
            _, rows = read_table(path)
            ddata = os.path.join(rep, f"design-{point}-pe{pe}.dat")
            write_curve(ddata, [(float(r[0]), float(r[2])) for r in rows])
            design_plots.append(f"{q(ddata)} w lp lc rgb '#cccccc' pt 1 notitle")
        best = [b for b in cal["best"]["levels"] if abs(b["pe"] - level["pe"]) < 1][0]
        png = os.path.join(rep, f"flowCurves-pe{pe}.png")
        gnuplot(f"""set logscale xy
set xlabel "γ̇_g [1/s]"; set ylabel "η_g [Pa s]"; set grid
set key bottom left box opaque
set title "p_e = {pe / 1000:g} kPa"
Km={level['measured']['K']}; am={level['measured']['alpha']}
Kc={conf['K'] if confirmed else 1}; ac={conf['alpha'] if confirmed else 1}
Ks={best['K']}; aS={best['alpha']}
plot [0.3:300] {', '.join(design_plots)}{', ' if design_plots else ''}\
 {q(data)} w p pt 7 ps 0.6 lc rgb '#1f4e9c' title "measured (rheometer CSV)", \
 Km*x**(-am) w l lw 2 dt 2 lc rgb '#1f4e9c' title sprintf("measured fit: K = %.4g, α = %.3f", Km, am), \
{calibrated_plot} \
 Ks*x**(-aS) w l lw 1 dt 3 lc rgb '#333333' title "surrogate's prediction"
""", png)
        doc.figure(png, f"p_e = {pe / 1000:g} kPa: the measured flow curve (blue), the calibrated DEM material's "
                        f"through the Couette viscometer (red), the surrogate's prediction at the best point (dotted) "
                        f"and the {len(m['points'])} design points' curves (grey).")

    # --- the parameters
    doc.h(2, "Calibrated parameters")
    best = cal["best"]
    edge = {f["name"]: f["atEdge"] for f in cal["factors"]}
    rows = []
    for name, low, high, scale in m["factors"]:
        se = best["standardErrors"][name]
        value = (pm(best["parameters"][name], se, 3) if se is not None else g(best["parameters"][name], 3)) \
            + (f" {units[name]}" if units.get(name) else "") + ("" if se is not None else " (bounded by the edge: no standard error)")
        rows.append([f"{meaning.get(name, name)} (`{name}`)", value, f"{g(low)} – {g(high)}" + (" (log scale)" if scale == "log" else ""),
                     "**at the edge**" if edge[name] else "inside"])
    doc.table(["parameter", "calibrated ± standard error", "design's box", "where"], rows)
    doc.p("The standard errors are the delta method's about the minimum (Gauss–Newton): the measurement's scatter "
          "about the calibrated curve plus the surrogate's own uncertainty at that point (its surfaces' coefficient "
          "covariance, from the design points' scatter about them), over the factors inside the box; a factor held "
          "on the box's edge has none (the minimum lies beyond it). Correlations about the best point, all factors "
          "(coded units):")
    cov = best["covarianceCodedLocal"]
    corr_rows = []
    for i, a in enumerate(names):
        corr_rows.append([f"`{a}`"] + [g(cov[i][j] / (cov[i][i] * cov[j][j]) ** 0.5, 2) if cov[i][i] > 0 and cov[j][j] > 0
                                       else "n/a" for j in range(len(names))])
    doc.table([""] + [f"`{n}`" for n in names], corr_rows)
    doc.h(3, "What the data cannot separate")
    lines = []
    for d in cal["directions"]:
        combo = " ".join(f"{d['coded'][n]:+.2f} x_{n}" for n in names)
        lines.append(f"{combo}: standard deviation {g(d['standardDeviationCoded'], 3)} in coded units (the box's "
                     f"half-width is 1) — " + ("determined" if d["separated"] else "**not separated by the data**"))
    doc.items(lines)

    # --- K and alpha per level
    doc.h(2, "K and α per p_e level")
    rows = []
    for level, b, c in zip(cal["levels"], best["levels"], conf_levels):
        rows.append([f"{g(level['pe'] / 1000)} kPa", g(level["measured"]["K"]), g(level["measured"]["alpha"], 3),
                     pm(b["K"], b["KStandardError"]), pm(b["alpha"], b["alphaStandardError"], 3),
                     pm(c["K"], c["KStandardError"]), pm(c["alpha"], c["alphaStandardError"], 3),
                     f"{g(c['lnKDeviationSigma'], 2)} / {g(c['alphaDeviationSigma'], 2)}",
                     f"{g(level['design']['KMin'])} – {g(level['design']['KMax'])}",
                     f"{g(level['design']['alphaMin'], 3)} – {g(level['design']['alphaMax'], 3)}"])
    doc.table(["p_e", "K measured [Pa s]", "α measured", "K predicted", "α predicted", "K confirmed", "α confirmed",
               "confirmed − predicted [σ] (ln K / α)", "K over the design", "α over the design"], rows)
    cd = cal["closestDesignPoint"]
    doc.p(f"rms of ln η_g against the measurement: surrogate's best point {g(best['rmsLnEta'], 3)}, confirmation run "
          f"{g(cal['confirmation']['rmsLnEta'], 3) if confirmed else 'not run'}, the design's closest point "
          f"`{cd['name']}` {g(cd['rmsLnEta'], 3)}.")

    doc.h(2, "Limits: what no point of the design reaches")
    doc.items(cal["limits"] or ["none: the measured K and α of every level lie inside the design's range"])

    # --- the outputs
    doc.h(2, "The calibrated material")
    if not confirmed or not os.path.exists(os.path.join(out, "calibrated", "flowRule")):
        doc.p("Not yet: the confirmation run makes it. The proposed parameters are those of the table above.")
    else:
      doc.p(f"DEM configurations (resolved, one per p_e): `{os.path.join(out, 'calibrated')}/dem-pe*.toml`; its flow rule "
          f"for OpenFOAM (muICoeffs, carried to the target): `{os.path.join(out, 'calibrated', 'flowRule')}`:")
      doc.code(open(os.path.join(out, "calibrated", "flowRule")).read())

    # --- the design table
    doc.h(2, "The design")
    header, rows = read_table(os.path.join(out, "surrogate", "design.csv"))
    doc.table(header, [[r[0]] + [g(float(c)) for c in r[1:]] for r in rows])

    # --- cost
    doc.h(2, "What the campaign cost")
    seconds, runs = 0, 0
    for log in sorted(glob.glob(os.path.join(out, "dem", "*", "run.log"))):
        s = run_seconds(log)
        if s is not None:
            seconds += s
            runs += 1
    doc.p(f"{runs} DEM runs, {seconds / 60:.0f} min of wall time added over the runs (one thread each, two side by "
          f"side under `nice -n 10` on a machine shared with other work: each run's own `run.log`).")
    commit = subprocess.run(["git", "-C", m["root"], "describe", "--always", "--dirty"], capture_output=True,
                            text=True).stdout.strip()
    doc.p(f"Made by `{commit}`; the DEM binary `{open(os.path.join(out, 'bin', 'version')).read().strip()}`; the "
          f"preset `{m['preset']}`; results in `{out}`.")

    page = m.get("page", "calibration")
    with open(os.path.join(rep, page + ".md"), "w") as f:
        f.write(doc.markdown())
    with open(os.path.join(rep, page + ".html"), "w") as f:
        f.write(doc.html(title))
    print(f"report: {os.path.join(rep, page + '.html')}")


if __name__ == "__main__":
    main()
