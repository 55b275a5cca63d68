# A calibration campaign (issue 16; docs/calibration.md): which DEM parameters make the
# DEM material, carried to the target and through the Couette viscometer, flow like a
# rheometer's measured curves. For every point of a small design over mu_C, the rolling
# friction, V_b and theta (workflow/calibration/design.py): one DEM run under the lid per
# p_e level, their dimensionless rule, carried to the target, the viscometer's flow
# curve per p_e and its power law (K, alpha). Then a response surface of log K and alpha
# over the design (wetgran-fit calibrate, rheology/calibration/), its best point by least
# squares in log eta_g against the measurement, that point run to confirm it, and a
# report: measured and calibrated flow curves, parameters with uncertainties.
#
#   snakemake -s workflow/calibration.smk --cores 2 --config preset=cases/calibration/F35_sodium_silicate.yaml
#   ... -n                                             # what would run
#   ... --config preset=... rheometer=my.csv           # own measurement
#
# Results in runs/calibration/NAME/ (or out=DIR). The DEM binary is frozen at the
# campaign's first start (OUT/bin/wetgran-dem): rebuilding the tree does not rerun a
# campaign of hours (delete OUT/bin to take the new one); a rebuilt wetgran-fit reruns
# the surrogate and what follows, not the per-point fits and viscometers before it
# (nor does a rebuilt OpenFOAM library)
# (delete OUT/fit and OUT/viscometer to redo those). An interrupted campaign
# continues where it stopped, each DEM run from its checkpoint (workflow/rules/demRuns.smk).
import json
import os
import shutil
import sys
import tomllib

import yaml

include: "rules/frozenBinaries.smk"

ROOT = os.path.abspath(os.path.join(workflow.basedir, ".."))
sys.path.insert(0, os.path.join(ROOT, "workflow", "calibration"))
import design as calibration_design  # noqa: E402


def checkout_path(path):
    """A path of a preset or an override: absolute, else from the checkout if it is
    there, else from the folder snakemake runs in."""
    if os.path.isabs(path):
        return path
    inside = os.path.join(ROOT, path)
    return inside if os.path.exists(inside) else os.path.abspath(path)


PRESET_FILE = checkout_path(str(config.get("preset", "cases/calibration/F35_sodium_silicate.yaml")))
if not os.path.isfile(PRESET_FILE):
    raise WorkflowError(f"calibration: no preset file {PRESET_FILE} (cases/calibration/*.yaml)")
with open(PRESET_FILE) as f:
    C = yaml.safe_load(f)
for key in ("rheometer", "target", "out", "fit_bin", "lib", "dem_bin"):
    if key in config:
        C[key] = str(config[key])

NAME = C["name"]
OUT = checkout_path(C.get("out", os.path.join("runs", "calibration", NAME)))
FIT_BIN = checkout_path(C.get("fit_bin", os.path.join("build", "bin")))
FIT = os.path.join(FIT_BIN, "wetgran-fit")
LIB = checkout_path(C.get("lib", os.path.join("build", "lib")))
FOAMLIB = os.path.join(LIB, "libwetgranViscosityModels.so")
if not os.path.isfile(FOAMLIB):
    raise WorkflowError(f"calibration: no {FOAMLIB} (build with -DWETGRAN_OPENFOAM=ON, or lib=DIR)")
TARGET = checkout_path(C["target"])
RHEOMETER = checkout_path(C["rheometer"])
DEM_PRESET = checkout_path(C["dem"]["preset"])
THREADS = int(C["dem"].get("threads", 1))
POWERLAW_FIT = C.get("powerlaw_fit", "--gammadot-min 0.4 --gammadot-max 200")
SCRIPTS = os.path.join(ROOT, "workflow", "calibration")
CHAIN_SCRIPTS = os.path.join(ROOT, "workflow", "chain")

# The DEM binary, frozen at the first start (see the header; workflow/rules/frozenBinaries.smk):
# BIN of demRuns.smk.
BIN = frozen_binaries(checkout_path(C.get("dem_bin", os.path.join("build", "bin"))), os.path.join(OUT, "bin"),
                      names=("wetgran-dem",))
RUNS = os.path.join(OUT, "dem")
KEEP = os.path.join(OUT, "kept")
PROPOSAL = os.path.join(OUT, "surrogate", "calibration.json")   # the surrogate's best point
FINAL = os.path.join(OUT, "calibration", "calibration.json")    # with the confirmation run


