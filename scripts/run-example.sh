#!/usr/bin/env bash
# Run one example deck and its analysis:
#   bash scripts/run-example.sh <example dir> [quick|full] [nprocs] [LAMMPS arguments...]
# The deck (the example's only in.* file) gets -var mode and -var potentials, then any
# further arguments (e.g. -var seed 4711 for another realization); it runs
# in $DPDROT_OUT (default build/examples/<name>-<mode>), then analyze.py runs there.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
ex=$(cd "$1" && pwd)
mode=${2:-quick}
np=${3:-1}
build=${DPDROT_BUILD:-$top/build}
out=${DPDROT_OUT:-$build/examples/$(basename "$ex")-$mode}
deck=$(ls "$ex"/in.*)
mkdir -p "$out"
cd "$out"
launch=()
if [ "$np" -gt 1 ]; then launch=(mpirun --allow-run-as-root --oversubscribe -np "$np"); fi
${launch[@]+"${launch[@]}"} "$build/lmp" -in "$deck" -var mode "$mode" \
  -var potentials "$top/potentials" -var examples "$top/examples" -log log.lammps -screen none \
  "${@:4}" || { echo "LAMMPS failed; see $out/log.lammps" >&2; grep -m1 ERROR log.lammps >&2 || true; exit 1; }
/usr/bin/python3 "$ex/analyze.py" "$out" "$mode"
