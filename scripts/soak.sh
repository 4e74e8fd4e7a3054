#!/usr/bin/env bash
# The long soak of the two FMUs (not part of scripts/test.sh): 1,000,000
# controller periods with fmu_state.history = false and flat memory, then
# 10,000 instantiate/initialize/terminate/free cycles of each FMU, through
# their FMI 2.0 functions (tests/fmu_soak.rs, release build). Prints VmRSS at
# start, after warm-up and at the end, periods/s and wall times; fails if the
# resident set grows past the tests' bounds. Takes a few minutes.
set -euo pipefail
cd "$(dirname "$0")/.."
exec nice -n 10 cargo test --release --test fmu_soak -- --ignored --nocapture --test-threads 1 "$@"
