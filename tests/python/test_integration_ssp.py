"""The generated system files: AuvFormation.ssp (SSP 1.0) read by fmpy's SSP
reader with schema validation and simulated by it; OspSystemStructure.xml and
the OSP-IS sidecars consistent with the FMUs' model descriptions.

fmpy's SSP reader steps Jacobi-style and passes nothing during
initialization (every input reads 0 at the first step), and runs to a stop
time (it has no stop condition): a 60 s run is checked here;
scripts/integration.sh runs it to the goal.
"""

import math
import xml.etree.ElementTree as ET
import zipfile

import pytest
from fmpy import read_model_description
from fmpy.ssp.simulation import simulate_ssp
from fmpy.ssp.ssd import read_ssd

import integration_support as sup

OSP_NS = {"o": "http://opensimulationplatform.com/MSMI/OSPSystemStructure"}
MD_NS = {"m": "https://open-simulation-platform.com/OspModelDescription/1.0.0"}


@pytest.fixture(scope="module")
def mds():
    sup.ensure_systems()
    return {"plant": read_model_description(str(sup.PLANT)), "controller": read_model_description(str(sup.CONTROLLER))}


def variables(md):
    return {v.name: v for v in md.modelVariables}


def test_ssp_validates_and_names_every_connection(mds):
    ssd = read_ssd(str(sup.SSP), validate=True)
    assert ssd.version == "1.0"
    comps = {c.name: c for c in ssd.system.elements}
    assert set(comps) == {"plant", "controller"}
    with zipfile.ZipFile(sup.SSP) as z:
        names = set(z.namelist())
    for c in comps.values():
        assert c.source in names
    pv, cv = variables(mds["plant"]), variables(mds["controller"])
    # every input of each FMU is fed, component to component, by the output of the same name
    conns = {(k.startElement, k.startConnector, k.endElement, k.endConnector) for k in ssd.system.connections}
    expected = {("plant", n, "controller", n) for n, v in cv.items() if v.causality == "input"}
    expected |= {("controller", n, "plant", n) for n, v in pv.items() if v.causality == "input"}
    assert conns == expected
    for (a, an, b, bn) in conns:
        src = (pv if a == "plant" else cv)[an]
        dst = (pv if b == "plant" else cv)[bn]
        assert (src.causality, dst.causality, src.type) == ("output", "input", dst.type)
    # the paper's parameter set: every parameter, at its start value except
    # the controller's delay compensation (these masters step Jacobi-style)
    for name, md in mds.items():
        params = {p.name: p for b in comps[name].parameterBindings for s in b.parameterValues for p in s.parameters}
        starts = {n: v.start for n, v in variables(md).items() if v.causality == "parameter"}
        assert set(params) == set(starts)
        assert params["scenario"].value == "paper.toml"
        for n, p in params.items():
            if (name, n) == ("controller", "delay_compensation"):
                assert str(p.value).lower() == "true" and str(starts[n]).lower() == "false"
            elif p.type in ("Real", "Integer", "Boolean", "String"):
                assert str(p.value).lower() == str(starts[n]).lower(), (name, n, p.value, starts[n])


def test_ssp_runs_in_fmpys_ssp_reader():
    sup.ensure_systems()
    r = simulate_ssp(str(sup.SSP), stop_time=60.0, step_size=0.5)
    assert len(r) == 120
    last = r[-1]
    assert last["controller.metrics.steps"] == 120
    assert last["controller.metrics.failed_solves"] == 0
    assert last["plant.metrics.danger_entries"] == 0
    assert math.isfinite(last["controller.metrics.iae"])
    # the formation moves off towards the goal (the leader's path grows)
    x0, x1 = r[0]["plant.auv[1].position.x"], last["plant.auv[1].position.x"]
    assert abs(x1 - x0) > 5.0
    assert last["controller.auv[1].position.x"] == pytest.approx(last["plant.auv[1].position.x"], abs=5.0)


def test_osp_system_structure_matches_the_model_descriptions(mds):
    root = ET.parse(sup.OSP).getroot()
    sims = {s.get("name"): s for s in root.find("o:Simulators", OSP_NS)}
    assert {n: s.get("source") for n, s in sims.items()} == {"plant": "AuvFormationPlant.fmu",
                                                              "controller": "AuvFormationController.fmu"}
    assert float(root.find("o:BaseStepSize", OSP_NS).text) == 0.5
    groups = {}
    for name, fmu in (("plant", sup.PLANT), ("controller", sup.CONTROLLER)):
        side = sup.FMU_DIR / f"{fmu.stem}_OspModelDescription.xml"
        md_root = ET.parse(side).getroot()
        vs = variables(mds[name])
        units = {u.get("name") for u in md_root.find("m:UnitDefinitions", MD_NS)}
        for g in md_root.find("m:VariableGroups", MD_NS):
            refs = [v.get("ref") for v in g]
            for v in g:
                assert v.get("ref") in vs
                assert v.get("unit") == vs[v.get("ref")].unit
                assert v.get("unit") in units
            groups[(name, g.get("name"))] = (g.tag.split("}")[1], refs)
        kinds = {t for (n, _), (t, _) in groups.items() if n == name}
        assert {"LinearDisplacement", "AngularDisplacement", "LinearVelocity", "AngularVelocity"} <= kinds
    assert groups[("plant", "auv_1_thrust")] == ("Force", ["auv[1].thrust.surge", "auv[1].thrust.sway",
                                                           "auv[1].thrust.heave"])
    connected = set()
    conns = root.find("o:Connections", OSP_NS)
    for c in conns.findall("o:VariableConnection", OSP_NS):
        (a, b) = c.findall("o:Variable", OSP_NS)
        connected.add((b.get("simulator"), b.get("name")))
    for c in conns.findall("o:VariableGroupConnection", OSP_NS):
        (a, b) = c.findall("o:VariableGroup", OSP_NS)
        ta, ra = groups[(a.get("simulator"), a.get("name"))]
        tb, rb = groups[(b.get("simulator"), b.get("name"))]
        assert (ta, ra) == (tb, rb)
        connected |= {(b.get("simulator"), r) for r in rb}
    inputs = {(n, v.name) for n, md in mds.items() for v in md.modelVariables if v.causality == "input"}
    assert connected == inputs
