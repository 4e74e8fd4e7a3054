#!/usr/bin/env bash
# Builds and packages the two FMUs, creates the venv if needed, runs the pytest
# suite of tests/python against target/fmu/*.fmu (the probe FMU of the FMI
# layer's tests is packaged by conftest.py into target/fmi2-probe/). Extra
# arguments go to pytest.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
cd "$root"
bash tests/python/setup_venv.sh
cargo run --quiet -- fmu package --out target/fmu
exec .venv/bin/python -m pytest tests/python "$@"
