#!/usr/bin/env python3
"""The two FMUs under fmpy, stepped Jacobi-style as libcosim and ecos step
them: at every communication point t_k = k*h both FMUs get the outputs the
other had at t_k, then both step over [t_k, t_k + h]. The controller thus
sees the plant's state at t_k (as in examples/cosim_fmpy.py), but the plant
gets each command one communication step late.

This is the reference of the Jacobi masters (docs/integration.md): the
difference between this run and examples/cosim_fmpy.py is the effect of the
delay alone, and libcosim and ecos must agree with this run. Values are
passed during initialization (as libcosim and ecos do); the run stops at the
first point where mission.complete is true, then fmi2Terminate lets the
controller record that period.

    python examples/cosim_fmpy_jacobi.py --out out/jacobi [--step SECONDS] [--duration SECONDS] [--delay-compensation]
"""

import argparse
import json
import pathlib
import shutil
import sys
import tempfile

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import cosim_common  # noqa: E402
from cosim_fmpy import DEFAULT_CONTROLLER, DEFAULT_PLANT, Fmu, connections, read_summary  # noqa: E402


def run(plant_fmu=DEFAULT_PLANT, controller_fmu=DEFAULT_CONTROLLER, step=None, duration=None, out=None,
        compensate=False, params=None):
    """Runs the Jacobi co-simulation; returns (summary, info). `compensate`
    sets the controller's `delay_compensation`; `params` more controller
    parameters by name."""
    unzip_root = tempfile.mkdtemp(prefix="auvf_jacobi_")
    try:
        plant = Fmu(plant_fmu, "plant", unzip_root)
        ctrl = Fmu(controller_fmu, "controller", unzip_root)
        for f in (plant, ctrl):
            f.slave.instantiate()
            f.slave.setupExperiment(startTime=0.0)
        if duration is not None:
            ctrl.set({"duration": float(duration)})
        if compensate:
            ctrl.set({"delay_compensation": True})
        ctrl.set(params or {})
        for f in (plant, ctrl):
            f.slave.enterInitializationMode()
            f.slave.exitInitializationMode()
        n = plant.slave.getInteger([plant.vr("vehicles.count")])[0]
        n_obs = plant.slave.getInteger([plant.vr("obstacles.count")])[0]
        T = ctrl.slave.getReal([ctrl.vr("run.control_period")])[0]
        periods = ctrl.slave.getInteger([ctrl.vr("run.steps")])[0]
        h = T if step is None else float(step)
        per_period = round(T / h)
        if per_period < 1 or abs(per_period * h - T) > 1e-9 * T:
            raise SystemExit(f"step {h} s does not divide the control period {T} s")
        # every connection of both directions, all vehicle blocks (as the system files)
        to_ctrl = connections(plant, ctrl, 8)
        to_plant = connections(ctrl, plant, 8)
        getters = {"Real": "getReal", "Integer": "getInteger", "Boolean": "getBoolean"}
        setters = {"Real": "setReal", "Integer": "setInteger", "Boolean": "setBoolean"}

        def exchange():
            values = []
            for src, dst, conn in ((plant, ctrl, to_ctrl), (ctrl, plant, to_plant)):
                for ty, (s, d) in conn.items():
                    values.append((dst, ty, d, getattr(src.slave, getters[ty])(s)))
            for dst, ty, d, v in values:
                getattr(dst.slave, setters[ty])(d, v)

        complete_vr = plant.vr("mission.complete")
        k = 0
        while True:
            exchange()
            if k == periods * per_period or plant.slave.getBoolean([complete_vr])[0]:
                break
            t = k * h
            ctrl.slave.doStep(t, h)
            plant.slave.doStep(t, h)
            k += 1
        ctrl.slave.terminate()
        plant.slave.terminate()
        s = read_summary(plant, ctrl, n, n_obs)
        for f in (plant, ctrl):
            f.slave.freeInstance()
    finally:
        shutil.rmtree(unzip_root, ignore_errors=True)
    info = {"master": "fmpy-jacobi", "step": h, "communication_steps": k, "time": k * h,
            "delay_compensation": bool(compensate)}
    if out is not None:
        out = pathlib.Path(out)
        out.mkdir(parents=True, exist_ok=True)
        cosim_common.write_summary(out / "summary.json", s)
        cosim_common.write_summary(out / "run.json", info)
    return s, info


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--plant", default=str(DEFAULT_PLANT))
    ap.add_argument("--controller", default=str(DEFAULT_CONTROLLER))
    ap.add_argument("--step", type=float, default=None, help="communication step in s (default: the control period)")
    ap.add_argument("--duration", type=float, default=None)
    ap.add_argument("--delay-compensation", action="store_true",
                    help="set the controller's delay_compensation (plan for the step's delay)")
    ap.add_argument("--out", required=True)
    a = ap.parse_args(argv)
    s, info = run(a.plant, a.controller, a.step, a.duration, a.out, a.delay_compensation)
    print(json.dumps(s, indent=2))
    print(f"fmpy (Jacobi): step {info['step']} s, {info['communication_steps']} steps to t = {info['time']:.2f} s",
          file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
