#!/usr/bin/env python3
"""The chain's report (workflow/chain.smk, rule report): one page for a process
engineer, as Markdown (report.md beside its PNG figures) and as one self-contained HTML
page (report.html, the same figures embedded as base64 PNG).

    report.py MANIFEST.json

MANIFEST (written by the workflow) names the preset, the stage folders and files. Every
number in the report is read from a stage's own file (flowRule.json, summary.txt,
flowCurve.csv, ...), and the report says which; tests/chain/checkChainReport.py reads
them back from both sides. Figures are drawn by gnuplot (pngcairo), the one plotting
tool of the report (docs/own-code.md says why). Python's standard library only.
"""
import base64
import csv
import datetime
import glob
import html
import json
import math
import os
import re
import subprocess
import sys


# ----------------------------------------------------------------------------- input

def load(path):
    with open(path) as f:
        return json.load(f)


def fit_of(rule_json, law, pe=None):
    """The fit of LAW (and p_e) in a wetgran-fit flowRule.json."""
    for fit in rule_json.get("fits", []):
        if fit.get("law") == law and (pe is None or abs(fit.get("pe", 0) - pe) < 1e-6 * pe):
            return fit
    return None


def par(fit, name):
    p = fit["parameters"][name]
    return p["value"], p.get("standardError", 0.0)


def g(x, digits=4):
    """A number as the report prints it: DIGITS significant digits."""
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "n/a"
    return "%.*g" % (digits, x)


def pm(value, error, digits=4):
    return f"{g(value, digits)} ± {g(error, 2)}"


def read_cells(path):
    """cells.csv of a run: a list of dicts of floats."""
    rows = []
    with open(path) as f:
        for row in csv.DictReader(f):
            rows.append({k: float(v) for k, v in row.items()})
    return rows


def read_rheometer(path):
    """A rheometer CSV (docs/file-formats.md): '#' comments, a header with units, ',' or
    ';' (then a decimal comma is allowed). Returns rows (gammadot_g, eta_g, p_e)."""
    lines = [l for l in open(path, encoding="utf-8", errors="replace")
             if l.strip() and not l.lstrip().startswith("#")]
    delimiter = ";" if lines and lines[0].count(";") > lines[0].count(",") else ","
    header = [h.strip().lower() for h in lines[0].split(delimiter)]

    def column(prefix):
        for i, h in enumerate(header):
            if h.startswith(prefix):
                return i
        return None

    ig, ie, ip = column("gammadot"), column("eta"), column("p_e")
    rows = []
    for line in lines[1:]:
        cells = [c.strip() for c in line.split(delimiter)]
        if delimiter == ";":
            cells = [c.replace(",", ".") for c in cells]
        try:
            rows.append((float(cells[ig]), float(cells[ie]), float(cells[ip]) if ip is not None else 0.0))
        except (ValueError, IndexError, TypeError):
            continue
    return rows


def read_summary(path):
    """summary.txt of the core box: its lines, and the numbers the report quotes."""
    text = open(path).read()
    numbers = {"fillTime": None, "finalFill": None}
    for line in text.splitlines():
        # "label<spaces>value", as scripts/postProcessFill.sh writes it
        if line.startswith("time to fill"):
            numbers["fillTime"] = line[len("time to fill"):].strip()
        elif line.startswith("final fill fraction"):
            numbers["finalFill"] = float(line[len("final fill fraction"):].split()[0])
    return text, numbers


def foam_warnings(path):
    """The messages of the "--> FOAM Warning :" blocks of an OpenFOAM solver's log (the
    lines after "From function" and "in file", up to a blank or unindented line)."""
    found, block = [], None
    for line in open(path, errors="replace"):
        if "FOAM Warning" in line:
            block = []
            continue
        if block is None:
            continue
        s = line.strip()
        if s.startswith(("From function", "in file")):
            continue
        if s and line.startswith((" ", "\t")):
            block.append(s)
            continue
        if block:
            found.append(" ".join(block))
        block = None
    if block:
        found.append(" ".join(block))
    return found


