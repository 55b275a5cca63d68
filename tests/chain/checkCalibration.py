#!/usr/bin/env python3
"""Checks a calibration campaign that ran on a flow curve the chain made with known
parameters (cases/calibration/tiny.yaml, `truth`): the truth must lie within the
uncertainty the campaign reports — along each of its principal directions (the
eigen-directions of the covariance about the best point, coded units) the distance from
the calibrated point to the truth at most 3 of that direction's standard deviations
(99.7 % for a normal error) — and at least one direction must be determined (standard
deviation under half the box: a campaign that reported everything as unknown would pass
trivially). Where a factor is free (inside the box), its own standard error is printed
beside the truth. The report must show the flow curves of every level.

    checkCalibration.py PRESET.yaml OUT
"""
import json
import os
import sys

import yaml

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "workflow", "calibration"))
from design import coded_value  # noqa: E402  the campaign's own map (scale linear or log)


def main():
    preset_file, out = sys.argv[1], sys.argv[2]
    with open(preset_file) as f:
        preset = yaml.safe_load(f)
    with open(os.path.join(out, "calibration", "calibration.json")) as f:
        cal = json.load(f)
    truth = preset["truth"]
    failures = []
    names = [f["name"] for f in cal["factors"]]
    offset = {}
    for factor in cal["factors"]:
        name = factor["name"]
        value, se = cal["best"]["parameters"][name], cal["best"]["standardErrors"][name]
        # calibrated - truth in coded units (half the box = 1), on the factor's scale
        offset[name] = cal["best"]["coded"][name] - coded_value(factor["low"], factor["high"],
                                                                factor.get("scale", "linear"), truth[name])
        print(f"{name}: calibrated {value:.4g}" + (f" +- {se:.3g}" if se is not None else " (on the box's edge)")
              + f", truth {truth[name]:.4g} (box {factor['low']:g}-{factor['high']:g}, {factor.get('scale', 'linear')})")
    determined = 0
    for d in cal["directions"]:
        along = sum(d["coded"][n] * offset[n] for n in names)
        sd = d["standardDeviationCoded"]
        combination = ", ".join("%+.2f x_%s" % (d["coded"][n], n) for n in names)
        print(f"direction {combination}: calibrated - truth = "
              f"{along:+.3f}, standard deviation {sd:.3g} ({abs(along) / sd:.2f} of them)")
        if not abs(along) <= 3.0 * sd:
            failures.append(f"along {d['coded']} the truth lies {abs(along) / sd:.2f} standard deviations away (> 3)")
        if sd < 0.5:
            determined += 1
    if determined == 0:
        failures.append("no direction is determined (every standard deviation over half the box)")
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
