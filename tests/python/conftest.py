"""Fixtures of the FMU tests: the packaged probe FMU and its unzipped copy.

The probe is a test fixture of the FMI layer, not a deliverable: it is
packaged here, once per session, with `cargo run -- fmu package --model
Fmi2Probe` into `target/fmi2-probe/Fmi2Probe.fmu` (cargo rebuilds it only
when its sources changed). FMI2_PROBE_FMU names another file to test instead.
"""

import os
import pathlib
import subprocess

import pytest
from fmpy import extract, read_model_description

ROOT = pathlib.Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def probe_fmu() -> str:
    if "FMI2_PROBE_FMU" in os.environ:
        return os.environ["FMI2_PROBE_FMU"]
    path = ROOT / "target" / "fmi2-probe" / "Fmi2Probe.fmu"
    subprocess.run(
        ["cargo", "run", "--quiet", "--", "fmu", "package", "--model", "Fmi2Probe", "--out", str(path.parent)],
        cwd=ROOT,
        check=True,
    )
    return str(path)


@pytest.fixture(scope="session")
def probe_dir(probe_fmu, tmp_path_factory) -> str:
    # A directory name with a space exercises the percent-decoding of the URI.
    return extract(probe_fmu, unzipdir=str(tmp_path_factory.mktemp("unzipped fmu")))


@pytest.fixture(scope="session")
def probe_md(probe_fmu):
    return read_model_description(probe_fmu)
