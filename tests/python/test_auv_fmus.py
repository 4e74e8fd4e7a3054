"""The AuvFormationPlant and AuvFormationController FMUs under fmpy:
validation, each alone under simulate_fmu, the co-simulation against
`auv-formation simulate` (same scenario and seed), FMU state, reset, two
instances, bad use.

The co-simulation check uses the paper's scenario shortened to
COSIM_DURATION seconds (a scenario file written here: same vehicles,
obstacles, current and seed), so the suite stays quick; the main job
(`scripts/main.sh`) compares the full 400 s run.
"""

import json
import math
import os
import pathlib
import subprocess
import sys

import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

from test_fmi2_probe import Recorder

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "examples"))
import cosim_fmpy  # noqa: E402

FMU_DIR = pathlib.Path(os.environ.get("AUV_FMU_DIR", ROOT / "target" / "fmu"))
PLANT = FMU_DIR / "AuvFormationPlant.fmu"
CONTROLLER = FMU_DIR / "AuvFormationController.fmu"
COSIM_DURATION = float(os.environ.get("AUV_COSIM_DURATION", "60"))
# Measured wall times differ between runs; every other key must be identical.
TIMING_KEYS = {"tc_mean", "tc_max", "tc_mean_per_vehicle", "tc_max_per_vehicle",
               "tc_wall_mean", "tc_wall_max"}


def ensure_packaged():
    if not (PLANT.is_file() and CONTROLLER.is_file()):
        subprocess.run(["cargo", "run", "--quiet", "--", "fmu", "package", "--out", str(FMU_DIR)], cwd=ROOT, check=True)


@pytest.fixture(scope="session")
def fmus():
    ensure_packaged()
    return {"plant": str(PLANT), "controller": str(CONTROLLER)}


@pytest.fixture(scope="session")
def unzipped(fmus, tmp_path_factory):
    root = tmp_path_factory.mktemp("auv fmus")
    return {k: (read_model_description(p), extract(p, unzipdir=str(root / k))) for k, p in fmus.items()}


def slave(md, d, name="x", recorder=None, guid=None):
    f = FMU2Slave(guid=guid or md.guid, unzipDirectory=d, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName=name)
    f.instantiate(callbacks=recorder.callbacks if recorder else None)
    return f


def vrs(md):
    return {v.name: v.valueReference for v in md.modelVariables}


def init(f, md, ints=None, strings=None):
    v = vrs(md)
    f.setupExperiment(startTime=0.0)
    for k, x in (ints or {}).items():
        f.setInteger([v[k]], [x])
    for k, x in (strings or {}).items():
        f.setString([v[k]], [x])
    f.enterInitializationMode()
    f.exitInitializationMode()


def plant_outputs(f, md):
    v = vrs(md)
    names = [n for n in v if n.startswith("auv[") and ("position" in n or "velocity" in n or "attitude" in n)]
    names += [n for n in v if n.startswith("obstacle[")] + ["metrics.min_danger_margin", "current.speed"]
    return f.getReal([v[n] for n in names])


@pytest.mark.parametrize("which", ["plant", "controller"])
def test_validate_finds_no_problems(fmus, which):
    assert validate_fmu(fmus[which]) == []


def test_model_structure_declares_no_direct_feedthrough(unzipped):
    for md, _ in unzipped.values():
        assert md.outputs and all(u.dependencies == [] for u in md.outputs)
        assert all(v.start is not None for v in md.modelVariables if v.causality == "input")
        assert all(v.unit or v.declaredType for v in md.modelVariables if v.type == "Real")


def test_simulate_fmu_runs_the_plant_alone(fmus):
    r = simulate_fmu(fmus["plant"], stop_time=5.0, output_interval=0.5, output=["auv[1].position.x", "auv[1].velocity.u"])
    assert len(r) == 11
    assert r["auv[1].position.x"][-1] > r["auv[1].position.x"][0]


def test_simulate_fmu_runs_the_controller_alone(fmus):
    r = simulate_fmu(fmus["controller"], stop_time=2.0, output_interval=0.5,
                     output=["auv[1].command.surge_accel", "auv[1].window"])
    assert len(r) == 5
    assert all(math.isfinite(x) for x in r["auv[1].command.surge_accel"])


def short_scenario(tmp_path):
    text = (ROOT / "scenarios" / "paper.toml").read_text()
    assert "duration = 400.0" in text
    path = tmp_path / "paper_short.toml"
    path.write_text(text.replace("duration = 400.0", f"duration = {COSIM_DURATION}"))
    return path


