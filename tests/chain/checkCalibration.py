#!/usr/bin/env python3
"""Checks a calibration campaign that ran on a flow curve the chain made with known
parameters (cases/calibration/tiny.yaml, `truth`): the calibrated parameters must lie
within two of the standard errors the campaign reports of the truth (about 95 % for a
normal error), at least one of them must be determined (a standard error under a quarter
of the design's box: a campaign that reports everything as unknown would pass trivially),
and the report must show the flow curves of every level.

    checkCalibration.py PRESET.yaml OUT
"""
import json
import os
import sys

import yaml


def main():
    preset_file, out = sys.argv[1], sys.argv[2]
    with open(preset_file) as f:
        preset = yaml.safe_load(f)
    with open(os.path.join(out, "calibration", "calibration.json")) as f:
        cal = json.load(f)
    truth = preset["truth"]
    failures, determined = [], 0
    for factor in cal["factors"]:
        name, width = factor["name"], factor["high"] - factor["low"]
        value, se = cal["best"]["parameters"][name], cal["best"]["standardErrors"][name]
        off = abs(value - truth[name])
        if se is None:
            failures.append(f"{name} = {value:.4g} ended on the box's edge (no standard error); the truth "
                            f"{truth[name]:.4g} lies inside")
            continue
        print(f"{name}: calibrated {value:.4g} +- {se:.3g}, truth {truth[name]:.4g}, off by {off:.3g} "
              f"= {off / se if se > 0 else float('inf'):.2f} standard errors (box {factor['low']:g}-{factor['high']:g})")
        if not off <= 2.0 * se:
            failures.append(f"{name} = {value:.4g} +- {se:.3g} misses the truth {truth[name]:.4g} by more than 2 standard errors")
        if se < 0.25 * width:
            determined += 1
    if determined == 0:
        failures.append("no parameter is determined (every standard error over a quarter of its box)")
    conf = cal.get("confirmation")
    if not conf or not conf["rmsLnEta"] == conf["rmsLnEta"]:
        failures.append("no confirmation run in calibration.json")
    else:
        print(f"rms of ln eta: surrogate {cal['best']['rmsLnEta']:.3g}, confirmation run {conf['rmsLnEta']:.3g}")
    html = open(os.path.join(out, "report", "calibration.html")).read()
    if html.count("<img") != len(cal["levels"]):
        failures.append(f"the report shows {html.count('<img')} figures for {len(cal['levels'])} p_e levels")
    for f in failures:
        print("FAILED:", f)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
