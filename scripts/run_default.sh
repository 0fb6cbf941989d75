#!/usr/bin/env bash
# Installs what is missing, builds seaload (Release) and runs the default study (SWATH-B),
# then prints where the report is.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j"$(nproc)" --target seaload
./build/seaload run studies/swath_b.toml
# SWATH-B as a flexible body: its CalculiX frame's modes, principal coordinates and stresses.
./build/seaload run studies/swath_b_hydroelastic.toml
