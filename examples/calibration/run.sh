#!/usr/bin/env bash
# bash examples/calibration/run.sh [quick|full] [nprocs]
# Colloid calibration and single-colloid hydrodynamics; writes calibration.png/.csv into
# build/examples/calibration-<mode> (or $DPDROT_OUT).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
top=$(cd "$here/../.." && pwd)
mode=${1:-quick}
np=${2:-2}
out=${DPDROT_OUT:-$top/build/examples/calibration-$mode}
source "$top/build/env.sh"
exec /usr/bin/python3 "$here/calibrate.py" "$mode" "$np" "$out"
