#!/usr/bin/env bash
# Run the demo deck and its analysis: bash examples/demo/run.sh [quick|full] [nprocs]
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
top=$(cd "$here/../.." && pwd)
mode=${1:-quick}
np=${2:-1}
build=${DPDROT_BUILD:-$top/build}
out=${DPDROT_OUT:-$build/examples/demo-$mode}
mkdir -p "$out"
cd "$out"
launch=()
if [ "$np" -gt 1 ]; then launch=(mpirun --allow-run-as-root --oversubscribe -np "$np"); fi
${launch[@]+"${launch[@]}"} "$build/lmp" -in "$here/in.demo" -var mode "$mode" \
  -var potentials "$top/potentials" -log log.lammps -screen none
/usr/bin/python3 "$here/analyze.py" "$out"
