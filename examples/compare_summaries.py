#!/usr/bin/env python3
"""Compare two summary.json files (simulate's and a co-simulation's): same
keys in the same order, every value bit for bit equal except the measured
compute times (tc_mean, tc_max, their per-vehicle lists and the wall-time
tc_wall_mean, tc_wall_max). Exit 1 on a
difference.

    python examples/compare_summaries.py SIMULATE/summary.json COSIM/summary.json
"""

import json
import sys

TIMING = {"tc_mean", "tc_max", "tc_mean_per_vehicle", "tc_max_per_vehicle",
          "tc_wall_mean", "tc_wall_max"}


def compare(a, b):
    """The differing keys (timing keys excluded), or a key-set message."""
    if list(a) != list(b):
        return [f"keys differ: {list(a)} vs {list(b)}"]
    return [f"{k}: {a[k]!r} vs {b[k]!r}" for k in a if k not in TIMING and a[k] != b[k]]


def main(argv):
    a = json.load(open(argv[1]))
    b = json.load(open(argv[2]))
    diff = compare(a, b)
    if diff:
        print("summaries differ:\n  " + "\n  ".join(diff))
        return 1
    print(f"summaries identical ({len(a) - len(TIMING)} keys bit for bit; "
          f"measured compute times differ as clocks do: tc_mean {a['tc_mean']:.5f} vs {b['tc_mean']:.5f})")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
