# A sweep over the liquid and the grains' friction (issue 14): one DEM run of a preset per
# combination of bridge volume V_b, contact angle theta and sliding friction mu_C, each
# fitted (mu_m through the origin, and |tau| = mu_m p + c), its order measured and its small
# results kept, then one table (scripts/validation/bandTable.py: verdict, R_c, mu_m, q6).
#
#   snakemake -s workflow/sweep.smk --cores 2 --config vb_nl="[0, 4.2, 42]" theta_deg="[0, 20]" mu_c="[0.01, 0.3]"
#   snakemake -s workflow/sweep.smk --cores 2 -n ...           # what would run
#   ... --config preset=cases/dem/lid/quick_4kPa.toml            # any preset, under the lid too
#   ... --profile workflow/profiles/slurm                         # on a cluster (docs/chain.md)
#
# V_b = 0 is the dry run (theta is then ignored: one run per mu_C). Runs side by side with
# --cores (threads per run: --config threads=N); an interrupted sweep continues where it
# stopped, each run from its checkpoint (workflow/rules/demRuns.smk). Run folders in
# runs/sweep/NAME/, kept results in runs/sweep/kept/NAME/ and runs/sweep/kept/table.md.
import os

include: "rules/frozenBinaries.smk"

ROOT = os.path.abspath(os.path.join(workflow.basedir, ".."))
RUNS = config.get("runs", os.path.join(ROOT, "runs", "sweep"))
# The binaries, frozen in RUNS/bin at the first start (workflow/rules/frozenBinaries.smk).
BIN = frozen_binaries(config.get("bin", os.path.join(ROOT, "build", "bin")), os.path.join(RUNS, "bin"))
KEEP = config.get("keep", os.path.join(RUNS, "kept"))
BASE = os.path.abspath(os.path.join(ROOT, config.get("preset", "cases/dem/quick.toml")))
THREADS = int(config.get("threads", 1))


def values(key, default):
    v = config.get(key, default)
    return [float(x) for x in (v if isinstance(v, (list, tuple)) else [v])]


# name -> (V_b [nl], theta [deg], mu_C)
RUNS_OF = {}
for mu in values("mu_c", [0.01]):
    for vb in values("vb_nl", [0.0, 42.0]):
        for theta in values("theta_deg", [0.0]) if vb > 0 else [0.0]:
            name = f"muc{mu:g}-dry" if vb == 0 else f"muc{mu:g}-vb{vb:g}nl-theta{theta:g}deg"
            RUNS_OF[name] = (vb, theta, mu)
NAMES = list(RUNS_OF)


def preset(name):
    return BASE, None, THREADS


def overrides(name):
    """The sweep's parameters over the preset, as TOML (docs/configuration.md)."""
    vb, theta, mu = RUNS_OF[name]
    text = f"[material.contact]\nfriction_coefficient = {mu}\n"
    if vb > 0:
        text += ("[material.capillary]\nlaw = \"willett_simple\"\n"
                 f"bridge_volume_nl = {vb}\ncontact_angle_deg = {theta}\n")
    else:
        text += "[material.capillary]\nlaw = \"none\"\n"
    return text


rule all:
    input:
        os.path.join(KEEP, "table.md"),


include: "rules/demRuns.smk"


rule table:
    input:
        expand(os.path.join(KEEP, "{name}"), name=NAMES),
    output:
        os.path.join(KEEP, "table.md"),
    shell:
        "python3 {ROOT}/scripts/validation/bandTable.py {input} > {output}"
