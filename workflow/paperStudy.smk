# The paper's study (Schwarze et al. 2013, section 4; issue 13) as a Snakemake campaign:
# the paper's cell in a 30 degree periodic sector (cases/paperStudy/sector30.toml), dry,
# V_b = 4.2 nl theta 0, V_b = 42 nl theta 0, 10, 20 degrees (the set of its Figs. 10-13)
# and 42 nl theta 0 with the full Willett form; the dry case and 4.2 nl theta 0 also at the
# paper's own 0.01 Hz (sector30_0.01Hz.toml), the dry case as a 90 degree sector (sector90.toml) and poured with
# another seed (how far a number moves from one packing to the next). Each run is
# simulated (resumed after an interruption), fitted, its averaging window split in two
# halves that are coarse-grained and fitted again (is the window steady?), and its small
# results kept in the repository (cases/paperStudy/results/), from which the figures and
# the side-by-side table of docs/paper-study.md are made (scripts/paperStudy/).
#
#   snakemake -s workflow/paperStudy.smk --cores 2        # the whole study (about 1.5 h on 2 cores)
#   snakemake -s workflow/paperStudy.smk --cores 2 -n     # what would run
#   scripts/paperStudy/makeFigures.sh                     # figures + table from the kept results only (seconds)
#
# Runs take one thread each (two side by side use 2 cores better than one on two:
# docs/performance.md); --config threads=N changes that. Run folders: runs/paperStudy/NAME/.
import os

include: "rules/frozenBinaries.smk"

ROOT = os.path.abspath(os.path.join(workflow.basedir, ".."))
RUNS = config.get("runs", os.path.join(ROOT, "runs", "paperStudy"))
# The binaries, frozen in RUNS/bin at the first start (workflow/rules/frozenBinaries.smk).
BIN = frozen_binaries(config.get("bin", os.path.join(ROOT, "build", "bin")), os.path.join(RUNS, "bin"))
STUDY = os.path.join(ROOT, "cases", "paperStudy")
KEEP = config.get("keep", os.path.join(STUDY, "results"))
DOCS = config.get("docs", os.path.join(ROOT, "docs", "paper-study"))
THREADS = int(config.get("threads", 1))

# name -> (base preset in cases/paperStudy/, capillary law, V_b [nl], theta [deg], seed;
# None: the preset's)
RUNS_OF = {
    "dry": ("sector30.toml", "none", 0, 0, None),
    "wet-4.2nl-0deg": ("sector30.toml", "willett_simple", 4.2, 0, None),
    "wet-42nl-0deg": ("sector30.toml", "willett_simple", 42, 0, None),
    "wet-42nl-10deg": ("sector30.toml", "willett_simple", 42, 10, None),
    "wet-42nl-20deg": ("sector30.toml", "willett_simple", 42, 20, None),
    "wet-42nl-0deg-full": ("sector30.toml", "willett_full", 42, 0, None),
    "dry-0.01Hz": ("sector30_0.01Hz.toml", "none", 0, 0, None),
    "wet-4.2nl-0deg-0.01Hz": ("sector30_0.01Hz.toml", "willett_simple", 4.2, 0, None),
    "dry-sector90": ("sector90.toml", "none", 0, 0, None),
    "dry-seed2": ("sector30.toml", "none", 0, 0, 2),
}
NAMES = list(RUNS_OF)
# The averaging window of each base (shear time, s): the halves split it in the middle.
WINDOW = {"sector30.toml": (1.5, 2.0), "sector90.toml": (1.5, 2.0), "sector30_0.01Hz.toml": (15.0, 20.0)}

wildcard_constraints:
    name="[^/]+",


def preset(name):
    return os.path.join(STUDY, RUNS_OF[name][0]), RUNS_OF[name][4], THREADS


def overrides(name):
    """The material over the base preset, as TOML (docs/configuration.md)."""
    _, law, vb, theta, _ = RUNS_OF[name]
    if law == "none":
        return '[material.capillary]\nlaw = "none"\n'
    return (f'[material.capillary]\nlaw = "{law}"\n'
            f"bridge_volume_nl = {vb}\ncontact_angle_deg = {theta}\n")


def half(name, which):
    start, end = WINDOW[RUNS_OF[name][0]]
    mid = 0.5 * (start + end)
    return (start, mid) if which == "first" else (mid, end)


rule all:
    input:
        os.path.join(DOCS, "table.md"),


include: "rules/demRuns.smk"


rule halfConfig:
    # The run's resolved configuration with the averaging window cut to one half.
    input:
        os.path.join(RUNS, "{name}", "fields.h5"),
    output:
        os.path.join(RUNS, "{name}", "{half}", "config.toml"),
    wildcard_constraints:
        half="first|second",
    run:
        start, end = half(wildcards.name, wildcards.half)
        with open(output[0], "w") as f:
            f.write(f'base = "../config.toml"\n[averaging]\nonline = false\nstart_s = {start}\nend_s = {end}\n')


rule halfFields:
    # Coarse-grain the half window from the run's snapshots, then fit mu_m through the
    # origin as for the whole window (workflow/rules/demRuns.smk, rule fit).
    input:
        os.path.join(RUNS, "{name}", "{half}", "config.toml"),
    output:
        fields=os.path.join(RUNS, "{name}", "{half}", "fields.h5"),
        fit=os.path.join(RUNS, "{name}", "{half}", "fit-origin.log"),
    wildcard_constraints:
        half="first|second",
    params:
        folder=lambda w: os.path.join(RUNS, w.name),
        out=lambda w: os.path.join(RUNS, w.name, w.half),
    shell:
        "{BIN}/wetgran-dem coarse-grain {params.folder} --config {input} --out {output.fields} "
        "> {params.out}/coarse-grain.log 2>&1 && "
        "{{ {BIN}/wetgran-fit friction {output.fields} -o {params.out}/fit --min-strain-rate-fraction 0.1 "
        "--fix-cohesion 0 > {output.fit} 2>&1 || echo 'wetgran-fit: refused (exit status '$?')' >> {output.fit}; }}"


rule keepHalves:
    input:
        kept=os.path.join(KEEP, "{name}"),
        first=os.path.join(RUNS, "{name}", "first", "fit-origin.log"),
        second=os.path.join(RUNS, "{name}", "second", "fit-origin.log"),
    output:
        directory(os.path.join(KEEP, "halves", "{name}")),
    params:
        folder=lambda w: os.path.join(RUNS, w.name),
    shell:
        "for h in first second; do mkdir -p {output}/$h && "
        "cp {params.folder}/$h/config.toml {params.folder}/$h/coarse-grain.log {params.folder}/$h/fit-origin.log "
        "{params.folder}/$h/cells.csv {params.folder}/$h/shearBands.csv {output}/$h/ || exit 1; done"


rule figures:
    # Figures and table from the kept results (scripts/paperStudy/makeFigures.sh alone
    # rebuilds them without the runs; ctest paperStudy.figures).
    input:
        expand(os.path.join(KEEP, "{name}"), name=NAMES),
        expand(os.path.join(KEEP, "halves", "{name}"), name=NAMES),
    output:
        os.path.join(DOCS, "table.md"),
    shell:
        "{ROOT}/scripts/paperStudy/makeFigures.sh {KEEP} {DOCS}"
