# The shear band in every run (issue 10, items 3 and 9), as a Snakemake campaign:
#   - the quick preset for 10 seeds on 1 and on 2 threads,
#   - each of the six shipped quick wet variants,
#   - a 30 degree sector of the paper's cell (cases/dem/validation/paper-sector30.toml).
# Each run is fitted (|tau| = mu_m p through the origin), its packing's order measured
# (wetgran-dem structure), and its small results kept in the repository
# (cases/dem/validation/results/band/NAME/), from which one table is made
# (cases/dem/validation/results/band/table.md; docs/validation.md quotes it).
#
#   snakemake -s workflow/bandCheck.smk --cores 2            # all (about 1 h on 2 idle cores)
#   snakemake -s workflow/bandCheck.smk --cores 2 -n         # what would run
#   snakemake -s workflow/bandCheck.smk --cores 2 --config only=quick   # the 20 dry quick runs
#
# A run interrupted (Ctrl-C, a crash) keeps its checkpoint: the next invocation resumes
# it (wetgran-dem resume) instead of starting again. Run folders: runs/band/NAME/.
import os

include: "rules/frozenBinaries.smk"

ROOT = os.path.abspath(os.path.join(workflow.basedir, ".."))
RUNS = config.get("runs", os.path.join(ROOT, "runs", "band"))
# The binaries, frozen in RUNS/bin at the first start (workflow/rules/frozenBinaries.smk).
BIN = frozen_binaries(config.get("bin", os.path.join(ROOT, "build", "bin")), os.path.join(RUNS, "bin"))
KEEP = config.get("keep", os.path.join(ROOT, "cases", "dem", "validation", "results", "band"))

SEEDS = range(1, 11)
QUICK = [f"quick-seed{s}-t{t}" for s in SEEDS for t in (1, 2)]
WET = [f"quick_wet_{v}nl_{a}deg" for v in (4, 42) for a in (0, 10, 20)]
PAPER = ["paper-sector30"]
ONLY = config.get("only", "all")
NAMES = {"quick": QUICK, "wet": WET, "paper": PAPER}.get(ONLY, QUICK + WET + PAPER)


def preset(name):
    """The shipped preset a run starts from, its seed (None: the preset's) and threads."""
    if name.startswith("quick-seed"):
        seed, threads = name[len("quick-seed"):].split("-t")
        return os.path.join(ROOT, "cases", "dem", "quick.toml"), int(seed), int(threads)
    if name in WET:
        return os.path.join(ROOT, "cases", "dem", name + ".toml"), None, 2
    return os.path.join(ROOT, "cases", "dem", "validation", name + ".toml"), None, 2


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
