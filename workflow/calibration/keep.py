#!/usr/bin/env python3
"""The small results of a calibration campaign, copied to a folder to commit
(workflow/calibration.smk, rule keepCampaign; docs/calibration.md): per DEM run its
resolved configuration, run.log, fields.h5 and the CSV beside it (never particles,
snapshots or checkpoints); per point its dimensionless rule, carried rule and viscometer
flow curves with their fits; the design table, calibration.json (surrogate and
confirmation), the calibrated configuration and flow rule, the report page and figures,
and the commit and binary versions that made them.

    keep.py OUT KEEP COMMIT_TEXT
"""
import glob
import os
import shutil
import sys

RUN_FILES = ("config.toml", "run.log", "fields.h5", "fields.xdmf", "cells.csv", "shearBands.csv", "lid.csv")
POINT_FILES = ("dimensionless/dimensionlessRule.json", "dimensionless/report.md", "carried/flowRule",
               "carried/flowRule.json", "carried/report.md")


def copy(src, dst):
    if os.path.isfile(src):
        os.makedirs(os.path.dirname(dst), exist_ok=True)
        shutil.copy2(src, dst)


def main():
    out, keep, commit = sys.argv[1], sys.argv[2], sys.argv[3]
    for run in sorted(glob.glob(os.path.join(out, "dem", "*", "fields.h5"))):
        folder = os.path.dirname(run)
        for f in RUN_FILES:
            copy(os.path.join(folder, f), os.path.join(keep, "dem", os.path.basename(folder), f))
    for point in sorted(glob.glob(os.path.join(out, "fit", "*"))):
        for f in POINT_FILES:
            copy(os.path.join(point, f), os.path.join(keep, "fit", os.path.basename(point), f))
    for curve in sorted(glob.glob(os.path.join(out, "viscometer", "*", "pe*"))):
        rel = os.path.relpath(curve, out)
        for f in ("flowCurve.csv", "flowCurveDetails.csv", "fit/flowRule.json"):
            copy(os.path.join(curve, f), os.path.join(keep, rel, f))
    for f in ("surrogate/design.csv", "surrogate/calibration.json", "calibration/calibration.json",
              "calibration/confirm.csv", "calibrated/flowRule", "bin/version"):
        copy(os.path.join(out, f), os.path.join(keep, f))
    for f in glob.glob(os.path.join(out, "calibrated", "*.toml")) + glob.glob(os.path.join(out, "logs", "*.log")):
        copy(f, os.path.join(keep, os.path.relpath(f, out)))
    for f in glob.glob(os.path.join(out, "report", "*")):
        if f.endswith((".md", ".html", ".png", ".dat", ".json")):
            copy(f, os.path.join(keep, "report", os.path.basename(f)))
    with open(os.path.join(keep, "commit"), "w") as f:
        f.write(commit + "\n")
    print(f"keep: {keep}")


if __name__ == "__main__":
    main()
