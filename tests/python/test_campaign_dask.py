"""The Dask campaign (examples/campaign_dask.py) on a LocalCluster of two
worker processes gives the in-process campaign's rows, row for row, for the
same seed: every column but tc_max (a timing measurement), and the same
failure files byte for byte."""

import csv
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
BINARY = ROOT / "target" / "release" / "auv-formation"
SEED, SCENARIOS, DURATION = 7, 4, 15


@pytest.fixture(scope="module")
def binary():
    subprocess.run(["cargo", "build", "--quiet", "--release", "--bin", "auv-formation"], cwd=ROOT, check=True)
    return str(BINARY)


def rows(path):
    with open(path, newline="") as f:
        r = csv.reader(f)
        header = next(r)
        return header, list(r)


def test_dask_campaign_matches_in_process(binary, tmp_path):
    local = tmp_path / "in-process"
    dask = tmp_path / "dask"
    common = ["--seed", str(SEED), "--scenarios", str(SCENARIOS), "--duration", str(DURATION)]
    subprocess.run([binary, "campaign", *common, "--threads", "2", "--quiet", "--out", str(local)], check=True)
    done = subprocess.run(
        [sys.executable, str(ROOT / "examples" / "campaign_dask.py"), *common, "--workers", "2",
         "--binary", binary, "--out", str(dask)],
        capture_output=True, text=True, timeout=600,
    )
    assert done.returncode == 0, done.stderr
    assert "on 2 workers" in done.stdout
    h1, r1 = rows(local / "campaign.csv")
    h2, r2 = rows(dask / "campaign.csv")
    assert h1 == h2 == ["id", "seed", "vehicles", "obstacles", "danger_entries", "collisions",
                        "goal_reached", "iae", "tc_max"]
    assert len(r1) == len(r2) == SCENARIOS
    assert [r[0] for r in r2] == [str(i) for i in range(SCENARIOS)]
    tc = h1.index("tc_max")
    for a, b in zip(r1, r2):
        assert a[:tc] == b[:tc], (a, b)
        assert float(a[tc]) > 0 and float(b[tc]) > 0
    f1 = {p.name: p.read_text() for p in (local / "failures").glob("*.toml")}
    f2 = {p.name: p.read_text() for p in (dask / "failures").glob("*.toml")}
    assert f1 == f2
    failing = {f"{r[0]}.toml" for r in r1 if r[4] != "0" or r[5] != "0" or r[6] != "true"}
    assert set(f1) == failing
