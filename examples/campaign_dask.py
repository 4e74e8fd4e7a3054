#!/usr/bin/env python3
"""The safety campaign of `auv-formation campaign` on a Dask `distributed`
cluster: one task per scenario, each running `auv-formation campaign --only
ID` (the same generator and the same in-process closed loop, so every row is
the in-process campaign's row for the same seed; only tc_max, a compute-time
measurement, differs). Writes DIR/campaign.csv with the same columns, in id
order, DIR/failures/<id>.toml for every failing scenario (the same replayable
files) and DIR/summary.json with the totals and the wall time.

    # a local cluster of 2 worker processes on this machine
    python examples/campaign_dask.py --scenarios 200 --seed 1 --workers 2 --out DIR
    # an existing cluster (every worker must see the binary at --binary)
    python examples/campaign_dask.py --scenarios 200 --seed 1 \\
        --scheduler tcp://host:8786 --binary /shared/auv-formation --out DIR

Why the CLI and not the FMUs: a task is one whole closed-loop run, and the
CLI runs exactly the loop of the in-process campaign (bit-identical rows)
with no per-period Python overhead; the FMUs would need a co-simulation
master in every task for the same numbers, more slowly.
"""

import argparse
import csv
import json
import os
import pathlib
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[1]
COLUMNS = ["id", "seed", "vehicles", "obstacles", "danger_entries", "collisions", "goal_reached", "iae", "tc_max"]


def run_one(binary, seed, scenario_id, duration=None, collision_distance=None):
    """Run scenario `scenario_id` of campaign `seed` (on a worker): its CSV
    row as a dict of strings and the text of its failure file (or None)."""
    with tempfile.TemporaryDirectory(prefix="campaign-task-") as out:
        cmd = [binary, "campaign", "--seed", str(seed), "--only", str(scenario_id), "--out", out, "--quiet"]
        if duration is not None:
            cmd += ["--duration", str(duration)]
        if collision_distance is not None:
            cmd += ["--collision-distance", str(collision_distance)]
        done = subprocess.run(cmd, capture_output=True, text=True)
        if done.returncode != 0:
            raise RuntimeError(f"scenario {scenario_id}: {' '.join(cmd)} failed: {done.stderr.strip()}")
        with open(os.path.join(out, "campaign.csv"), newline="") as f:
            reader = csv.DictReader(f)
            if reader.fieldnames != COLUMNS:
                raise RuntimeError(f"scenario {scenario_id}: unexpected columns {reader.fieldnames}")
            rows = list(reader)
        if len(rows) != 1 or rows[0]["id"] != str(scenario_id):
            raise RuntimeError(f"scenario {scenario_id}: expected one row, got {rows}")
        failure = pathlib.Path(out, "failures", f"{scenario_id}.toml")
        return rows[0], (failure.read_text() if failure.is_file() else None)


def failed(row):
    return int(row["danger_entries"]) > 0 or int(row["collisions"]) > 0 or row["goal_reached"] != "true"


def write_outputs(out, rows, failures, seed, wall_time, workers):
    """campaign.csv (id order), failures/<id>.toml, summary.json."""
    out = pathlib.Path(out)
    (out / "failures").mkdir(parents=True, exist_ok=True)
    rows = sorted(rows, key=lambda r: int(r["id"]))
    with open(out / "campaign.csv", "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(COLUMNS)
        for r in rows:
            w.writerow([r[c] for c in COLUMNS])
    for sid, text in failures.items():
        (out / "failures" / f"{sid}.toml").write_text(text)
    n = len(rows)
    goal = sum(r["goal_reached"] == "true" for r in rows)
    summary = {
        "seed": seed,
        "scenarios": n,
        "workers": workers,
        "danger_entries": sum(int(r["danger_entries"]) for r in rows),
        "scenarios_with_entries": sum(int(r["danger_entries"]) > 0 for r in rows),
        "collisions": sum(int(r["collisions"]) for r in rows),
        "scenarios_with_collisions": sum(int(r["collisions"]) > 0 for r in rows),
        "goal_reached": goal,
        "goal_reached_percent": 100.0 * goal / max(n, 1),
        "failures": [int(r["id"]) for r in rows if failed(r)],
        "wall_time": wall_time,
    }
    (out / "summary.json").write_text(json.dumps(summary, indent=2) + "\n")
    return summary


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--scenarios", type=int, default=200, help="scenarios (ids 0..N)")
    p.add_argument("--seed", type=int, default=1, help="master seed S of the campaign")
    p.add_argument("--duration", type=float, help="cap every scenario's time limit, s")
    p.add_argument("--collision-distance", type=float, help="vehicle-pair collision distance, m")
    p.add_argument("--out", required=True, help="output directory")
    p.add_argument("--scheduler", help="address of a running scheduler (tcp://host:8786); default: a LocalCluster")
    p.add_argument("--workers", type=int, default=2, help="worker processes of the LocalCluster")
    p.add_argument(
        "--binary",
        default=os.environ.get("AUVF_BIN", str(ROOT / "target" / "release" / "auv-formation")),
        help="auv-formation executable, as the workers see it (default: $AUVF_BIN or target/release)",
    )
    a = p.parse_args(argv)
    from dask.distributed import Client, LocalCluster, as_completed

    if a.scheduler:
        cluster = None
        client = Client(a.scheduler)
    else:
        cluster = LocalCluster(
            n_workers=a.workers, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None
        )
        client = Client(cluster)
    t0 = time.monotonic()
    try:
        workers = len(client.scheduler_info()["workers"])
        futures = [
            client.submit(run_one, a.binary, a.seed, i, a.duration, a.collision_distance, key=f"campaign-{a.seed}-{i}", pure=False)
            for i in range(a.scenarios)
        ]
        rows, failures = [], {}
        for k, fut in enumerate(as_completed(futures), 1):
            row, text = fut.result()
            rows.append(row)
            if text is not None:
                failures[int(row["id"])] = text
            print(f"\r{k}/{a.scenarios} scenarios, {len(failures)} failing", end="", file=sys.stderr, flush=True)
        print(file=sys.stderr)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    s = write_outputs(a.out, rows, failures, a.seed, time.monotonic() - t0, workers)
    print(
        f"{s['scenarios']} scenarios on {workers} workers in {s['wall_time']:.1f} s: "
        f"{s['danger_entries']} danger-zone entries, {s['collisions']} collisions, "
        f"goal reached {s['goal_reached_percent']:.1f} %, {len(s['failures'])} failing"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