def simulate_cli(scenario, out):
    # through cargo, so the binary is never older than the sources of the FMUs
    cmd = ["cargo", "run", "--release", "--quiet", "--"]
    subprocess.run(cmd + ["simulate", "--scenario", str(scenario), "--out", str(out), "--quiet", "--no-plots"],
                   cwd=ROOT, check=True, stdout=subprocess.DEVNULL)
    return json.loads((out / "summary.json").read_text())


def compare_summaries(a, b):
    """Keys equal; values bit for bit except the measured compute times."""
    assert list(a) == list(b)
    diff = {k: (a[k], b[k]) for k in a if k not in TIMING_KEYS and a[k] != b[k]}
    assert not diff, diff


def test_cosimulation_reproduces_simulate(fmus, tmp_path):
    scenario = short_scenario(tmp_path)
    ref = simulate_cli(scenario, tmp_path / "simulate")
    cos, _ = cosim_fmpy.run(fmus["plant"], fmus["controller"], tmp_path / "cosim", scenario=scenario, plots=False)
    on_disk = json.loads((tmp_path / "cosim" / "summary.json").read_text())
    assert on_disk == cos
    compare_summaries(ref, cos)
    assert cos["danger_entries"] == 0
    # the trajectories agree too: every column but the measured tc
    import csv
    ra = list(csv.reader(open(tmp_path / "simulate" / "trajectory.csv")))
    rb = list(csv.reader(open(tmp_path / "cosim" / "trajectory.csv")))
    assert ra[0] == rb[0] and len(ra) == len(rb)
    tc = ra[0].index("tc")
    for x, y in zip(ra[1:], rb[1:]):
        for j, (p, q) in enumerate(zip(x, y)):
            if j in (1, 2, tc):
                continue
            assert float(p) == float(q) or (math.isnan(float(p)) and math.isnan(float(q))), (ra[0][j], x, y)


def test_cosimulation_with_another_seed_differs_and_stays_safe(fmus, tmp_path):
    scenario = short_scenario(tmp_path)
    a, _ = cosim_fmpy.run(fmus["plant"], fmus["controller"], None, scenario=scenario, seed=7, duration=20.0)
    b, _ = cosim_fmpy.run(fmus["plant"], fmus["controller"], None, scenario=scenario, seed=1, duration=20.0)
    assert a["steps"] == b["steps"] == 41
    assert a["danger_entries"] == 0 and a["iae"] != b["iae"]


def run_plant(f, md, t0, steps, h=0.5):
    v = vrs(md)
    out = []
    for k in range(steps):
        f.setReal([v["auv[1].command.surge_accel"], v["auv[2].command.yaw_accel"]], [0.05, 0.01])
        f.doStep(t0 + k * h, h)
        out.append(plant_outputs(f, md))
    return out


def test_plant_state_save_restore_serialize(unzipped):
    md, d = unzipped["plant"]
    f = slave(md, d)
    init(f, md)
    run_plant(f, md, 0.0, 4)
    s = f.getFMUstate()
    blob = f.serializeFMUstate(s)
    a = run_plant(f, md, 2.0, 6)
    f.setFMUstate(s)
    b = run_plant(f, md, 2.0, 6)
    f.setFMUstate(f.deSerializeFMUstate(blob))
    c = run_plant(f, md, 2.0, 6)
    assert a == b == c
    f.freeFMUstate(s)
    f.terminate()
    f.freeInstance()


def controller_drive(f, md, t0, steps):
    v = vrs(md)
    out = []
    for k in range(steps):
        t = t0 + k * 0.5
        # a leader moving along x, followers at their slots, one sonar contact
        for i, (x, y) in enumerate([(0, 0), (-20, 20), (-10, 10), (-10, -10), (-20, -20)]):
            f.setReal([v[f"auv[{i + 1}].position.x"], v[f"auv[{i + 1}].position.y"],
                       v[f"auv[{i + 1}].position.z"], v[f"auv[{i + 1}].velocity.u"]],
                      [x + 1.2 * t, float(y), -100.0, 1.2])
        f.setInteger([v["auv[1].sonar.count"]], [1])
        f.setReal([v["auv[1].sonar[1].x"], v["auv[1].sonar[1].y"], v["auv[1].sonar[1].z"],
                   v["auv[1].sonar[1].radius"]], [80.0, 0.0, -100.0, 15.0])
        f.doStep(t, 0.5)
        names = [n for n in v if ".command." in n or ".desired." in n or n.endswith(".cost")]
        out.append(f.getReal([v[n] for n in names]) + f.getInteger([v[f"auv[{i}].window"] for i in range(1, 6)]))
    return out


