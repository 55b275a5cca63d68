# The chain closed (issue 14): DEM -> fields -> flow rule (dimensionless, carried to the
# rheometer's material) -> Couette viscometer at p_e = 4 and 8 kPa -> its flow curve
# beside the rheometer's, K and alpha of both -> core-box filling with the fitted rule
# and with the rheometer's power law -> one report (HTML and Markdown).
#
#   snakemake -s workflow/chain.smk --cores 2                      # the quick preset
#   snakemake -s workflow/chain.smk --cores 2 --config preset=tiny # the test's preset
#   snakemake -s workflow/chain.smk --cores 2 --config rheometer=my.csv   # own data
#   snakemake -s workflow/chain.smk --cores 2 -n                   # what would run
#   snakemake -s workflow/chain.smk --profile workflow/profiles/slurm     # on SLURM
#
# A preset is cases/chain/NAME.yaml (or preset=PATH.yaml); its keys and the overrides
# on the command line (--config key=value) are in docs/chain.md. Results in
# runs/chain/NAME/ (or out=DIR), the report at OUT/report/report.html, printed at the
# end. A stage reruns when its inputs, parameters or the binaries change (Snakemake's
# rerun triggers); an interrupted chain continues where it stopped (the DEM from its
# checkpoint, workflow/chain/demRun.sh); the DEM runs of a preset run side by side.
import hashlib
import json
import os

import yaml

ROOT = os.path.abspath(os.path.join(workflow.basedir, ".."))
SCRIPTS = os.path.join(ROOT, "workflow", "chain")


def checkout_path(path):
    """A path of a preset or an override: absolute, else from the checkout if it is
    there, else from the folder snakemake runs in."""
    if os.path.isabs(path):
        return path
    inside = os.path.join(ROOT, path)
    return inside if os.path.exists(inside) else os.path.abspath(path)


PRESET_NAME = str(config.get("preset", "quick"))
PRESET_FILE = checkout_path(PRESET_NAME if PRESET_NAME.endswith((".yaml", ".yml"))
                            else os.path.join("cases", "chain", PRESET_NAME + ".yaml"))
if not os.path.isfile(PRESET_FILE):
    raise WorkflowError(f"chain: preset {PRESET_NAME}: no file {PRESET_FILE} "
                        f"(the presets are cases/chain/*.yaml; docs/chain.md)")
with open(PRESET_FILE) as f:
    C = yaml.safe_load(f)
# single keys from the command line: --config rheometer=FILE target=FILE out=DIR bin=DIR lib=DIR
for key in ("rheometer", "target", "out", "bin", "lib", "calibration"):
    if key in config:
        C[key] = str(config[key])

NAME = C["name"]
OUT = checkout_path(C.get("out", os.path.join("runs", "chain", NAME)))
BIN = checkout_path(C.get("bin", os.path.join("build", "bin")))
LIB = checkout_path(C.get("lib", os.path.join("build", "lib")))
DEM = os.path.join(BIN, "wetgran-dem")
FIT = os.path.join(BIN, "wetgran-fit")
FOAMLIB = os.path.join(LIB, "libwetgranViscosityModels.so")
TARGET = checkout_path(C["target"])
RHEOMETER = checkout_path(C["rheometer"])
RUNS = C["dem"]["runs"]                      # name -> DEM configuration (TOML)
REUSE = C["dem"].get("reuse") or {}          # name -> an existing run folder
DEM_THREADS = int(C["dem"].get("threads", 1))
PE = [int(p) for p in C["viscometer"]["pe"]]
RULES = ["fitted", "rheometer"]              # the core box's two flow rules
POWERLAW_FIT = C.get("powerlaw_fit", "--gammadot-min 0.4 --gammadot-max 200")
EST = C.get("estimates_s", {})
STAGE = os.path.join(SCRIPTS, "stage.sh")
LOGS = os.path.join(OUT, "logs")
TIMES = os.path.join(OUT, "times")
for name in REUSE:
    if name not in RUNS:
        raise WorkflowError(f"chain: {PRESET_FILE}: dem.reuse names '{name}', which is not in dem.runs")


def estimate(stage, default):
    return int(EST.get(stage, default))


def stage(name, default_s, log):
    """The progress wrapper in front of a stage's command (workflow/chain/stage.sh)."""
    return f"{STAGE} '{name}' {estimate(name.split()[0], default_s)} {log} {TIMES} --"