def rheometer_levels(path):
    """The p_e levels [Pa] of a rheometer CSV (its column p_e[Pa])."""
    levels = []
    with open(path) as f:
        header = None
        for line in f:
            if line.startswith("#") or not line.strip():
                continue
            cols = [c.strip() for c in line.split(",")]
            if header is None:
                header = cols
                if "p_e[Pa]" not in header:
                    raise WorkflowError(f"calibration: {path}: no column p_e[Pa]; the campaign "
                                        f"needs the pressure of every curve (docs/file-formats.md)")
                continue
            p = int(round(float(cols[header.index("p_e[Pa]")])))
            if p not in levels:
                levels.append(p)
    return levels


if str(C["rheometer"]) == "truth" and not C.get("pe"):
    raise WorkflowError(f"calibration: {PRESET_FILE}: rheometer: truth needs the p_e levels in 'pe'")
PE = [int(p) for p in (C.get("pe") or rheometer_levels(RHEOMETER))]
if not PE or any(not (0 < p <= 10_000_000) for p in PE):
    raise WorkflowError(f"calibration: {PRESET_FILE}: pe = {PE}; need levels in (0, 1e7] Pa")

try:
    BOX, POINTS = calibration_design.design(PRESET_FILE, C)
except calibration_design.DesignError as e:
    raise WorkflowError(f"calibration: {e}")
POINT = {name: (x, values) for name, x, values in POINTS}
NAMES = list(POINT)


def toml_chain(path, seen=()):
    """The resolved tables of a DEM configuration and its bases (base = "..."), later
    files over earlier ones, as the DEM reader lays them."""
    with open(path, "rb") as f:
        data = tomllib.load(f)
    merged = {}
    if "base" in data and path not in seen:
        merged = toml_chain(os.path.join(os.path.dirname(path), data["base"]), seen + (path,))

    def lay(dst, src):
        for k, v in src.items():
            if isinstance(v, dict):
                lay(dst.setdefault(k, {}), v)
            else:
                dst[k] = v
    lay(merged, data)
    return merged


def target_bridge_force():
    """F_c = 2 pi (d/2) gamma cos theta of the target [N] and its d [m] (the carry's
    F_c, docs/rheology.md, 'Carrying a rule to a material')."""
    with open(TARGET, "rb") as f:
        t = tomllib.load(f)
    d = float(t["grain"]["diameter_mm"]) * 1e-3
    gamma = float(t["binder"]["surface_tension"])
    theta = float(t["binder"]["contact_angle_deg"])
    import math
    return math.pi * d * gamma * math.cos(math.radians(theta)), d


def surface_tension(theta_deg):
    """The DEM liquid's surface tension: the preset's number, or (match) the one that
    makes the DEM's Bo = F_c/(p d^2) with F_c = 2 pi R gamma cos theta (Eq. 11 at contact)
    equal to the target's at every p: gamma = F_c,target d_DEM / (pi d_target^2 cos theta)."""
    import math
    setting = C["dem"].get("surface_tension", "match")
    if setting != "match":
        return float(setting)
    fc, d_target = target_bridge_force()
    d_dem = float(toml_chain(DEM_PRESET).get("material", {}).get("diameter_mm", 2.0)) * 1e-3
    gamma = fc * d_dem / (math.pi * d_target ** 2 * math.cos(math.radians(theta_deg)))
    if not (0.0 < gamma <= 1.0):
        raise WorkflowError(
            f"calibration: {PRESET_FILE}: matching the target's Bond number at theta = "
            f"{theta_deg:g} deg needs a surface tension of {gamma:.3g} N/m, outside the DEM's "
            f"(0, 1] (material.capillary.surface_tension): lower factors.theta_deg.high, or "
            f"set dem.surface_tension to a number")
    return gamma


def run_name(point, pe):
    return f"{point}-pe{pe}"


def split_run(name):
    point, pe = name.rsplit("-pe", 1)
    return point, int(pe)


FIXED = {k: float(v) for k, v in (C.get("fixed") or {}).items()}
TRUTH = {k: float(v) for k, v in (C.get("truth") or {}).items()}
for key in calibration_design.FACTOR_KEYS:
    if key not in POINT[NAMES[0]][1] and key not in FIXED:
        raise WorkflowError(f"calibration: {PRESET_FILE}: {key} is neither a factor nor in 'fixed'; "
                            f"every run needs {', '.join(calibration_design.FACTOR_KEYS)}")
for key in FIXED:
    if key in POINT[NAMES[0]][1] or key not in calibration_design.FACTOR_KEYS:
        raise WorkflowError(f"calibration: {PRESET_FILE}: fixed.{key}: not a DEM parameter of the campaign, "
                            f"or a factor too; allowed: the keys of {', '.join(calibration_design.FACTOR_KEYS)} "
                            f"that are not factors")
