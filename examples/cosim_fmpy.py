#!/usr/bin/env python3
"""Co-simulation of the two FMUs with fmpy's FMU2Slave: the formation
controller (AuvFormationController.fmu) and the AUV plant
(AuvFormationPlant.fmu), stepped together, Gauss-Seidel, at the control
period T with time t = k*T.

Each period k: the plant's outputs at t_k go to the controller's inputs of
the same names; the controller steps (observes, solves) and its commands go
to the plant; the plant steps over [t_k, t_k + T]. The run ends after
run.steps periods or when the plant reports mission.complete; fmi2Terminate
then lets the controller record the final period. This is the sequence of
`auv-formation simulate`, so the results agree with it bit for bit (except
the measured compute times Tc).

Writes OUT/trajectory.csv, OUT/summary.json (the keys of simulate's), and
figures (OUT/trajectory_xy.png, OUT/danger_margin.png, OUT/window.png).

    python examples/cosim_fmpy.py --out out/cosim [--plant target/fmu/AuvFormationPlant.fmu]
        [--controller target/fmu/AuvFormationController.fmu] [--scenario FILE] [--seed S]
        [--duration SECONDS] [--no-plots]
"""

import argparse
import csv
import json
import math
import os
import pathlib
import shutil
import sys
import tempfile
import threading
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import cosim_common  # noqa: E402

from fmpy import extract, read_model_description  # noqa: E402
from fmpy.fmi2 import FMU2Slave  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
DEFAULT_PLANT = ROOT / "target" / "fmu" / "AuvFormationPlant.fmu"
DEFAULT_CONTROLLER = ROOT / "target" / "fmu" / "AuvFormationController.fmu"

ETA = ["position.x", "position.y", "position.z", "attitude.pitch", "attitude.yaw"]
NU = ["velocity.u", "velocity.v", "velocity.w", "velocity.q", "velocity.r"]
CMD = ["command.surge_accel", "command.sway_accel", "command.heave_accel",
       "command.pitch_accel", "command.yaw_accel"]
MAX_OBSTACLES = 12

CSV_HEADER = ["t", "vehicle", "name", "x", "y", "z", "theta_deg", "psi_deg", "u", "v", "w", "q", "r",
              "x_desired", "y_desired", "z_desired", "window", "cmd_u", "cmd_v", "cmd_w", "cmd_q", "cmd_r",
              "thrust_surge", "thrust_sway", "thrust_heave", "rudder_horizontal_deg", "rudder_vertical_deg",
              "danger_margin", "nearest_vehicle", "tc"]


class Fmu:
    """One FMU: its description, its unzipped directory and an FMU2Slave."""

    def __init__(self, path, name, unzip_root):
        self.md = read_model_description(str(path))
        self.dir = extract(str(path), unzipdir=os.path.join(unzip_root, name))
        self.vars = {v.name: v for v in self.md.modelVariables}
        self.slave = FMU2Slave(guid=self.md.guid, unzipDirectory=self.dir,
                               modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)

    def vr(self, name):
        return self.vars[name].valueReference

    def set(self, values):
        """Set parameters by name (bool, int, str or float)."""
        for name, value in values.items():
            v = self.vr(name)
            if isinstance(value, bool):
                self.slave.setBoolean([v], [value])
            elif isinstance(value, int):
                self.slave.setInteger([v], [value])
            elif isinstance(value, str):
                self.slave.setString([v], [value])
            else:
                self.slave.setReal([v], [float(value)])


def connections(src, dst, n):
    """(type, [source vrs], [destination vrs]) for every input of dst that is
    an output of src with the same name (vehicle blocks 1..n only)."""
    out = {}
    for name, v in dst.vars.items():
        if v.causality != "input" or name not in src.vars or src.vars[name].causality != "output":
            continue
        if name.startswith("auv["):
            idx = int(name[4:name.index("]")])
            if idx > n:
                continue
        out.setdefault(v.type, ([], []))
        out[v.type][0].append(src.vars[name].valueReference)
        out[v.type][1].append(v.valueReference)
    return out


def dist(a, b):
    return math.sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]))


def fmt(x):
    """Floats as Rust's `{}` writes them where it matters (NaN, integers)."""
    if isinstance(x, float):
        if math.isnan(x):
            return "NaN"
        if x == int(x) and abs(x) < 1e16:
            return str(int(x)) if x != 0 or math.copysign(1, x) > 0 else "-0"
        return repr(x)
    return str(x)


