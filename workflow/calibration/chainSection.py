"""The calibration's section in the chain's report (workflow/chain/report.py, when the
chain preset names a campaign with `calibration: runs/calibration/NAME`): the calibrated
DEM parameters with their standard errors, K and alpha measured against calibrated, and
the campaign's flow-curve figures, with the path of its own page (docs/calibration.md)."""
import os
import shutil


def add_calibration_section(doc, campaign, rep, load, g, pm):
    final = os.path.join(campaign, "calibration", "calibration.json")
    proposal = os.path.join(campaign, "surrogate", "calibration.json")
    doc.h(2, "Calibration of the DEM parameters against the rheometer")
    if not os.path.exists(final) and not os.path.exists(proposal):
        doc.p(f"The calibration campaign `{campaign}` has no result yet (docs/calibration.md).")
        return
    cal = load(final if os.path.exists(final) else proposal)
    confirmed = "confirmation" in cal
    page = os.path.join(campaign, "report", "calibration.html" if confirmed else "proposal.html")
    doc.p(f"From the campaign `{campaign}` (its page: `{page}`)"
          + ("" if confirmed else "; **its best point is not confirmed yet** (the surrogate's prediction)") + ".")
    best = cal["best"]
    doc.table(["parameter", "calibrated ± standard error", "design's box"],
              [[f"`{f['name']}`", pm(best["parameters"][f["name"]], best["standardErrors"][f["name"]], 3)
                if best["standardErrors"][f["name"]] is not None else g(best["parameters"][f["name"]], 3),
                f"{g(f['low'])} – {g(f['high'])}" + (" (log scale)" if f.get("scale") == "log" else "")
                + (" (at the edge)" if f["atEdge"] else "")]
               for f in cal["factors"]])
    rows = []
    for k, level in enumerate(cal["levels"]):
        got = cal["confirmation"]["levels"][k] if confirmed else best["levels"][k]
        rows.append([f"{g(level['pe'] / 1000)} kPa", g(level["measured"]["K"]), g(level["measured"]["alpha"], 3),
                     pm(got["K"], got["KStandardError"]), pm(got["alpha"], got["alphaStandardError"], 3)])
    doc.table(["p_e", "K measured [Pa s]", "α measured", "K calibrated" + ("" if confirmed else " (predicted)"),
               "α calibrated" + ("" if confirmed else " (predicted)")], rows)
    doc.items(cal["limits"] or ["no limits: the design reaches the measured K and α"])
    for level in cal["levels"]:
        png = os.path.join(campaign, "report", f"flowCurves-pe{int(round(level['pe']))}.png")
        if os.path.exists(png):
            dst = os.path.join(rep, "calibration-" + os.path.basename(png))
            shutil.copyfile(png, dst)
            doc.figure(dst, f"Calibration, p_e = {g(level['pe'] / 1000)} kPa: measured (blue) and calibrated (red) "
                            "flow curves, the design points' in grey.")
