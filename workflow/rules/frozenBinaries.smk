# The binaries of a DEM campaign, frozen at its first start (included by every campaign
# before it names BIN; workflow/rules/demRuns.smk). The DEM binary is an input of every
# `simulate` job, so a campaign that read build/bin directly would start all its runs
# afresh, over the finished ones, after any rebuild of the tree: hours of DEM lost to a
# changed timestamp. A campaign therefore copies its binaries once into its own folder
# and uses those copies from then on; their version is written beside them. Delete that
# folder to take a new build (docs/chain.md, "Campaigns beside the chain").
import os
import shutil
import subprocess

from snakemake.exceptions import WorkflowError


def frozen_binaries(source_dir, frozen_dir, names=("wetgran-dem", "wetgran-fit")):
    """The folder frozen_dir holding copies of the binaries `names` of source_dir, made
    the first time (each copy written beside and renamed into place: an interrupted
    copy is never taken for a binary) and kept from then on."""
    for name in names:
        frozen = os.path.join(frozen_dir, name)
        if os.path.exists(frozen):
            continue
        source = os.path.join(source_dir, name)
        if not os.path.isfile(source):
            raise WorkflowError(f"no binary {source} (build the tree, or bin=DIR / dem_bin=DIR)")
        os.makedirs(frozen_dir, exist_ok=True)
        shutil.copy2(source, frozen + ".tmp")
        os.replace(frozen + ".tmp", frozen)
    version = os.path.join(frozen_dir, "version")
    if not os.path.exists(version):
        text = subprocess.run([os.path.join(frozen_dir, names[0]), "--version"],
                              capture_output=True, text=True).stdout
        with open(version + ".tmp", "w") as f:
            f.write(text)
        os.replace(version + ".tmp", version)
    return frozen_dir
