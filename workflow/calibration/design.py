"""The design of a calibration campaign (workflow/calibration.smk, docs/calibration.md):
which DEM parameter combinations it runs, in coded units x in [-1, 1] and in physical
units, read from the campaign preset's `factors` and `design`.

Two designs, both standard response-surface designs (Box, Hunter & Hunter, "Statistics
for Experimenters", 2nd ed., chapters 6 and 11; Montgomery, "Design and Analysis of
Experiments", chapters 8 and 11):

- fractional_factorial: the 2^(k-1) half fraction with the defining relation
  I = x_1 x_2 ... x_k (the last factor is the product of the others), resolution k:
  for k = 4 the main effects are free of two-factor interactions. Plus `centre_points`
  runs at x = 0, which measure the curvature the corners cannot.
- factorial: the full 2^k corners plus `centre_points` centres (main effects and all
  interactions; the smallest design for two factors).
- points: the coded points listed in `design.points` (each |x_i| <= 1), plus
  `centre_points` centres: a subset of one of the designs above where the budget does
  not allow all of it (e.g. a D-optimal subset of a half fraction's corners, whose
  choice the preset explains).
- central_composite: the full 2^k corners, 2k axial points at +-`axial` (1 = face-centred,
  the box is not left) and `centre_points` centres: a full quadratic is estimable.

Each factor is coded on a linear scale (x = -1 at `low`, +1 at `high`, the centre their
mean) or, with `scale: log`, on a logarithmic one (the centre the geometric mean, x
linear in ln value): the choice for a parameter whose effect saturates or spans decades,
as the macroscopic friction does over the sliding friction mu_C (it rises steeply from
0.01 and hardly moves above ~0.2; docs/calibration.md), so that a low-order response
surface fits it (Box & Draper, "Response Surfaces, Mixtures, and Ridge Analyses", 2nd
ed., section 8.4: transformations of the predictors).

The file is imported by the Snakefile at parse time (the runs must be known to the DAG)
and run as a script by the ctest of the design (`design.py PRESET` prints the table).
"""
import itertools
import math
import sys

FACTOR_KEYS = ("mu_c", "mu_r", "vb_nl", "theta_deg")
# allowed physical ranges, the DEM's (wetgran-dem keys): a design outside is refused here
# rather than by the DEM reader an hour into the campaign
FACTOR_RANGES = {
    "mu_c": (0.0, 10.0, "material.contact.friction_coefficient"),
    "mu_r": (0.0, 10.0, "material.contact.rolling_friction_coefficient"),
    "vb_nl": (1e-9, 1e6, "material.capillary.bridge_volume_nl"),
    "theta_deg": (0.0, 89.999, "material.capillary.contact_angle_deg"),
}


SCALES = ("linear", "log")


class DesignError(ValueError):
    pass


def _factor_box(preset_file, factors):
    if not isinstance(factors, dict) or not factors:
        raise DesignError(f"{preset_file}: 'factors' must map factor names to {{low, high}}; "
                          f"allowed names: {', '.join(FACTOR_KEYS)}")
    box = []
    for name, spec in factors.items():
        if name not in FACTOR_RANGES:
            raise DesignError(f"{preset_file}: factors.{name}: unknown factor; allowed: "
                              f"{', '.join(FACTOR_KEYS)}")
        if not isinstance(spec, dict) or "low" not in spec or "high" not in spec:
            raise DesignError(f"{preset_file}: factors.{name}: needs 'low' and 'high'")
        unknown = sorted(set(spec) - {"low", "high", "scale"})
        if unknown:
            raise DesignError(f"{preset_file}: factors.{name}: unknown key(s) {', '.join(unknown)}; "
                              f"allowed: low, high, scale")
        low, high = float(spec["low"]), float(spec["high"])
        lo, hi, key = FACTOR_RANGES[name]
        if not (lo <= low < high <= hi):
            raise DesignError(f"{preset_file}: factors.{name}: low = {low:g}, high = {high:g}; "
                              f"need {lo:g} <= low < high <= {hi:g} (the DEM key {key})")
        scale = str(spec.get("scale", "linear"))
        if scale not in SCALES:
            raise DesignError(f"{preset_file}: factors.{name}.scale = '{scale}'; allowed: {', '.join(SCALES)}")
        if scale == "log" and not low > 0.0:
            raise DesignError(f"{preset_file}: factors.{name}: scale log needs low > 0 (low = {low:g})")
        box.append((name, low, high, scale))
    return box


