#!/usr/bin/env bash
# The paper's scenario, full length, under every master the FMUs are shipped
# for: fmpy (Gauss-Seidel, = simulate), fmpy stepped Jacobi-style, libcosim
# (OspSystemStructure.xml), ecos (the SSP) at the step of the system files
# (0.5 s) and at 0.05 s, and fmpy's SSP reader; the system files set the
# controller's delay_compensation, and the fmpy Jacobi runs set it too, except
# one at 0.5 s that shows the uncompensated delay. Writes out/integration/<run>/
# and prints the table of docs/integration.md. Expects the venv
# (tests/python/setup_venv.sh) and a release build; packages the FMUs and
# writes the system files first.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release
./target/release/auv-formation fmu package --out target/fmu > /dev/null
./target/release/auv-formation fmu systems --out target/fmu
bash tests/python/setup_venv.sh
py=.venv/bin/python
o=out/integration
mkdir -p "$o"
$py examples/cosim_fmpy.py --out "$o/fmpy" --no-plots > /dev/null
$py examples/cosim_fmpy_jacobi.py --out "$o/fmpy-jacobi-0.5-uncompensated" > /dev/null
$py examples/cosim_fmpy_jacobi.py --delay-compensation --out "$o/fmpy-jacobi-0.5" > /dev/null
$py examples/cosim_fmpy_jacobi.py --delay-compensation --step 0.05 --out "$o/fmpy-jacobi-0.05" > /dev/null
$py examples/cosim_libcosim.py --out "$o/libcosim-0.5" > /dev/null
$py examples/cosim_libcosim.py --step 0.05 --out "$o/libcosim-0.05" > /dev/null
$py examples/cosim_ecos.py --out "$o/ecos-0.5" > /dev/null
$py examples/cosim_ecos.py --step 0.05 --out "$o/ecos-0.05" > /dev/null
$py examples/cosim_fmpy_ssp.py --out "$o/fmpy-ssp-0.5" > /dev/null
$py examples/compare_masters.py "$o/fmpy" "$o/fmpy-jacobi-0.5-uncompensated" "$o/fmpy-jacobi-0.5" "$o/libcosim-0.5" "$o/ecos-0.5" \
    "$o/fmpy-jacobi-0.05" "$o/libcosim-0.05" "$o/ecos-0.05" "$o/fmpy-ssp-0.5"
for r in "$o"/*/run.json; do echo "$r: $(cat "$r" | tr -d '\n ')"; done