# A preset with `truth` (the test's, cases/calibration/tiny.yaml) measures its own
# "rheometer": the chain run at those parameters (runs truth-pe..., their viscometer curves).
if str(C["rheometer"]) == "truth":
    if sorted(TRUTH) != sorted(n for n, *_ in BOX):
        raise WorkflowError(f"calibration: {PRESET_FILE}: rheometer: truth needs 'truth' with a value "
                            f"of every factor ({', '.join(n for n, *_ in BOX)})")
    RHEOMETER = os.path.join(OUT, "truth", "rheometer.csv")


def parameters_of(name):
    """The physical parameters of a run: a design point's, the surrogate's proposal
    (confirm-pe..., read when the run is configured) or the preset's truth, each with the
    preset's fixed values of the parameters that are no factors."""
    point, _ = split_run(name)
    if point == "confirm":
        with open(PROPOSAL) as f:
            varied = json.load(f)["parameters"]
    elif point == "truth":
        varied = TRUTH
    else:
        varied = POINT[point][1]
    return {**FIXED, **varied}


def preset(name):
    return DEM_PRESET, None, THREADS


def overrides(name):
    """The campaign's parameters over the DEM preset, as TOML (docs/configuration.md).
    The rolling spring k_r is the tangential one's, 12 N/m before the kappa scaling
    (which keeps k_r/k_n: dem/config/contactStiffness.hpp)."""
    v = parameters_of(name)
    _, pe = split_run(name)
    return (f"[material.contact]\nfriction_coefficient = {v['mu_c']!r}\n"
            f"rolling_stiffness = 12.0\nrolling_friction_coefficient = {v['mu_r']!r}\n"
            f"[material.capillary]\nlaw = \"willett_simple\"\n"
            f"bridge_volume_nl = {v['vb_nl']!r}\ncontact_angle_deg = {v['theta_deg']!r}\n"
            f"surface_tension = {surface_tension(v['theta_deg'])!r}\n"
            f"[lid]\npressure_kpa = {pe / 1000.0!r}\n")


onstart:
    print(f"[calibration] {NAME} ({PRESET_FILE}): {len(NAMES)} design points x {len(PE)} "
          f"p_e levels {PE} Pa = {len(NAMES) * len(PE)} DEM runs (+ {len(PE)} to confirm); "
          f"target {TARGET}; rheometer {RHEOMETER}; results in {OUT}")


localrules: all, configure, configureSpecial, truthRheometer, dimensionless, carry, designTable, surrogate, confirmTable, confirmation, calibrated, report, proposalReport, keepCampaign


rule all:
    input:
        os.path.join(OUT, "report", "calibration.md"),


include: "rules/demRuns.smk"

ruleorder: configureSpecial > configure


rule configureSpecial:
    # the surrogate's best point (confirm) or the test's truth, configured as the design
    # points are (overrides())
    input:
        lambda w: [PROPOSAL] if w.special == "confirm" else [],
    output:
        os.path.join(RUNS, "{special}-pe{pe}.toml"),
    wildcard_constraints:
        special="confirm|truth",
        pe=r"\d+",
    run:
        name = f"{wildcards.special}-pe{wildcards.pe}"
        with open(output[0], "w") as f:
            f.write(f'base = "{DEM_PRESET}"\nname = "{name}"\n' + overrides(name))


rule truthRheometer:
    # the truth's viscometer curves as one rheometer CSV (flowCurve.csv has its columns)
    input:
        expand(os.path.join(OUT, "viscometer", "truth", "pe{pe}", "flowCurve.csv"), pe=PE),
    output:
        os.path.join(OUT, "truth", "rheometer.csv"),
    run:
        rows = []
        for path in input:
            with open(path) as f:
                lines = [l for l in f.read().splitlines() if l.strip()]
            header, rows = lines[0], rows + lines[1:]
        with open(output[0], "w") as f:
            f.write(f"# the chain's own flow curves at the truth {json.dumps(TRUTH)} "
                    f"(workflow/calibration.smk, rule truthRheometer)\n" + header + "\n" + "\n".join(rows) + "\n")


def fields(point):
    return [os.path.join(RUNS, run_name(point, p), "fields.h5") for p in PE]


