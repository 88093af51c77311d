#!/usr/bin/env bash
# Run every test: sets up (fast when LAMMPS is cached), builds, then ctest runs the
# C++ unit tests (GoogleTest) and the Python tests (pytest under /usr/bin/python3).
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$top/scripts/setup.sh"
cd "$top/build"
ctest --output-on-failure "$@"
