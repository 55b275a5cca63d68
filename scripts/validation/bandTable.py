#!/usr/bin/env python3
"""The table of the shear-band campaign (workflow/bandCheck.smk, docs/validation.md).

For each kept run folder (cases/dem/validation/results/band/NAME/) one Markdown row:
the run, its shear-band verdict (run.log, or verdict.log of an off-line coarse-grain), R_c and W at the
bottom and at the surface (the lowest and highest rows of shearBands.csv whose Eq. 21 fit
converged, status 0), mu_m through the origin (fit-origin.log's flowRule.json, or the
refusal), and the packing's order (structure.log: q6, solid-like fraction).
Only the standard library is used.
"""
import csv
import json
import os
import re
import sys


def band_rows(folder):
    with open(os.path.join(folder, "shearBands.csv"), newline="") as f:
        rows = [r for r in csv.DictReader(f) if not r["z"].startswith("#")]
    return [r for r in rows if int(float(r["status"])) == 0]


def mm(x):
    return f"{1e3 * float(x):.1f}"


def find_parameter(node, names):
    """The first {"value", "standardError"} entry named one of `names` in a JSON tree."""
    if isinstance(node, dict):
        params = node.get("parameters")
        if isinstance(params, dict):
            for n in names:
                if n in params and not params[n].get("fixed", False):
                    return params[n]
        for v in node.values():
            found = find_parameter(v, names)
            if found:
                return found
    elif isinstance(node, list):
        for v in node:
            found = find_parameter(v, names)
            if found:
                return found
    return None


def mu_m(folder):
    log = open(os.path.join(folder, "fit-origin.log")).read()
    if "refused" in log:
        return "refused"
    path = os.path.join(folder, "flowRule.json")
    if not os.path.exists(path):
        return "-"
    p = find_parameter(json.load(open(path)), ["muM", "mu_m"])
    return f"{p['value']:.3f} ± {p['standardError']:.3f}" if p else "-"


def verdict(folder):
    """The shear-band verdict (docs/coarse-graining.md) the run printed, or else the one
    an off-line `wetgran-dem coarse-grain` printed into verdict.log: its code, and for a
    band the omega/Omega measured over the static bottom."""
    for name in ("run.log", "verdict.log"):
        path = os.path.join(folder, name)
        if not os.path.exists(path):
            continue
        for line in open(path, errors="replace"):
            m = re.search(r"failed experiment \(shear-band verdict (\w+)\)", line)
            if m:
                return f"**{m.group(1)}**"
            m = re.search(r"shear-band verdict: (\w[\w ]*?):.*omega/Omega over the static bottom = ([-0-9.e]+)", line)
            if m:
                return f"{m.group(1)} (ω/Ω {float(m.group(2)):.2f})"
            m = re.search(r"shear-band verdict: (.*)", line)
            if m:
                return m.group(1).split(":")[0]
    return "-"


def structure(folder):
    text = open(os.path.join(folder, "structure.log")).read()
    m = re.search(r"q6 = ([0-9.]+), solid-like ([0-9.]+) %.*?z < 4 d\): q6 = ([0-9.]+), solid-like ([0-9.]+) %", text)
    return (f"{float(m.group(1)):.3f}", f"{float(m.group(2)):.1f}", f"{float(m.group(4)):.1f}") if m else ("-", "-", "-")


def main(folders):
    print("| run | verdict | R_c bottom [mm] | R_c surface [mm] | W surface [mm] | top z [mm] | "
          "mu_m (origin) | q6 | solid-like [%] | solid-like z < 4 d [%] |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for folder in folders:
        rows = band_rows(folder)
        name = os.path.basename(os.path.normpath(folder))
        if rows:
            lo, hi = rows[0], rows[-1]
            rc = (f"{mm(lo['Rc'])} ± {mm(lo['RcError'])}", f"{mm(hi['Rc'])} ± {mm(hi['RcError'])}",
                  f"{mm(hi['W'])} ± {mm(hi['WError'])}", mm(hi["z"]))
        else:
            rc = ("no fit", "no fit", "-", "-")
        q6, solid, bottom = structure(folder)
        print(f"| {name} | {verdict(folder)} | {' | '.join(rc)} | {mu_m(folder)} | {q6} | {solid} | {bottom} |")


if __name__ == "__main__":
    main(sys.argv[1:])
