#!/usr/bin/env bash
# Quick start, command 1: install what is missing, build (Release), run the built-in default
# case (the paper's Fig. 3 case) into runs/couette and print its summary.
set -euo pipefail
cd "$(dirname "$0")"
./scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
./build/sphlab run -o runs/couette --overwrite
if [ -d build/python/sphlab ]; then
  echo
  echo "Python module: export PYTHONPATH=$PWD/build/python   (docs/python.md)"
fi