rule dimensionless:
    # |tau|/p = mu(I) + c* Bo over the point's runs at every p_e (docs/rheology.md); a
    # c* < 0 refitted with c* = 0 (workflow/calibration/pointRule.sh)
    input:
        fields=lambda w: fields(w.point),
        script=os.path.join(SCRIPTS, "pointRule.sh"),
    output:
        os.path.join(OUT, "fit", "{point}", "dimensionless", "dimensionlessRule.json"),
    log:
        os.path.join(OUT, "logs", "dimensionless-{point}.log"),
    params:
        options=str(C.get("dimensionless_fit", "") or ""),
        out=lambda w: os.path.join(OUT, "fit", w.point, "dimensionless"),
    shell:
        "{input.script} {FIT} {params.out} '{params.options}' {input.fields} > {log} 2>&1"


rule carry:
    input:
        rule=rules.dimensionless.output,
        target=TARGET,
    output:
        rule=os.path.join(OUT, "fit", "{point}", "carried", "flowRule"),
        json=os.path.join(OUT, "fit", "{point}", "carried", "flowRule.json"),
    log:
        os.path.join(OUT, "logs", "carry-{point}.log"),
    params:
        out=lambda w: os.path.join(OUT, "fit", w.point, "carried"),
    shell:
        "{FIT} carry {input.rule} --target {input.target} -o {params.out} > {log} 2>&1"


COUETTE = os.path.join(ROOT, "cases", "couetteViscometer")
COUETTE_FILES = [os.path.join(COUETTE, f) for f in (
    "Allrun", "Allsweep", "caseFunctions", "parameters", "0/U", "0/p",
    "constant/transportProperties", "constant/turbulenceProperties", "system/blockMeshDict",
    "system/controlDict", "system/fvSchemes", "system/fvSolution")]


rule viscometer:
    # the chain's viscometer stage (workflow/chain/viscometer.sh): Couette sweep with the
    # carried rule, then the flow curve's power law, fitted as the rheometer's
    input:
        rule=rules.carry.output.rule,
        case=COUETTE_FILES,
    output:
        curve=os.path.join(OUT, "viscometer", "{point}", "pe{pe}", "flowCurve.csv"),
        fit=os.path.join(OUT, "viscometer", "{point}", "pe{pe}", "fit", "flowRule.json"),
    log:
        os.path.join(OUT, "logs", "viscometer-{point}-pe{pe}.log"),
    params:
        parameters=" ".join(f"{k}={v}" for k, v in ((C.get("viscometer") or {}).get("parameters") or {}).items()),
        rates=" ".join(str(r) for r in C["viscometer"]["rates"]),
        out=lambda w: os.path.join(OUT, "viscometer", w.point, f"pe{w.pe}"),
    shell:
        "nice -n 10 {CHAIN_SCRIPTS}/viscometer.sh {ROOT} {LIB} {FIT} {params.out} {input.rule} {wildcards.pe} "
        "'{params.rates}' '{POWERLAW_FIT}' {params.parameters} > {log} 2>&1"


def table_manifest(points, coded):
    return json.dumps({
        "factors": [[n, lo, hi, sc] for n, lo, hi, sc in BOX],
        "points": [{"name": p, "x": list(coded(p)),
                    "fits": {str(pe): os.path.join(OUT, "viscometer", p, f"pe{pe}", "fit", "flowRule.json")
                             for pe in PE}} for p in points]})


rule designTable:
    input:
        expand(os.path.join(OUT, "viscometer", "{point}", "pe{pe}", "fit", "flowRule.json"), point=NAMES, pe=PE),
        script=os.path.join(SCRIPTS, "designTable.py"),
    output:
        os.path.join(OUT, "surrogate", "design.csv"),
    params:
        manifest=table_manifest(NAMES, lambda p: POINT[p][0]),
    run:
        manifest = output[0] + ".manifest.json"
        with open(manifest, "w") as f:
            f.write(params.manifest)
        shell("python3 {input.script} " + manifest + " {output}")


rule surrogate:
    # the response surfaces, their best point and its uncertainty (rheology/calibration/)
    input:
        design=rules.designTable.output,
        rheometer=RHEOMETER,
        fit=FIT,
    output:
        PROPOSAL,
    log:
        os.path.join(OUT, "logs", "surrogate.log"),
    params:
        terms=(C.get("surrogate") or {}).get("terms", "linear+curvature"),
        out=os.path.join(OUT, "surrogate"),
    shell:
        "{input.fit} calibrate {input.design} --rheometer {input.rheometer} --terms '{params.terms}' "
        "{POWERLAW_FIT} -o {params.out} > {log} 2>&1; status=$?; cat {log}; exit $status"


def proposal_coded(_):
    with open(PROPOSAL) as f:
        coded = json.load(f)["best"]["coded"]
    return [coded[n] for n, *_ in BOX]


