"""Shared by the libcosim and ecos masters (examples/cosim_libcosim.py,
examples/cosim_ecos.py): the summary of a run, with the keys and order of
`auv-formation simulate`'s summary.json (and of examples/cosim_fmpy.py), read
from the two FMUs through a getter, and a comparison with a reference summary.
"""

import json
import math

# Summary keys that are compute-time measurements (never compared).
MEASURED = ("tc_mean", "tc_max", "tc_mean_per_vehicle", "tc_max_per_vehicle",
            "tc_wall_mean", "tc_wall_max")


def summary(get, n, n_obs):
    """The summary of a run. `get(component, type, name)` reads one variable:
    component "plant" or "controller", type "Real", "Integer" or "Boolean"."""
    cr = lambda name: float(get("controller", "Real", name))
    ci = lambda name: int(get("controller", "Integer", name))
    cb = lambda name: bool(get("controller", "Boolean", name))
    pr = lambda name: float(get("plant", "Real", name))
    pi = lambda name: int(get("plant", "Integer", name))
    return {
        "iae": cr("metrics.iae"),
        "gs": cr("metrics.gs"),
        "vc": cr("metrics.vc"),
        "tc_mean": cr("metrics.tc_mean"),
        "tc_max": cr("metrics.tc_max"),
        "tc_mean_per_vehicle": [cr(f"auv[{i + 1}].metrics.tc_mean") for i in range(n)],
        "tc_max_per_vehicle": [cr(f"auv[{i + 1}].metrics.tc_max") for i in range(n)],
        "tc_wall_mean": cr("metrics.tc_wall_mean"),
        "tc_wall_max": cr("metrics.tc_wall_max"),
        "danger_entries": pi("metrics.danger_entries"),
        "danger_time": pr("metrics.danger_time"),
        "min_separation": pr("metrics.min_separation"),
        "min_danger_margin": pr("metrics.min_danger_margin"),
        "min_obstacle_margin": [pr(f"obstacle[{l + 1}].min_margin") for l in range(n_obs)],
        "goal_error": cr("metrics.goal_error"),
        "time_to_goal": cr("metrics.time_to_goal"),
        "goal_reached": cb("metrics.goal_reached"),
        "path_length": [cr(f"auv[{i + 1}].metrics.path_length") for i in range(n)],
        "mean_window": cr("metrics.mean_window"),
        "steps": ci("metrics.steps"),
        "duration": cr("metrics.duration"),
        "infeasible_solves": ci("metrics.infeasible_solves"),
        "failed_solves": ci("metrics.failed_solves"),
    }


def differences(a, b):
    """{key: (a, b, |a-b|, relative)} for every compared key of two summaries
    (lists element-wise: the largest difference)."""
    out = {}
    for k, va in a.items():
        if k in MEASURED or k not in b:
            continue
        vb = b[k]
        if isinstance(va, list):
            pairs = list(zip(va, vb))
        else:
            pairs = [(va, vb)]
        worst = (0.0, 0.0)
        for x, y in pairs:
            x, y = float(x), float(y)
            d = abs(x - y)
            rel = d / max(abs(x), abs(y), 1e-12)
            if d > worst[0] or (math.isnan(d)):
                worst = (d, rel)
        out[k] = (va, vb, worst[0], worst[1])
    return out


def write_summary(path, s):
    with open(path, "w") as fh:
        json.dump(s, fh, indent=2)
        fh.write("\n")