def run(plant_fmu=DEFAULT_PLANT, controller_fmu=DEFAULT_CONTROLLER, out=None, scenario=None, seed=None,
        duration=None, plots=True, record=True, controller_params=None):
    """Run the co-simulation; returns (summary dict, wall seconds of the stepping loop).
    Writes trajectory.csv, summary.json (and figures) into `out` if given.
    `controller_params` sets more controller parameters by name (e.g. its own
    `seed`, which leaves the plant's world unchanged)."""
    preload = None
    if out is not None and plots:
        # matplotlib's import (~0.7 s) overlaps the stepping, which runs in the
        # FMUs' native code with the GIL released
        preload = threading.Thread(target=_import_matplotlib, daemon=True)
        preload.start()
    unzip_root = tempfile.mkdtemp(prefix="auvf_cosim_")
    try:
        plant = Fmu(plant_fmu, "plant", unzip_root)
        ctrl = Fmu(controller_fmu, "controller", unzip_root)
        for f in (plant, ctrl):
            f.slave.instantiate()
            f.slave.setupExperiment(startTime=0.0)
        params = {}
        if scenario is not None:
            params["scenario"] = str(pathlib.Path(scenario).resolve())
        if seed is not None:
            params["seed"] = int(seed)
        plant.set(params)
        cparams = dict(params)
        if duration is not None:
            cparams["duration"] = float(duration)
        cparams.update(controller_params or {})
        ctrl.set(cparams)
        for f in (plant, ctrl):
            f.slave.enterInitializationMode()
            f.slave.exitInitializationMode()
        n = plant.slave.getInteger([plant.vr("vehicles.count")])[0]
        n_obs = plant.slave.getInteger([plant.vr("obstacles.count")])[0]
        T = ctrl.slave.getReal([ctrl.vr("run.control_period")])[0]
        steps = ctrl.slave.getInteger([ctrl.vr("run.steps")])[0]
        names = plant.slave.getString([plant.vr(f"auv[{i + 1}].name") for i in range(n)])
        names = [s.decode() if isinstance(s, bytes) else s for s in names]
        danger = plant.slave.getReal([plant.vr("zones.obstacle_danger")])[0]

        conn = connections(plant, ctrl, n)
        real_src, real_dst = conn.get("Real", ([], []))
        int_src, int_dst = conn.get("Integer", ([], []))
        bool_src, bool_dst = conn.get("Boolean", ([], []))
        cmd_src = [ctrl.vr(f"auv[{i + 1}].{c}") for i in range(n) for c in CMD]
        cmd_dst = [plant.vr(f"auv[{i + 1}].{c}") for i in range(n) for c in CMD]
        complete_vr = plant.vr("mission.complete")
        # what the trajectory needs, per vehicle
        pose_vrs = [plant.vr(f"auv[{i + 1}].{c}") for i in range(n) for c in ETA + NU]
        act_vrs = [plant.vr(f"auv[{i + 1}].{c}") for i in range(n)
                   for c in ("thrust.surge", "thrust.sway", "thrust.heave", "rudder.horizontal", "rudder.vertical")]
        obs_vrs = [plant.vr(f"obstacle[{l + 1}].{c}") for l in range(n_obs) for c in ("x", "y", "z", "radius")]
        ctl_vrs = [ctrl.vr(f"auv[{i + 1}].{c}") for i in range(n)
                   for c in ("desired.x", "desired.y", "desired.z", "compute_time")]
        win_vrs = [ctrl.vr(f"auv[{i + 1}].window") for i in range(n)]

        rows = []
        t0 = time.perf_counter()
        k = 0
        while True:
            t = k * T
            ctrl.slave.setReal(real_dst, plant.slave.getReal(real_src))
            if int_src:
                ctrl.slave.setInteger(int_dst, plant.slave.getInteger(int_src))
            if bool_src:
                ctrl.slave.setBoolean(bool_dst, plant.slave.getBoolean(bool_src))
            complete = plant.slave.getBoolean([complete_vr])[0]
            if k == steps or complete:
                break
            ctrl.slave.doStep(t, T)
            u = ctrl.slave.getReal(cmd_src)
            plant.slave.setReal(cmd_dst, u)
            if record:
                rows.append((t, plant.slave.getReal(pose_vrs), plant.slave.getReal(act_vrs),
                             plant.slave.getReal(obs_vrs) if obs_vrs else [], ctrl.slave.getReal(ctl_vrs),
                             ctrl.slave.getInteger(win_vrs), u))
            plant.slave.doStep(t, T)
            k += 1
        ctrl.slave.terminate()
        plant.slave.terminate()
        wall = time.perf_counter() - t0
        summary = read_summary(plant, ctrl, n, n_obs)
        for f in (plant, ctrl):
            f.slave.freeInstance()
    finally:
        shutil.rmtree(unzip_root, ignore_errors=True)
    if out is not None:
        out = pathlib.Path(out)
        out.mkdir(parents=True, exist_ok=True)
        traj = trajectory(rows, n, names, danger, T)
        with open(out / "trajectory.csv", "w", newline="") as fh:
            w = csv.writer(fh, lineterminator="\n")
            w.writerow(CSV_HEADER)
            for r in traj:
                w.writerow([fmt(x) for x in r])
        with open(out / "summary.json", "w") as fh:
            json.dump(summary, fh, indent=2)
            fh.write("\n")
        if plots:
            if preload is not None:
                preload.join()
            figures(out, traj, n, names, [[(o[4 * l:4 * l + 3], o[4 * l + 3]) for l in range(len(o) // 4)]
                                          for (_, _, _, o, _, _, _) in rows])
    return summary, wall


def read_summary(plant, ctrl, n, n_obs):
    """The summary of the run, keys and order of simulate's summary.json: the
    tracking metrics from the controller, the safety metrics (ground truth at
    every plant step) from the plant (cosim_common.summary's reading)."""
    def get(component, kind, name):
        fmu = ctrl if component == "controller" else plant
        return getattr(fmu.slave, "get" + kind)([fmu.vr(name)])[0]
    return cosim_common.summary(get, n, n_obs)


def trajectory(rows, n, names, danger, T):
    """The rows of trajectory.csv, computed as simulate computes them."""
    out = []
    for (t, pose, act, obs, ctl, win, u) in rows:
        obstacles = [(obs[4 * l:4 * l + 3], obs[4 * l + 3]) for l in range(len(obs) // 4)]
        pos = [pose[10 * i:10 * i + 3] for i in range(n)]
        for i in range(n):
            eta = pose[10 * i:10 * i + 5]
            nu = pose[10 * i + 5:10 * i + 10]
            p = pos[i]
            dm = min((dist(p, c) - r - danger for (c, r) in obstacles), default=math.inf)
            nv = min((dist(p, pos[j]) for j in range(n) if j != i), default=math.inf)
            a = act[5 * i:5 * i + 5]
            c = ctl[4 * i:4 * i + 4]
            out.append([t, i, names[i], eta[0], eta[1], eta[2], math.degrees(eta[3]), math.degrees(eta[4]),
                        *nu, c[0], c[1], c[2], int(win[i]), *u[5 * i:5 * i + 5], a[0], a[1], a[2],
                        math.degrees(a[3]), math.degrees(a[4]), dm, nv, c[3] / T])
    return out


def _import_matplotlib():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot  # noqa: F401


def figures(out, traj, n, names, obstacles=None):
    """Top view of the paths, danger margins and windows over time."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    by = [[r for r in traj if r[1] == i] for i in range(n)]
    fig, ax = plt.subplots(figsize=(8, 5))
    for i in range(n):
        ax.plot([r[3] for r in by[i]], [r[4] for r in by[i]], label=names[i])
    for l, track in enumerate(zip(*obstacles)) if obstacles else []:
        ax.plot([c[0] for c, _ in track], [c[1] for c, _ in track], "k--", lw=0.8)
        (c, r) = track[-1]
        ax.add_patch(plt.Circle((c[0], c[1]), r, color="grey", alpha=0.4))
        ax.annotate(f"O{l + 1}", (c[0], c[1]), ha="center", va="center", fontsize=8)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.legend()
    ax.set_title("Paths (top view), fmpy co-simulation")
    fig.savefig(out / "trajectory_xy.png", dpi=110)
    plt.close(fig)
    for col, name, label in ((27, "danger_margin.png", "distance to nearest danger zone (m)"),
                             (16, "window.png", "prediction window P")):
        fig, ax = plt.subplots(figsize=(8, 4))
        for i in range(n):
            ax.plot([r[0] for r in by[i]], [r[col] for r in by[i]], label=names[i])
        if col == 27:
            ax.axhline(0.0, color="k", lw=0.8)
        ax.set_xlabel("t (s)")
        ax.set_ylabel(label)
        ax.legend()
        fig.savefig(out / name, dpi=110)
        plt.close(fig)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--plant", default=str(DEFAULT_PLANT))
    ap.add_argument("--controller", default=str(DEFAULT_CONTROLLER))
    ap.add_argument("--scenario", default=None, help="scenario file (default: the paper's, in the FMUs' resources)")
    ap.add_argument("--seed", type=int, default=None)
    ap.add_argument("--duration", type=float, default=None)
    ap.add_argument("--out", required=True)
    ap.add_argument("--no-plots", action="store_true")
    a = ap.parse_args(argv)
    summary, wall = run(a.plant, a.controller, a.out, a.scenario, a.seed, a.duration, plots=not a.no_plots)
    print(json.dumps(summary, indent=2))
    print(f"co-simulation loop: {wall:.3f} s wall; outputs in {a.out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