def coded_points(kind, k, centre_points, axial=1.0, preset_file="preset", listed=None):
    """The design in coded units, a list of k-tuples."""
    if kind == "points":
        if not isinstance(listed, list) or not listed:
            raise DesignError(f"{preset_file}: design.type points needs design.points, a list of coded points")
        points = []
        for i, p in enumerate(listed):
            if not isinstance(p, list) or len(p) != k or not all(isinstance(v, (int, float)) and -1 <= v <= 1 for v in p):
                raise DesignError(f"{preset_file}: design.points[{i}] = {p}: need {k} coded values in [-1, 1] "
                                  f"(one per factor, in the order of 'factors')")
            points.append(tuple(float(v) for v in p))
    elif kind == "fractional_factorial":
        if k < 3:
            raise DesignError(f"{preset_file}: design.type fractional_factorial needs at least 3 "
                              f"factors (k = {k}); use central_composite")
        points = [c + (math.prod(c),) for c in itertools.product((-1.0, 1.0), repeat=k - 1)]
    elif kind == "factorial":
        points = [tuple(c) for c in itertools.product((-1.0, 1.0), repeat=k)]
    elif kind == "central_composite":
        if not (0.0 < axial <= 2.0):
            raise DesignError(f"{preset_file}: design.axial = {axial:g}; allowed (0, 2] "
                              f"(1 = face-centred)")
        points = [tuple(c) for c in itertools.product((-1.0, 1.0), repeat=k)]
        for i in range(k):
            for s in (-axial, axial):
                points.append(tuple(s if j == i else 0.0 for j in range(k)))
    else:
        raise DesignError(f"{preset_file}: design.type = '{kind}'; allowed: "
                          f"fractional_factorial, factorial, central_composite, points")
    if not (0 <= centre_points <= 10):
        raise DesignError(f"{preset_file}: design.centre_points = {centre_points}; allowed 0-10")
    # one centre run is enough for a deterministic DEM (same seed: replicates are equal)
    points += [tuple(0.0 for _ in range(k))] * min(centre_points, 1)
    return points


def physical_value(low, high, scale, x):
    """Coded -> physical for one factor: the centre of the box plus x times its
    half-width, in the value (linear) or in its logarithm (log)."""
    if scale == "log":
        return math.exp(0.5 * (math.log(low) + math.log(high)) + 0.5 * x * (math.log(high) - math.log(low)))
    return 0.5 * (low + high) + 0.5 * x * (high - low)


def coded_value(low, high, scale, value):
    """Physical -> coded for one factor (the inverse of physical_value)."""
    if scale == "log":
        return (2.0 * math.log(value) - math.log(low) - math.log(high)) / (math.log(high) - math.log(low))
    return (2.0 * value - low - high) / (high - low)


def physical(box, x):
    """Coded -> physical for a design point: {name: value}."""
    # rounded to 12 significant digits: 0.3 - 0.2 is 0.09999999999999998 in binary, and
    # the value is written into the DEM configuration as text
    return {name: float(f"{physical_value(low, high, scale, xi):.12g}")
            for (name, low, high, scale), xi in zip(box, x)}


def point_name(values):
    """A run name that says its parameters (so a changed design is a new run)."""
    tags = {"mu_c": "muc", "mu_r": "mur", "vb_nl": "vb", "theta_deg": "th"}
    return "-".join(f"{tags[n]}{values[n]:.4g}" for n in values)


def design(preset_file, preset):
    """The design points: a list of (name, coded tuple, physical dict)."""
    box = _factor_box(preset_file, preset.get("factors"))
    spec = preset.get("design") or {}
    points = coded_points(str(spec.get("type", "fractional_factorial")), len(box),
                          int(spec.get("centre_points", 1)), float(spec.get("axial", 1.0)),
                          preset_file, spec.get("points"))
    out = []
    for x in points:
        values = physical(box, x)
        out.append((point_name(values), x, values))
    return box, out


if __name__ == "__main__":
    import yaml
    with open(sys.argv[1]) as f:
        preset = yaml.safe_load(f)
    box, points = design(sys.argv[1], preset)
    print("name," + ",".join(f"x_{n}" for n, *_ in box) + "," + ",".join(n for n, *_ in box))
    for name, x, values in points:
        print(name + "," + ",".join(f"{v:g}" for v in x) + "," + ",".join(f"{values[n]:g}" for n, *_ in box))
