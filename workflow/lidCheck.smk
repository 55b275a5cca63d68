# The DEM at the rheometer's conditions (issue 11, item 4), as a Snakemake campaign: the
# quick geometry under the confining lid at p_e = 1, 4 and 8 kPa, dry and wet
# (cases/dem/lid/quick_*.toml; at 4 kPa also turned at 0.5 Hz, for larger I), and the
# paper cell's 30 degree sector at 4 kPa
# (cases/dem/lid/paper_sector30_4kPa.toml). Each run is fitted (mu_m through the origin
# and |tau| = mu_m p + c), its order measured, its small results kept in
# cases/dem/validation/results/lid/NAME/ (lid.csv: the pressure under the lid), and one
# table made from them (cases/dem/validation/results/lid/table.md; docs/validation.md).
#
#   snakemake -s workflow/lidCheck.smk --cores 2                      # all (~1 h on 2 idle cores)
#   snakemake -s workflow/lidCheck.smk --cores 2 --config only=quick  # the eight quick runs (~30 min)
#
# The rules are workflow/rules/demRuns.smk's (an interrupted run resumes from its checkpoint).
import os

include: "rules/frozenBinaries.smk"

ROOT = os.path.abspath(os.path.join(workflow.basedir, ".."))
RUNS = config.get("runs", os.path.join(ROOT, "runs", "lid"))
# The binaries, frozen in RUNS/bin at the first start (workflow/rules/frozenBinaries.smk).
BIN = frozen_binaries(config.get("bin", os.path.join(ROOT, "build", "bin")), os.path.join(RUNS, "bin"))
KEEP = config.get("keep", os.path.join(ROOT, "cases", "dem", "validation", "results", "lid"))

QUICK = [f"quick_{w}{p}kPa" for w in ("", "wet_") for p in (1, 4, 8)] + ["quick_4kPa_fast", "quick_wet_4kPa_fast"]
PAPER = ["paper_sector30_4kPa"]
NAMES = {"quick": QUICK, "paper": PAPER}.get(config.get("only", "all"), QUICK + PAPER)


def preset(name):
    """The preset of a run (cases/dem/lid/NAME.toml), no seed of its own, its threads:
    one for each small quick run (two side by side on --cores 2), two for the sector."""
    return os.path.join(ROOT, "cases", "dem", "lid", name + ".toml"), None, 1 if name in QUICK else 2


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
        "python3 {ROOT}/scripts/validation/lidTable.py {input} > {output}"