def warnings_in(path):
    """The warning lines of a stage's log."""
    found = []
    if not os.path.exists(path):
        return found
    for line in open(path, errors="replace"):
        s = line.strip()
        if re.search(r"\bwarning\b", s, re.IGNORECASE) or "not converged" in s:
            found.append(s)
    return found


def dem_material(path):
    """The DEM material of a run's resolved configuration (config.toml, every key
    written): the keys of [material], [material.contact] and [material.capillary]."""
    values, section = {}, ""
    if not os.path.exists(path):
        return values
    for line in open(path):
        text = line.split("#", 1)[0].strip()
        if text.startswith("["):
            section = text.strip("[]")
        elif "=" in text and section.startswith("material"):
            key, value = (t.strip() for t in text.split("=", 1))
            values[key] = value.strip('"')
    if values.get("law") == "none":
        for key in ("bridge_volume_nl", "contact_angle_deg", "surface_tension"):
            values[key] = "—"
    return values


# --------------------------------------------------------------------------- figures

GNUPLOT_HEAD = """set terminal pngcairo size {w},{h} font "DejaVu Sans,11"
set output "{out}"
set datafile missing "nan"
"""


def gnuplot(script, out, w=760, h=520):
    full = GNUPLOT_HEAD.format(w=w, h=h, out=out) + script
    run = subprocess.run(["gnuplot"], input=full, text=True, capture_output=True)
    if run.returncode != 0 or not os.path.exists(out):
        raise SystemExit(f"report: gnuplot failed for {out}:\n{run.stderr}\n--- script:\n{full}")
    return out


def q(path):
    return '"' + path.replace('"', '\\"') + '"'


# ---------------------------------------------------------------------- the document

class Document:
    """Blocks rendered both as Markdown and as HTML."""

    def __init__(self):
        self.blocks = []

    def h(self, level, text):
        self.blocks.append(("h", level, text))

    def p(self, text):
        self.blocks.append(("p", text))

    def table(self, header, rows):
        self.blocks.append(("table", header, rows))

    def items(self, lines):
        self.blocks.append(("ul", lines))

    def figure(self, path, caption):
        self.blocks.append(("img", path, caption))

    def code(self, text):
        self.blocks.append(("pre", text))

    def markdown(self):
        out = []
        for b in self.blocks:
            if b[0] == "h":
                out.append("#" * b[1] + " " + b[2])
            elif b[0] == "p":
                out.append(b[1])
            elif b[0] == "table":
                out.append("| " + " | ".join(b[1]) + " |")
                out.append("|" + "---|" * len(b[1]))
                out += ["| " + " | ".join(str(c).replace("|", "\\|") for c in r) + " |" for r in b[2]]
            elif b[0] == "ul":
                out += ["- " + line for line in b[1]] if b[1] else ["- none"]
            elif b[0] == "img":
                out.append(f"![{b[2]}]({os.path.basename(b[1])})")
                out.append(f"*{b[2]}*")
            elif b[0] == "pre":
                out.append("```\n" + b[1].rstrip() + "\n```")
            out.append("")
        return "\n".join(out)

    def html(self, title):
        e = html.escape
        out = ["<!DOCTYPE html>", "<html lang=\"en\"><head><meta charset=\"utf-8\">",
               f"<title>{e(title)}</title>", "<style>",
               "body{font-family:'DejaVu Sans',Arial,sans-serif;max-width:1040px;margin:1em auto;"
               "padding:0 1em;color:#222;line-height:1.4}",
               "table{border-collapse:collapse;margin:.5em 0}td,th{border:1px solid #bbb;"
               "padding:.2em .5em;text-align:left;vertical-align:top}th{background:#eee}",
               "figure{margin:1em 0}figcaption{font-style:italic;color:#444}img{max-width:100%}",
               "pre{background:#f6f6f6;padding:.5em;overflow-x:auto;font-size:90%}",
               "h1{border-bottom:2px solid #8a5a2b}h2{border-bottom:1px solid #ccc;margin-top:1.6em}",
               "</style></head><body>"]
        for b in self.blocks:
            if b[0] == "h":
                out.append(f"<h{b[1]}>{e(b[2])}</h{b[1]}>")
            elif b[0] == "p":
                out.append(f"<p>{inline(b[1])}</p>")
            elif b[0] == "table":
                out.append("<table><tr>" + "".join(f"<th>{inline(c)}</th>" for c in b[1]) + "</tr>")
                out += ["<tr>" + "".join(f"<td>{inline(str(c))}</td>" for c in r) + "</tr>" for r in b[2]]
                out.append("</table>")
            elif b[0] == "ul":
                out.append("<ul>" + "".join(f"<li>{inline(l)}</li>" for l in (b[1] or ["none"])) + "</ul>")
            elif b[0] == "img":
                data = base64.b64encode(open(b[1], "rb").read()).decode()
                out.append(f"<figure><img alt=\"{e(b[2])}\" src=\"data:image/png;base64,{data}\">"
                           f"<figcaption>{e(b[2])}</figcaption></figure>")
            elif b[0] == "pre":
                out.append(f"<pre>{e(b[1])}</pre>")
        # counted by workflow/chain/browserCheck.sh through --dump-dom: every figure shown?
        out.append("<script>window.addEventListener('load',function(){var i=document.images,n=0;"
                   "for(var k=0;k<i.length;k++){if(i[k].complete&&i[k].naturalWidth>0)n++;}"
                   "document.body.setAttribute('data-figures',n+' of '+i.length);"
                   "document.body.setAttribute('data-height',document.documentElement.scrollHeight);});"
                   "</script>")
        out.append("</body></html>")
        return "\n".join(out)


