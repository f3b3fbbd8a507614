#!/usr/bin/env bash
# Builds and runs the roofline probe (roofline.cpp); prints CSV: threads, triad GB/s, scalar and
# SIMD single-precision FMA Gflop/s. Run it on a quiet machine: it measures the whole machine.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
out=${TMPDIR:-/tmp}/tfsph_roofline
c++ -O2 -march=native -fopenmp "$here/roofline.cpp" -o "$out"
OMP_WAIT_POLICY=passive "$out"
