#!/usr/bin/env python3
"""The generated SSP 1.0 archive (target/fmu/AuvFormation.ssp) run by fmpy's
own SSP reader (fmpy.ssp.simulation.simulate_ssp).

That reader applies only the parameter set it is given, not the SSP's own
bindings, so this script passes the SSP's parameter set (its non-String
parameters; the reader sets no String, and those are at their start values;
with
controller.delay_compensation = true: the reader steps Jacobi-style, each
command reaching the plant one step late). It passes nothing during
initialization (every input reads 0 at the
first step, so the controller's first sample sees every vehicle at the
origin), and runs to a stop time: mission.complete does not stop it. The
summary is read from the connectors of the last step (the controller's
final sample at fmi2Terminate is not seen). Default stop time 600 s with the
controller's duration raised to match, so that the paper's formation
arrives (docs/integration.md).

    python examples/cosim_fmpy_ssp.py --out out/fmpy-ssp [--ssp FILE] [--stop SECONDS] [--step SECONDS]
"""

import argparse
import json
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import cosim_common  # noqa: E402

from fmpy.ssp.simulation import simulate_ssp  # noqa: E402
from fmpy.ssp.ssd import Parameter, ParameterSet, read_ssd  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
DEFAULT_SSP = ROOT / "target" / "fmu" / "AuvFormation.ssp"


def run(ssp=DEFAULT_SSP, stop=600.0, step=0.5, out=None):
    """Runs the SSP; returns (summary, info)."""
    ps = ParameterSet(name="run")
    for c in read_ssd(str(ssp)).system.elements:
        for b in c.parameterBindings:
            for v in b.parameterValues:
                for p in v.parameters:
                    # the reader sets no String (those are at their start values)
                    if p.type != "String" and (c.name, p.name) != ("controller", "duration"):
                        ps.parameters.append(Parameter(name=f"{c.name}.{p.name}", type=p.type, value=p.value))
    ps.parameters.append(Parameter(name="controller.duration", type="Real", value=float(stop)))
    r = simulate_ssp(str(ssp), stop_time=float(stop), step_size=float(step), parameter_set=ps)
    last = r[-1]
    n = int(last["plant.vehicles.count"])
    n_obs = int(last["plant.obstacles.count"])
    s = cosim_common.summary(lambda c, _t, name: last[f"{c}.{name}"].item(), n, n_obs)
    complete = [float(t) for t, c in zip(r["time"], r["plant.mission.complete"]) if c]
    info = {"master": "fmpy-ssp", "step": float(step), "communication_steps": len(r), "time": float(stop),
            "mission_complete_at": complete[0] + float(step) if complete else None}
    if out is not None:
        out = pathlib.Path(out)
        out.mkdir(parents=True, exist_ok=True)
        cosim_common.write_summary(out / "summary.json", s)
        cosim_common.write_summary(out / "run.json", info)
    return s, info


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--ssp", default=str(DEFAULT_SSP))
    ap.add_argument("--stop", type=float, default=600.0)
    ap.add_argument("--step", type=float, default=0.5)
    ap.add_argument("--out", required=True)
    a = ap.parse_args(argv)
    s, info = run(a.ssp, a.stop, a.step, a.out)
    print(json.dumps(s, indent=2))
    print(f"fmpy SSP reader: step {info['step']} s to t = {info['time']} s; mission.complete from "
          f"t = {info['mission_complete_at']} s; outputs in {a.out}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