rule confirmTable:
    input:
        fits=expand(os.path.join(OUT, "viscometer", "confirm", "pe{pe}", "fit", "flowRule.json"), pe=PE),
        proposal=PROPOSAL,
        script=os.path.join(SCRIPTS, "designTable.py"),
    output:
        os.path.join(OUT, "calibration", "confirm.csv"),
    run:
        manifest = output[0] + ".manifest.json"
        with open(manifest, "w") as f:
            f.write(table_manifest(["confirm"], proposal_coded))
        shell("python3 {input.script} " + manifest + " {output}")


rule confirmation:
    input:
        design=rules.designTable.output,
        confirm=rules.confirmTable.output,
        rheometer=RHEOMETER,
        fit=FIT,
    output:
        FINAL,
    log:
        os.path.join(OUT, "logs", "confirmation.log"),
    params:
        terms=(C.get("surrogate") or {}).get("terms", "linear+curvature"),
        out=os.path.join(OUT, "calibration"),
    shell:
        "{input.fit} calibrate {input.design} --rheometer {input.rheometer} --confirm {input.confirm} "
        "--terms '{params.terms}' {POWERLAW_FIT} -o {params.out} > {log} 2>&1; status=$?; cat {log}; exit $status"


rule calibrated:
    # what the campaign hands on: the calibrated DEM configuration (the confirmation
    # run's, resolved, one per p_e) and its flow rule for OpenFOAM (muICoeffs, carried)
    input:
        final=FINAL,
        fields=fields("confirm"),
        rule=os.path.join(OUT, "fit", "confirm", "carried", "flowRule"),
    output:
        rule=os.path.join(OUT, "calibrated", "flowRule"),
        configs=expand(os.path.join(OUT, "calibrated", "dem-pe{pe}.toml"), pe=PE),
    run:
        shutil.copy2(input.rule, output.rule)
        for pe, out in zip(PE, output.configs):
            shutil.copy2(os.path.join(RUNS, run_name("confirm", pe), "config.toml"), out)


def report_manifest(page):
    return json.dumps({
        "page": page, "preset": PRESET_FILE, "name": NAME, "out": OUT, "root": ROOT, "rheometer": RHEOMETER,
        "target": TARGET, "pe": PE, "points": NAMES, "factors": [[n, lo, hi, sc] for n, lo, hi, sc in BOX],
        "powerlawFit": POWERLAW_FIT, "demPreset": DEM_PRESET,
        "surfaceTension": C["dem"].get("surface_tension", "match")})


rule report:
    input:
        final=FINAL,
        design=rules.designTable.output,
        calibrated=rules.calibrated.output.rule,
        script=os.path.join(SCRIPTS, "report.py"),
    output:
        md=os.path.join(OUT, "report", "calibration.md"),
        html=os.path.join(OUT, "report", "calibration.html"),
    params:
        manifest=report_manifest("calibration"),
    run:
        manifest = os.path.join(OUT, "report", "manifest.json")
        os.makedirs(os.path.dirname(manifest), exist_ok=True)
        with open(manifest, "w") as f:
            f.write(params.manifest)
        shell("python3 {input.script} " + manifest)


rule proposalReport:
    # the page before the confirmation run: the surrogate's proposal and its prediction
    # (snakemake ... OUT/report/proposal.html, for a campaign stopped there)
    input:
        proposal=PROPOSAL,
        design=rules.designTable.output,
        script=os.path.join(SCRIPTS, "report.py"),
    output:
        md=os.path.join(OUT, "report", "proposal.md"),
        html=os.path.join(OUT, "report", "proposal.html"),
    params:
        manifest=report_manifest("proposal"),
    run:
        manifest = os.path.join(OUT, "report", "manifest-proposal.json")
        os.makedirs(os.path.dirname(manifest), exist_ok=True)
        with open(manifest, "w") as f:
            f.write(params.manifest)
        shell("python3 {input.script} " + manifest)


rule keepCampaign:
    # the small results to commit (workflow/calibration/keep.py), into keep=DIR
    # (default OUT/kept): snakemake -s workflow/calibration.smk keepCampaign --config ... keep=DIR
    input:
        report=rules.report.output.md,
        script=os.path.join(SCRIPTS, "keep.py"),
    output:
        os.path.join(checkout_path(str(config.get("keep", KEEP))), "commit"),
    params:
        keep=checkout_path(str(config.get("keep", KEEP))),
    shell:
        "python3 {input.script} {OUT} {params.keep} \"$(git -C {ROOT} describe --always --dirty)\""