def inline(text):
    """Markdown's `code` and **bold** in HTML."""
    t = html.escape(text)
    t = re.sub(r"`([^`]+)`", r"<code>\1</code>", t)
    return re.sub(r"\*\*([^*]+)\*\*", r"<b>\1</b>", t)


# -------------------------------------------------------------------------- the report

def main():
    if len(sys.argv) != 2:
        sys.exit("usage: report.py MANIFEST.json")
    m = load(sys.argv[1])
    out = m["out"]
    rep = os.path.join(out, "report")
    os.makedirs(rep, exist_ok=True)
    runs = list(m["runs"])
    doc = Document()
    warnings = {}          # text -> the stages that gave it, in the order first seen

    def warn(stage, text):
        # one row per warning, whichever stage repeated it (wetgran-fit repeats the
        # fields' warnings, the carry's are in its JSON and on its stderr)
        text = re.sub(r"^(wetgran-fit: )?warning: (fields: )?", "", text.strip(), flags=re.IGNORECASE)
        text = re.sub(r"^(/\S+?)?fields\.h5: ", "", text)
        stages = warnings.setdefault(text, [])
        if stage not in stages:
            stages.append(stage)

    # --- the files of the stages
    fields = {r: load(os.path.join(out, "fields", r, "summary.json")) for r in runs}
    cells = {r: read_cells(os.path.join(os.path.dirname(m["fields"][r]), "cells.csv")) for r in runs}
    dim_path = os.path.join(out, "fit", "dimensionless", "dimensionlessRule.json")
    dim = load(dim_path)
    carried_path = os.path.join(out, "fit", "carried", "flowRule.json")
    carried = load(carried_path)
    rheo_path = os.path.join(out, "rheometer", "fit", "flowRule.json")
    rheo = load(rheo_path)
    cell_laws = {r: load(os.path.join(out, "fit", f"powerlaw-{r}", "flowRule.json")) for r in runs}
    visc = {pe: load(os.path.join(out, "viscometer", f"pe{pe}", "fit", "flowRule.json")) for pe in m["pe"]}
    boxes = {k: read_summary(os.path.join(out, "corebox", k, "fill", "summary.txt")) for k in m["rules"]}
    target = carried.get("target", {})

    commit = subprocess.run(["git", "-C", m["root"], "rev-parse", "--short=12", "HEAD"],
                            capture_output=True, text=True).stdout.strip() or "unknown"
    dirty = subprocess.run(["git", "-C", m["root"], "status", "--porcelain", "--untracked-files=no"],
                           capture_output=True, text=True).stdout.strip()
    version = subprocess.run([os.path.join(m["bin"], "wetgran-fit"), "--version"],
                             capture_output=True, text=True).stdout.strip()
    now = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")

    # --- title and the material
    title = f"wetgran chain: {m['name']} → {target.get('name', 'target')}"
    doc.h(1, title)
    doc.p(f"Made {now} by `workflow/chain.smk` from the preset `{os.path.relpath(m['preset'], m['root'])}` "
          f"at commit `{commit}`{' (with local changes)' if dirty else ''}. "
          "The chain: DEM split-bottom shear cell → coarse-grained fields → dimensionless flow rule "
          "|τ|/p = μ(I) + c* Bo → carried to the target material → Couette viscometer (OpenFOAM) "
          "→ its flow curve beside the rheometer's → core-box filling with both rules. "
          "Every number below is read from the stage file named beside it.")
    doc.h(2, "Material and preset")
    doc.table(["", ""], [
        ["target material", f"{target.get('name', '?')} (`{os.path.relpath(m['target'], m['root'])}`)"],
        ["grain diameter, density", f"{g(carried['flowRule']['muICoeffs']['dP'] * 1e3)} mm, "
                                    f"{g(carried['flowRule']['muICoeffs']['rhoP'])} kg/m³"],
        ["bridge force at contact F_c", f"{g(target.get('maxBridgeForce'))} N"],
        ["rheometer data", f"`{os.path.relpath(m['rheometer'], m['root']) if m['rheometer'].startswith(m['root']) else m['rheometer']}`"],
        ["DEM runs", ", ".join(f"`{r}` ({'reused: ' + m['reuse'][r] if r in m['reuse'] else os.path.relpath(m['runs'][r], m['root'])})" for r in runs)],
        ["viscometer", f"p_e = {', '.join(str(p) for p in m['pe'])} Pa; γ̇_g = {', '.join(str(x) for x in m['viscometerRates'])} 1/s"],
        ["core box", f"`Allrun {m['coreboxOptions']}`; rheometer power law at p_e = {m['coreboxPe']} Pa"],
    ])

    # --- the DEM runs: material, band, |tau|(p), eta(I)
    doc.h(2, "The DEM rheometer: shear band and local rheology")
    rows = []
    for r in runs:
        mat = dem_material(os.path.join(os.path.dirname(m["fields"][r]), "config.toml"))
        rows.append([f"`{r}`"] + [mat.get(k, "?") for k in
                    ("diameter_mm", "density", "friction_coefficient", "law", "bridge_volume_nl",
                     "contact_angle_deg", "surface_tension")])
    doc.table(["run", "d [mm]", "ρ_P [kg/m³]", "Coulomb friction μ_C", "capillary law",
               "V_b [nl]", "θ [°]", "γ [N/m]"], rows)
    rows = []
    for r in runs:
        f = fields[r]
        rows.append([f"`{r}`", f.get("shearBandVerdict") or "not recorded",
                     f.get("shearBandVerdictText") or "", str(f["cells"])])
        for w in f.get("averagingWarnings", []):
            warn(f"fields {r}", w)
    doc.table(["run", "shear-band verdict", "what the run said", "cells"], rows)
    for r in runs:
        png = os.path.join(rep, f"band-{r}.png")
        band = os.path.join(out, "fields", r, "band.dat")
        gnuplot(f"""set title "{r}: omega/Omega (0 at rest, 1 turning with the outer wall)"
set xlabel "r [mm]"; set ylabel "z [mm]"
set cblabel "omega/Omega"; set cbrange [0:1]
set palette defined (0 "#2b3a67", 0.5 "#f0e6c8", 1 "#b2182b")
set size ratio -1
plot {q(band)} using 1:2:3 with image notitle
""", png, 900, 420)
        doc.figure(png, f"Shear band of `{r}`: ω/Ω of the coarse-grained cells over r and z "
                        f"(from {os.path.relpath(m['fields'][r], out) if m['fields'][r].startswith(out) else m['fields'][r]}, /cells/omega).")

    rule = dim["rule"]
    muS, muS_e = par(rule, "muS")
    mu2, mu2_e = par(rule, "mu2")
    I0, I0_e = par(rule, "I0")
    cS, cS_e = par(rule, "cStar")
    threshold = 0.0
    mth = re.search(r"strain-rate threshold ([-+0-9.eE]+)", dim.get("selection", ""))
    if mth:
        threshold = float(mth.group(1))
    by_file = {os.path.abspath(x["file"]): x for x in dim.get("runs", [])}
    colours = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd"]
    plots, plots_eta = [], []
    for i, r in enumerate(runs):
        dat = os.path.join(rep, f"cells-{r}.dat")
        with open(dat, "w") as f:
            f.write("# p [Pa]  |tau| [Pa]  I  eta [Pa s]  selected (flags 0, gammadot >= threshold)\n")
            for c in cells[r]:
                sel = int(c["flags"]) == 0 and c["gammadot"] >= threshold and c["p"] > 0
                f.write("%g %g %g %g %d\n" % (c["p"], c["tau"], c["I"], c["eta"], sel))
        info = by_file.get(os.path.abspath(m["fields"][r]), {})
        d = info.get("particleDiameter") or fields[r].get("particleDiameter") or 1.0
        Fc = info.get("maxBridgeForce") or 0.0
        c_run = cS * Fc / (d * d)
        sel_I = sorted(c["I"] for c in cells[r] if int(c["flags"]) == 0 and c["gammadot"] >= threshold and c["I"] > 0)
        Imed = sel_I[len(sel_I) // 2] if sel_I else I0
        mu_med = muS + (mu2 - muS) / (I0 / Imed + 1)
        col = colours[i % len(colours)]
        plots.append(f"{q(dat)} using 1:($5==1?$2:1/0) with points pt 7 ps 0.7 lc rgb '{col}' title '{r}: cells of the fit'")
        plots.append(f"{q(dat)} using 1:($5==0?$2:1/0) with points pt 6 ps 0.5 lc rgb '#aaaaaa' notitle")
        plots.append(f"{g(mu_med, 6)}*x + {g(c_run, 6)} with lines lw 2 lc rgb '{col}' "
                     f"title 'rule: mu(I_{{med}}) p + c*F_c/d^2 = {g(mu_med, 3)} p + {g(c_run, 3)} Pa'")
        law = fit_of(cell_laws[r], "powerLawI")
        plots_eta.append(f"{q(dat)} using 3:($5==1?$4:1/0) with points pt 7 ps 0.7 lc rgb '{col}' title '{r}: cells'")
        if law:
            K, _ = par(law, "K")
            a, _ = par(law, "alpha")
            plots_eta.append(f"{g(K, 8)}*x**(-{g(a, 8)}) with lines lw 2 lc rgb '{col}' "
                             f"title '{r}: eta = {g(K, 3)} I^-{g(a, 3)} Pa s'")
    png = os.path.join(rep, "tau-p.png")
    gnuplot("""set title "|tau| over p in the DEM cells, with the fitted rule"
set xlabel "p [Pa]"; set ylabel "|tau| [Pa]"; set key top left
set xrange [0:*]; set yrange [0:*]
plot """ + ", ".join(plots) + "\n", png)
    doc.figure(png, "|τ| over p of the DEM cells (filled: the cells the fit used; open: left out — "
                    "wall layer, too few particles, quasi-static) and the dimensionless rule at the "
                    "median I of each run, with its cohesion c = c* F_c/d² of that run.")
    png = os.path.join(rep, "eta-I.png")
    gnuplot("""set title "eta over I in the DEM cells, with the cells' power law"
set logscale xy; set format x "10^{%L}"; set format y "10^{%L}"
set xlabel "I"; set ylabel "eta [Pa s]"; set key top right
plot """ + ", ".join(plots_eta) + "\n", png)
    doc.figure(png, "η over I of the DEM cells and their power law η = K I^−α "
                    "(`wetgran-fit powerlaw` of each run's cells, law powerLawI).")
    rows = []
    for r in runs:
        law = fit_of(cell_laws[r], "powerLawI")
        if law:
            rows.append([f"`{r}`", pm(*par(law, "K")), pm(*par(law, "alpha")), str(law.get("points")),
                         f"fit/powerlaw-{r}/flowRule.json"])
    doc.table(["run", "K [Pa s] (η at I = 1)", "α", "cells", "from"], rows)

    # --- the rule
    doc.h(2, "The fitted flow rule and where it holds")
    doc.p(f"Dimensionless rule (`wetgran-fit dimensionless`, law muIBond, {rule.get('points')} cells, "
          f"R² = {g(rule.get('rSquared'), 3)}): |τ|/p = μ_s + (μ_2 − μ_s)/(I_0/I + 1) + c* Bo, "
          "Bo = F_c/(p d²). Carried to the target (`wetgran-fit carry`): μ(I) unchanged, "
          "c = c* F_c/d² with the target's F_c and d — the `muI` rule the viscometer and the core box run.")
    cf = carried["fits"][0]
    c_val, c_err = par(cf, "c")
    doc.table(["parameter", "dimensionless rule", "carried to the target", "from"], [
        ["μ_s", pm(muS, muS_e), pm(*par(cf, "muS")), "fit/dimensionless/dimensionlessRule.json, fit/carried/flowRule.json"],
        ["μ_2", pm(mu2, mu2_e), pm(*par(cf, "mu2")), ""],
        ["I_0", pm(I0, I0_e), pm(*par(cf, "I0")), ""],
        ["c* (dimensionless cohesion)", pm(cS, cS_e), "", ""],
        ["c [Pa]", "", pm(c_val, c_err), ""],
    ])
    dr, tr = rule.get("dataRange", {}), target
    doc.table(["range of validity", "fitted on (DEM cells)", "the target's (viscometer, core box)"], [
        ["I", f"{g(dr.get('I', {}).get('min'), 3)} – {g(dr.get('I', {}).get('max'), 3)}",
         f"{g(tr.get('I', {}).get('min'), 3)} – {g(tr.get('I', {}).get('max'), 3)}" if tr.get("I") else "not checked"],
        ["Bo", f"{g(dr.get('Bo', {}).get('min'), 3)} – {g(dr.get('Bo', {}).get('max'), 3)}",
         f"{g(tr.get('Bo', {}).get('min'), 3)} – {g(tr.get('Bo', {}).get('max'), 3)}"],
    ])
    doc.p("The carry's assumptions:")
    doc.items(carried.get("assumptions", []))
    doc.p("The carry's warnings:")
    doc.items(carried.get("warnings", []))
    for w in carried.get("warnings", []):
        warn("carry", w)

    # --- the viscometer against the rheometer
    doc.h(2, "Viscometer flow curve against the rheometer's")
    rheo_rows = read_rheometer(m["rheometer"])
    plots = []
    sym = {0: (7, "#1f77b4"), 1: (5, "#d62728"), 2: (9, "#2ca02c")}
    table = []
    for i, pe in enumerate(m["pe"]):
        pt, col = sym.get(i, (7, "#333333"))
        curve = os.path.join(out, "viscometer", f"pe{pe}", "flowCurve.csv")
        rdat = os.path.join(rep, f"rheometer-pe{pe}.dat")
        with open(rdat, "w") as f:
            for gd, eta, p in rheo_rows:
                if abs(p - pe) <= 0.05 * pe:
                    f.write("%g %g\n" % (gd, eta))
        vdat = os.path.join(rep, f"viscometer-pe{pe}.dat")
        with open(curve) as f, open(vdat, "w") as d:
            for row in csv.reader(f):
                try:
                    d.write("%g %g\n" % (float(row[0]), float(row[2])))
                except (ValueError, IndexError):
                    continue          # the header
        vf = fit_of(visc[pe], "powerLaw", pe) or fit_of(visc[pe], "powerLaw")
        rf = fit_of(rheo, "powerLaw", pe)
        plots.append(f"{q(rdat)} using 1:2 with points pt 6 ps 0.6 lc rgb '{col}' title 'rheometer, {g(pe / 1000)} kPa'")
        plots.append(f"{q(vdat)} using 1:2 with points pt {pt} ps 1.4 lc rgb '{col}' "
                     f"title 'viscometer (carried rule), {g(pe / 1000)} kPa'")
        row = [f"{g(pe / 1000)} kPa"]

        def power_law(fit, source, dash):
            """The line and the table cells of one power-law fit (None: no fit there)."""
            if not fit:
                return None, ["no fit", "no fit"]
            K, K_e = par(fit, "K")
            a, a_e = par(fit, "alpha")
            plots.append(f"{g(K, 8)}*x**(-{g(a, 8)}) with lines lw 2 dt {dash} lc rgb '{col}' "
                         f"title 'fit to the {source}: K = {g(K, 4)}, alpha = {g(a, 4)}'")
            return (K, a), [pm(K, K_e), pm(a, a_e)]

        vis, cells_v = power_law(vf, "viscometer", 1)
        rhe, cells_r = power_law(rf, "rheometer", 2)
        row += cells_v + cells_r
        if not rf:
            warn("rheometer", f"the rheometer file has no p_e = {pe} Pa level: no comparison there")
        if vis and rhe:
            row += [g(vis[0] / rhe[0], 3), g(vis[1] / rhe[1], 3)]
        else:
            row += ["n/a", "n/a"]
        table.append(row)
        details = os.path.join(out, "viscometer", f"pe{pe}", "flowCurveDetails.csv")
        if os.path.exists(details):
            with open(details) as f:
                for d in csv.DictReader(f):
                    change = d.get("torqueChange")
                    if change and float(change) > 1e-6:
                        warn(f"viscometer {pe}", f"γ̇_g = {d.get('gammaDot_g')} 1/s not converged "
                                                 f"(torque change {change} over the last 10 % of iterations)")
    png = os.path.join(rep, "flow-curve.png")
    gnuplot("""set title "Global flow curve eta_g(gammadot_g): viscometer with the carried rule and rheometer"
set logscale xy; set xrange [0.2:400]
set xlabel "gammadot_g = U_i/b [1/s]"; set ylabel "eta_g = tau_g/gammadot_g [Pa s]"
set key bottom left font ",9"
plot """ + ", ".join(plots) + "\n", png, 860, 620)
    doc.figure(png, "η_g over γ̇_g: the Couette viscometer (OpenFOAM, simpleFoam) running the carried "
                    "rule, the rheometer's data, and the power law η_g = K γ̇_g^−α fitted to each the "
                    f"same way (`wetgran-fit powerlaw {m['powerlawFit']}`).")
    doc.p("K (η_g at γ̇_g = 1/s) and α of the viscometer's flow curve and of the rheometer's, "
          "side by side (from `viscometer/pe<p_e>/fit/flowRule.json` and `rheometer/fit/flowRule.json`):")
    doc.table(["p_e", "K viscometer [Pa s]", "α viscometer", "K rheometer [Pa s]", "α rheometer",
               "K ratio (viscometer/rheometer)", "α ratio"], table)
    doc.p("How to read it: a K ratio below 1 means the carried rule gives the material a lower "
          "viscosity (shear stress) at the same γ̇_g than the rheometer measured; an α ratio near 1 "
          "means the same shape of flow curve. The rule's μ(I) is that of the DEM grains (their "
          "friction coefficient and shape, see the carry's assumptions), so K follows the DEM "
          "material's friction, not F35's; the cohesion is the part the dimensionless rule carries.")

    # --- the core box
    doc.h(2, "Core-box filling with both rules")
    plots = []
    rows = []
    names = {"fitted": "carried DEM rule (muI)",
             "rheometer": f"rheometer power law at {g(m['coreboxPe'] / 1000)} kPa (granularPowerLaw)"}
    for i, k in enumerate(m["rules"]):
        csvp = os.path.join(out, "corebox", k, "fill", "fillFraction.csv")
        plots.append(f"{q(csvp)} using 1:3 every ::1 with lines lw 2 lc rgb '{colours[i]}' title '{names[k]}'")
        text, nums = boxes[k]
        rows.append([names[k], nums["fillTime"] or "n/a", g(nums["finalFill"]), f"corebox/{k}/fill/summary.txt"])
        for line in text.splitlines():
            if re.search(r"warning|not physical", line, re.IGNORECASE):
                warn(f"corebox {k}", line.strip())
    png = os.path.join(rep, "corebox-fill.png")
    gnuplot("""set title "Core box: fill fraction over time"
set datafile separator ","
set xlabel "t [s]"; set ylabel "fill fraction of the box"; set key bottom right
set yrange [0:1.05]
plot """ + ", ".join(plots) + "\n", png)
    doc.figure(png, "Fill fraction of the core box over time, interFoam with each flow rule.")
    doc.table(["flow rule", "time to fill", "final fill fraction", "from"], rows)
    for i, k in enumerate(m["rules"]):
        snap = os.path.join(out, "corebox", k, "fill", "alphaSnapshots.png")
        if os.path.exists(snap):
            dst = os.path.join(rep, f"corebox-snapshots-{k}.png")
            with open(snap, "rb") as s, open(dst, "wb") as d:
                d.write(s.read())
            doc.figure(dst, f"Sand fraction in the core box at the written times, {names[k]} "
                            "(white: air, brown: sand; grey: core print; red: vents).")
        else:
            warn(f"corebox {k}", "no snapshots (alphaSnapshots.png) were drawn")
    for k in m["rules"]:
        doc.p(f"`corebox/{k}/fill/summary.txt` ({names[k]}):")
        doc.code(boxes[k][0])

    # --- warnings
    for log in sorted(glob.glob(os.path.join(m["logs"], "*.log"))):
        stage = os.path.basename(log)[:-4].replace("-", " ")
        for w in warnings_in(log):
            warn(stage, w)
    solver_logs = glob.glob(os.path.join(out, "corebox", "*", "case", "log.interFoam")) + \
        glob.glob(os.path.join(out, "viscometer", "pe*", "case", "sweep", "chain", "log.*", "log.simpleFoam"))
    for log in sorted(solver_logs):
        stage = os.path.relpath(log, out).split(os.sep)
        for w in foam_warnings(log):
            warn(f"{stage[0]} {stage[1]} ({stage[-1][4:]})", w)
    # --- the calibration of the DEM parameters (issue 16), where the preset names a campaign
    if m.get("calibration"):
        sys.path.append(os.path.join(m["root"], "workflow", "calibration"))
        from chainSection import add_calibration_section
        add_calibration_section(doc, m["calibration"], rep, load, g, pm)

    doc.h(2, "Every warning the stages gave")
    doc.table(["stage", "warning"], [[", ".join(st), w] for w, st in warnings.items()] or [["—", "none"]])

    # --- provenance
    doc.h(2, "What made this report")
    times = []
    for t in sorted(glob.glob(os.path.join(m["times"], "*.seconds"))):
        times.append([os.path.basename(t)[:-8].replace("_", " "), open(t).read().strip() + " s"])
    doc.p(f"Commit `{commit}`{' with local changes' if dirty else ''}; `{version}`; binaries from "
          f"`{m['bin']}`, OpenFOAM library from `{m['lib']}`; results in `{out}`. "
          "The last time each stage ran (wall clock, on the machine as it was then):")
    doc.table(["stage", "time"], times)
    doc.p(f"The preset (`{m['preset']}`):")
    doc.code(m["presetText"])
    for r in runs:
        cfg = os.path.join(os.path.dirname(m["fields"][r]), "config.toml")
        if os.path.exists(cfg):
            doc.p(f"The DEM run `{r}`'s resolved configuration (`{cfg}`):")
            doc.code(open(cfg).read())

    with open(os.path.join(rep, "report.md"), "w") as f:
        f.write(doc.markdown())
    with open(os.path.join(rep, "report.html"), "w") as f:
        f.write(doc.html(title))
    print(f"report: {os.path.join(rep, 'report.html')} ({len(warnings)} warnings)")


if __name__ == "__main__":
    main()