def dem_config(run):
    return checkout_path(RUNS[run])


def config_chain_text(path, seen=()):
    """The text of a DEM configuration and of its bases (base = "..."): a parameter of the
    DEM stage, so that a change in any of them reruns it."""
    text = open(path).read()
    for line in text.splitlines():
        stripped = line.split("#", 1)[0].strip()
        if stripped.startswith("base") and "=" in stripped and path not in seen:
            base = stripped.split("=", 1)[1].strip().strip('"').strip("'")
            text += config_chain_text(os.path.join(os.path.dirname(path), base), seen + (path,))
    return text


def fields_of(run):
    if run in REUSE:
        return os.path.join(checkout_path(REUSE[run]), "fields.h5")
    return os.path.join(OUT, "dem", run, "fields.h5")


def signature(run):
    h = hashlib.sha256(config_chain_text(dem_config(run)).encode())
    h.update(str(os.path.getmtime(DEM)).encode() if os.path.exists(DEM) else b"-")
    h.update(str(DEM_THREADS).encode())
    return h.hexdigest()[:16]


def options(key, default=""):
    return str(C.get(key, default) or "")


# light stages run where snakemake runs, also on a cluster (workflow/profiles/slurm)
localrules: all, fields, dimensionless, carry, cellsPowerLaw, rheometer, report, browserCheck


onstart:
    print(f"[chain] preset {NAME} ({PRESET_FILE}): DEM runs {', '.join(RUNS)}"
          + (f" (reused: {', '.join(REUSE)})" if REUSE else "")
          + f"; target {TARGET}; rheometer {RHEOMETER}; p_e {PE} Pa; results in {OUT}")


onsuccess:
    print(f"[chain] report: {os.path.join(OUT, 'report', 'report.html')} "
          f"(Markdown: {os.path.join(OUT, 'report', 'report.md')})")


onerror:
    print("[chain] a stage failed: the rule and its log are named above ([chain] ... FAILED, "
          f"logs in {LOGS}). Fix the cause and run the same command again: finished stages "
          "are kept, an interrupted DEM run resumes from its checkpoint (docs/chain.md). "
          "After a hard kill, 'snakemake ... --unlock' first.")


rule all:
    input:
        os.path.join(OUT, "report", "report.html"),
        os.path.join(OUT, "report", "browserCheck.txt") if C.get("browser_check", True) else [],


rule dem:
    message: "DEM run {wildcards.run}: fill, settle, shear and average (wetgran-dem)"
    input:
        toml=lambda w: dem_config(w.run),
        dem=DEM,
    output:
        os.path.join(OUT, "dem", "{run}", "fields.h5"),
    params:
        folder=lambda w: os.path.join(OUT, "dem", w.run),
        config_text=lambda w: config_chain_text(dem_config(w.run)),
        signature=lambda w: signature(w.run),
        stage=lambda w: stage(f"dem {w.run}", 150, os.path.join(LOGS, f"dem-{w.run}.log")),
    threads: DEM_THREADS
    priority: 10          # the DEM runs first, side by side: they are the long pole
    resources:
        runtime=lambda w: estimate("dem", 150) * 3 // 60 + 10,
    shell:
        "STAGE_PROGRESS={params.folder}/run.log {params.stage} {SCRIPTS}/demRun.sh {input.dem} {input.toml} {params.folder} "
        "{threads} {params.signature}"


rule fields:
    message: "fields of {wildcards.run}: omega/Omega, verdict and warnings"
    input:
        lambda w: fields_of(w.run),
    output:
        band=os.path.join(OUT, "fields", "{run}", "band.dat"),
        summary=os.path.join(OUT, "fields", "{run}", "summary.json"),
    params:
        stage=lambda w: stage(f"fields {w.run}", 5, os.path.join(LOGS, f"fields-{w.run}.log")),
    shell:
        "{params.stage} python3 {SCRIPTS}/fieldsSummary.py {input} {OUT}/fields/{wildcards.run}"


