#!/usr/bin/env python3
"""The design table of a calibration campaign (workflow/calibration.smk, rules
designTable and confirmTable; format: docs/file-formats.md, "Calibration design table"):
per design point and p_e level, its coded factors and the power law K, alpha that the
Couette viscometer gave with the point's carried rule (the viscometer stage's
fit/flowRule.json, law powerLaw).

    designTable.py MANIFEST.json OUT.csv

MANIFEST: {"factors": [[name, low, high, scale], ...],   (scale: linear or log; design.py)
           "points": [{"name": ..., "x": [...], "fits": {"4000": "path/flowRule.json", ...}}]}
The table is written atomically (a temporary file renamed over OUT.csv).
"""
import json
import os
import sys


def power_law(path):
    """K, its standard error, alpha and its standard error of the powerLaw fit in PATH."""
    with open(path) as f:
        fits = json.load(f)["fits"]
    for fit in fits:
        if fit.get("law") == "powerLaw":
            p = fit["parameters"]
            return p["K"]["value"], p["K"]["standardError"], p["alpha"]["value"], p["alpha"]["standardError"]
    raise SystemExit(f"designTable.py: {path}: no powerLaw fit (the viscometer stage's wetgran-fit powerlaw)")


def main():
    manifest_file, out = sys.argv[1], sys.argv[2]
    with open(manifest_file) as f:
        manifest = json.load(f)
    names = [name for name, *_ in manifest["factors"]]
    lines = ["# calibration design table (workflow/calibration.smk; docs/file-formats.md)"]
    # a linear factor's box as LOW, HIGH (the format's first form), a log factor's with ", log"
    lines += [f"# factor.{name} = {low!r}, {high!r}" + (", log" if scale == "log" else "")
              for name, low, high, scale in manifest["factors"]]
    lines.append("name,p_e[Pa]," + ",".join(f"x_{n}" for n in names) + ",K[Pa s],K_se[Pa s],alpha,alpha_se")
    for point in manifest["points"]:
        for pe, path in point["fits"].items():
            K, sK, alpha, sA = power_law(path)
            lines.append(f"{point['name']},{pe}," + ",".join(repr(float(v)) for v in point["x"]) +
                         f",{K!r},{sK!r},{alpha!r},{sA!r}")
    tmp = os.path.join(os.path.dirname(os.path.abspath(out)), "." + os.path.basename(out) + ".partial")
    with open(tmp, "w") as f:
        f.write("\n".join(lines) + "\n")
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, out)


if __name__ == "__main__":
    main()
