#!/usr/bin/env bash
# Set up everything, then run the demo: a small colloidal suspension at equilibrium,
# its results printed and plotted (build/examples/demo-quick/demo.png).
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$top/scripts/setup.sh"
bash "$top/examples/demo/run.sh" "${1:-quick}" "${2:-$(nproc)}"