def test_controller_state_save_restore_serialize(unzipped):
    md, d = unzipped["controller"]
    f = slave(md, d)
    init(f, md)
    controller_drive(f, md, 0.0, 4)
    s = f.getFMUstate()
    blob = f.serializeFMUstate(s)
    a = controller_drive(f, md, 2.0, 4)
    f.setFMUstate(s)
    b = controller_drive(f, md, 2.0, 4)
    g = slave(md, d, name="other")
    g.setFMUstate(g.deSerializeFMUstate(blob))
    c = controller_drive(g, md, 2.0, 4)
    assert a == b == c
    for x in (f, g):
        x.freeInstance()


def test_reset_then_rerun_is_identical(unzipped):
    md, d = unzipped["plant"]
    f = slave(md, d)
    init(f, md)
    a = run_plant(f, md, 0.0, 5)
    f.reset()
    init(f, md)
    b = run_plant(f, md, 0.0, 5)
    assert a == b
    cm, cd = unzipped["controller"]
    g = slave(cm, cd)
    init(g, cm)
    a = controller_drive(g, cm, 0.0, 3)
    g.reset()
    init(g, cm)
    b = controller_drive(g, cm, 0.0, 3)
    assert a == b
    f.freeInstance()
    g.freeInstance()


def test_two_plant_instances_are_independent(unzipped):
    md, d = unzipped["plant"]
    a, b, c = slave(md, d, "a"), slave(md, d, "b"), slave(md, d, "c")
    init(a, md, ints={"seed": 3})
    init(b, md, ints={"seed": 4})
    init(c, md, ints={"seed": 3})
    ra, rb, rc = [], [], []
    for k in range(6):
        for f, r in ((a, ra), (b, rb), (c, rc)):
            f.doStep(k * 0.5, 0.5)
            r.append(plant_outputs(f, md))
    assert ra == rc and ra != rb
    for f in (a, b, c):
        f.freeInstance()


def test_bad_guid_gives_null_and_a_logged_reason(unzipped):
    for md, d in unzipped.values():
        rec = Recorder()
        with pytest.raises(Exception, match="Failed to instantiate"):
            slave(md, d, name="bad", recorder=rec, guid="{not-the-guid}")
        assert any("GUID" in m[3] for m in rec.errors()), rec.messages


@pytest.mark.parametrize("which, case, needle", [
    ("plant", "step_before_init", "not allowed in state Instantiated"),
    ("plant", "negative_step", "must be > 0"),
    ("plant", "nan_input", "is not finite"),
    ("plant", "seed_out_of_range", "outside"),
    ("plant", "missing_scenario", "no-such-file.toml"),
    ("controller", "step_before_init", "not allowed in state Instantiated"),
    ("controller", "negative_step", "must be > 0"),
    ("controller", "nan_input", "is not finite"),
    ("controller", "bad_window", "parameter `window`"),
    ("controller", "bad_optimizer", "parameter `optimizer`"),
    ("controller", "weight_out_of_range", "outside"),
    ("controller", "step_longer_than_period", "longer than the control period"),
])
def test_bad_use_is_an_error_with_a_message(unzipped, which, case, needle):
    md, d = unzipped[which]
    v = vrs(md)
    rec = Recorder()
    f = slave(md, d, recorder=rec)
    with pytest.raises(FMICallException) as e:
        if case == "step_before_init":
            f.doStep(0.0, 0.5)
        elif case == "seed_out_of_range":
            f.setInteger([v["seed"]], [-5])
        elif case == "weight_out_of_range":
            f.setReal([v["weights.g1"]], [-3.0])
        elif case == "missing_scenario":
            init(f, md, strings={"scenario": "no-such-file.toml"})
        elif case == "bad_window":
            init(f, md, strings={"window": "99"})
        elif case == "bad_optimizer":
            init(f, md, strings={"optimizer": "simplex"})
        else:
            init(f, md)
            if case == "negative_step":
                f.doStep(0.0, -0.5)
            elif case == "step_longer_than_period":
                f.doStep(0.0, 2.0)
            else:
                name = "auv[1].command.surge_accel" if which == "plant" else "auv[1].position.x"
                f.setReal([v[name]], [float("nan")])
    assert e.value.status == 3
    assert any(needle in m[3] for m in rec.errors()), rec.messages
    f.reset()
    init(f, md)
    f.doStep(0.0, 0.5)
    f.freeInstance()
