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

ROOT = os.path.abspath(os.path.join(workflow.basedir, ".."))
BIN = config.get("bin", os.path.join(ROOT, "build", "bin"))
RUNS = config.get("runs", os.path.join(ROOT, "runs", "band"))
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


rule configure:
    output:
        os.path.join(RUNS, "{name}.toml"),
    run:
        base, seed, _ = preset(wildcards.name)
        text = f'base = "{base}"\nname = "{wildcards.name}"\n'
        if seed is not None:
            text += f"[protocol]\nseed = {seed}\n"
        with open(output[0], "w") as f:
            f.write(text)


rule simulate:
    input:
        toml=os.path.join(RUNS, "{name}.toml"),
        dem=os.path.join(BIN, "wetgran-dem"),
    output:
        os.path.join(RUNS, "{name}", "fields.h5"),
    threads: lambda w: preset(w.name)[2]
    params:
        folder=lambda w: os.path.join(RUNS, w.name),
    shell:
        # Resume an interrupted run; else start it (afresh over a failed one).
        "if [ -f {params.folder}/checkpoint.h5 ]; then {input.dem} resume {params.folder}; "
        "else {input.dem} run {input.toml} --out {params.folder} --threads {threads} --overwrite; fi"


rule structure:
    input:
        os.path.join(RUNS, "{name}", "fields.h5"),
    output:
        os.path.join(RUNS, "{name}", "structure.csv"),
    log:
        os.path.join(RUNS, "{name}", "structure.log"),
    shell:
        "{BIN}/wetgran-dem structure {RUNS}/{wildcards.name} > {log} 2>&1"


rule fit:
    # mu_m through the origin over the sheared zone (docs/validation.md). A failed band
    # is refused by wetgran-fit: the refusal is the result, kept in the log.
    input:
        os.path.join(RUNS, "{name}", "fields.h5"),
    # Then the affine fit |tau| = mu_m p + c, the cohesion of the wet variants.
    output:
        origin=os.path.join(RUNS, "{name}", "fit-origin.log"),
        affine=os.path.join(RUNS, "{name}", "fit-affine.log"),
    params:
        out=lambda w: os.path.join(RUNS, w.name, "fit-origin"),
        affine=lambda w: os.path.join(RUNS, w.name, "fit-affine"),
    shell:
        "{BIN}/wetgran-fit friction {input} -o {params.out} --min-strain-rate-fraction 0.1 "
        "--fix-cohesion 0 > {output.origin} 2>&1 || echo 'wetgran-fit: refused (exit status '$?')' >> {output.origin}; "
        "{BIN}/wetgran-fit friction {input} -o {params.affine} --min-strain-rate-fraction 0.1 "
        "> {output.affine} 2>&1 || echo 'wetgran-fit: refused (exit status '$?')' >> {output.affine}"


rule keep:
    input:
        fields=os.path.join(RUNS, "{name}", "fields.h5"),
        structure=os.path.join(RUNS, "{name}", "structure.csv"),
        fit=os.path.join(RUNS, "{name}", "fit-origin.log"),
        affine=os.path.join(RUNS, "{name}", "fit-affine.log"),
    output:
        directory(os.path.join(KEEP, "{name}")),
    params:
        folder=lambda w: os.path.join(RUNS, w.name),
    shell:
        "mkdir -p {output} && cd {params.folder} && "
        "cp config.toml run.log fields.h5 fields.xdmf cells.csv shearBands.csv structure.csv "
        "structure.log fit-origin.log fit-affine.log {output}/ && {{ cp fit-origin/flowRule.json {output}/ 2>/dev/null || true; }} && {BIN}/wetgran-dem --version > {output}/version"


rule table:
    input:
        expand(os.path.join(KEEP, "{name}"), name=NAMES),
    output:
        os.path.join(KEEP, "table.md"),
    shell:
        "python3 {ROOT}/scripts/validation/bandTable.py {input} > {output}"