rule dimensionless:
    message: "the dimensionless rule |tau|/p = mu(I) + c* Bo from {input.fields}"
    input:
        fields=[fields_of(r) for r in RUNS],
        fit=FIT,
    output:
        os.path.join(OUT, "fit", "dimensionless", "dimensionlessRule.json"),
    params:
        options=options("dimensionless_fit"),
        stage=stage("dimensionless", 5, os.path.join(LOGS, "dimensionless.log")),
    shell:
        "{params.stage} {input.fit} dimensionless {input.fields} {params.options} "
        "-o {OUT}/fit/dimensionless"


rule carry:
    message: "the rule carried to the target material {input.target}"
    input:
        rule=rules.dimensionless.output,
        target=TARGET,
        fit=FIT,
    output:
        rule=os.path.join(OUT, "fit", "carried", "flowRule"),
        json=os.path.join(OUT, "fit", "carried", "flowRule.json"),
    params:
        stage=stage("carry", 5, os.path.join(LOGS, "carry.log")),
    shell:
        "{params.stage} {input.fit} carry {input.rule} --target {input.target} -o {OUT}/fit/carried"


rule cellsPowerLaw:
    message: "the DEM cells' power law eta ~ I^-alpha of {wildcards.run}"
    input:
        fields=lambda w: fields_of(w.run),
        fit=FIT,
    output:
        os.path.join(OUT, "fit", "powerlaw-{run}", "flowRule.json"),
    params:
        options=options("cells_powerlaw_fit"),
        stage=lambda w: stage(f"cellsPowerLaw {w.run}", 5, os.path.join(LOGS, f"cellsPowerLaw-{w.run}.log")),
    shell:
        "{params.stage} {input.fit} powerlaw {input.fields} {params.options} -o {OUT}/fit/powerlaw-{wildcards.run}"


rule rheometer:
    message: "the rheometer's power law eta_g = K gammadot_g^-alpha per p_e ({input.csv})"
    input:
        csv=RHEOMETER,
        fit=FIT,
    output:
        os.path.join(OUT, "rheometer", "fit", "flowRule.json"),
    params:
        options=POWERLAW_FIT,
        stage=stage("rheometer", 5, os.path.join(LOGS, "rheometer.log")),
    shell:
        "{params.stage} {input.fit} powerlaw {input.csv} {params.options} -o {OUT}/rheometer/fit"


COUETTE = os.path.join(ROOT, "cases", "couetteViscometer")
COUETTE_FILES = [os.path.join(COUETTE, f) for f in (
    "Allrun", "Allsweep", "caseFunctions", "parameters", "0/U", "0/p",
    "constant/transportProperties", "constant/turbulenceProperties", "system/blockMeshDict",
    "system/controlDict", "system/fvSchemes", "system/fvSolution")]


rule viscometer:
    message: "Couette viscometer sweep at p_e = {wildcards.pe} Pa with the carried rule (simpleFoam)"
    input:
        rule=rules.carry.output.rule,
        case=COUETTE_FILES,
        lib=FOAMLIB,
        fit=FIT,
    output:
        curve=os.path.join(OUT, "viscometer", "pe{pe}", "flowCurve.csv"),
        fit=os.path.join(OUT, "viscometer", "pe{pe}", "fit", "flowRule.json"),
    params:
        parameters=options("viscometer_parameters") + " " + " ".join(
            f"{k}={v}" for k, v in (C["viscometer"].get("parameters") or {}).items()),
        rates=" ".join(str(r) for r in C["viscometer"]["rates"]),
        fit_options=POWERLAW_FIT,
        stage=lambda w: stage(f"viscometer {w.pe}", 120, os.path.join(LOGS, f"viscometer-{w.pe}.log")),
    resources:
        runtime=30,
    shell:
        "{params.stage} {SCRIPTS}/viscometer.sh {ROOT} {LIB} {input.fit} {OUT}/viscometer/pe{wildcards.pe} "
        "{input.rule} {wildcards.pe} '{params.rates}' '{params.fit_options}' {params.parameters}"


COREBOX = os.path.join(ROOT, "cases", "coreBoxFilling")
COREBOX_FILES = [os.path.join(COREBOX, f) for f in (
    "Allrun", "caseParameters", "constant/transportProperties", "constant/flowRules/fitted-muI",
    "constant/flowRules/granularBounds", "scripts/makeBlockMeshDict.sh",
    "scripts/postProcessFill.sh", "scripts/plotPhaseFraction.sh", "system/controlDict",
    "system/fvSchemes", "system/fvSolution")]


