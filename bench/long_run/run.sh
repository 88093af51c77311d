#!/usr/bin/env bash
# Long-run robustness check (not a test; minutes): a phi = 0.5 sheared suspension run
# for 10^5 steps with restarts every 10^4 steps, killed once after a restart was
# written and resumed from that restart. Writes summary.txt beside the logs.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
top=$(cd "$here/../.." && pwd)
out=${DPDROT_OUT:-$top/build/bench/long_run}
kill_after=${KILL_AFTER:-50000}
rm -rf "$out"; mkdir -p "$out"; cd "$out"
lmp="$top/build/lmp"
"$lmp" -in "$here/in.long" -var potentials "$top/potentials" -var examples "$top/examples" -log start.log -screen none &
pid=$!
# kill it once the restart at kill_after exists (and a little more has run)
while [ ! -f "long.restart.$kill_after" ]; do sleep 2; kill -0 $pid 2>/dev/null || break; done
sleep 5
kill -9 $pid 2>/dev/null || true
wait $pid 2>/dev/null || true
last=$(ls long.restart.* | sort -t. -k3 -n | tail -1)
echo "killed after $last; resuming" > summary.txt
"$lmp" -in "$here/in.long" -var stage resume -var restart "$last" \
  -var potentials "$top/potentials" -var examples "$top/examples" -log resume.log -screen none
/usr/bin/python3 "$here/summarize.py" start.log resume.log | tee -a summary.txt