def corebox_rule(w):
    if w.rule == "fitted":
        return rules.carry.output.rule
    return rules.rheometer.output[0]


rule corebox:
    message: "core-box filling with the {wildcards.rule} flow rule (interFoam)"
    input:
        rule=corebox_rule,
        case=COREBOX_FILES,
        lib=FOAMLIB,
    output:
        os.path.join(OUT, "corebox", "{rule}", "fill", "fillFraction.csv"),
        os.path.join(OUT, "corebox", "{rule}", "fill", "summary.txt"),
    params:
        pe=int(C["corebox"].get("rheometer_pe", 4000)),
        options=C["corebox"].get("options", "-reduced"),
        stage=lambda w: stage(f"corebox {w.rule}", 120, os.path.join(LOGS, f"corebox-{w.rule}.log")),
    wildcard_constraints:
        rule="fitted|rheometer",
    resources:
        runtime=30,
    shell:
        "STAGE_PROGRESS={OUT}/corebox/{wildcards.rule}/case/log.interFoam {params.stage} {SCRIPTS}/corebox.sh {ROOT} {LIB} {OUT}/corebox/{wildcards.rule} "
        "{wildcards.rule} {input.rule} {params.pe} {params.options}"


rule report:
    message: "the report (Markdown and HTML, figures by gnuplot)"
    input:
        fields=expand(os.path.join(OUT, "fields", "{run}", "summary.json"), run=RUNS),
        cells=[fields_of(r) for r in RUNS],
        dimensionless=rules.dimensionless.output,
        carried=rules.carry.output.json,
        powerlaws=expand(os.path.join(OUT, "fit", "powerlaw-{run}", "flowRule.json"), run=RUNS),
        rheometer=rules.rheometer.output,
        curves=expand(os.path.join(OUT, "viscometer", "pe{pe}", "fit", "flowRule.json"), pe=PE),
        corebox=expand(os.path.join(OUT, "corebox", "{rule}", "fill", "summary.txt"), rule=RULES),
        script=os.path.join(SCRIPTS, "report.py"),
        # a calibration campaign's result (docs/calibration.md), where the preset names one
        calibration=[os.path.join(checkout_path(C["calibration"]), "calibration", "calibration.json")]
        if C.get("calibration") else [],
    output:
        md=os.path.join(OUT, "report", "report.md"),
        html=os.path.join(OUT, "report", "report.html"),
    params:
        manifest=lambda w: json.dumps({
            "preset": PRESET_FILE, "presetText": open(PRESET_FILE).read(), "name": NAME,
            "root": ROOT, "out": OUT, "runs": {r: dem_config(r) for r in RUNS},
            "reuse": {r: checkout_path(p) for r, p in REUSE.items()},
            "fields": {r: fields_of(r) for r in RUNS}, "target": TARGET,
            "rheometer": RHEOMETER, "pe": PE, "rules": RULES, "logs": LOGS, "times": TIMES,
            "coreboxPe": int(C["corebox"].get("rheometer_pe", 4000)),
            "coreboxOptions": C["corebox"].get("options", "-reduced"),
            "viscometerRates": C["viscometer"]["rates"], "powerlawFit": POWERLAW_FIT,
            "bin": BIN, "lib": LIB,
            "calibration": checkout_path(C["calibration"]) if C.get("calibration") else None}),
        stage=stage("report", 20, os.path.join(LOGS, "report.log")),
    run:
        # the manifest (every path and setting the report names) as a file: it holds the
        # preset's text, which no shell quoting would survive
        manifest = os.path.join(OUT, "report", "manifest.json")
        os.makedirs(os.path.dirname(manifest), exist_ok=True)
        with open(manifest, "w") as f:
            f.write(params.manifest)
        shell("{params.stage} python3 {input.script} " + manifest)


rule browserCheck:
    message: "the report in headless Chromium: every figure shown, a screenshot"
    input:
        rules.report.output.html,
    output:
        check=os.path.join(OUT, "report", "browserCheck.txt"),
    params:
        stage=stage("browserCheck", 15, os.path.join(LOGS, "browserCheck.log")),
    shell:
        "{params.stage} {SCRIPTS}/browserCheck.sh {input} {OUT}/report/screenshot.png {output.check}"
