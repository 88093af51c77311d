#!/bin/bash
# Do this machine's two cores give twice the throughput of one? Runs a compute-bound
# loop (independent sqrt/divide chains) and a memory stream (one load per cache line over
# 256 MB) alone and as two concurrent copies, and prints each copy's slowdown. A slowdown
# near 1 means independent cores; shared execution units (SMT siblings) or a shared,
# saturated memory system show up as slowdowns well above 1.
#   bash bench/two_core_probe.sh [rounds]
set -euo pipefail
rounds=${1:-3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/probe.cpp" <<'CPP'
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>
int main(int argc, char **argv)
{
  const int mbytes = std::atoi(argv[1]);    // 0: compute-bound loop
  const long reps = std::atol(argv[2]);
  const auto t0 = std::chrono::steady_clock::now();
  double acc = 0.0;
  if (mbytes == 0) {
    double a[8] = {1, 2, 3, 4, 5, 6, 7, 8};
    for (long k = 0; k < reps; ++k)
      for (double &x : a) x = std::sqrt(x * 1.0000001 + 0.5) + 1.0 / (x + 3.0);
    for (double x : a) acc += x;
  } else {
    std::vector<double> v(static_cast<size_t>(mbytes) << 17, 1.0);
    for (long k = 0; k < reps; ++k) {
      for (size_t i = 0; i < v.size(); i += 8) acc += v[i];
      v[k % v.size()] += 1.0;
    }
  }
  const std::chrono::duration<double> t = std::chrono::steady_clock::now() - t0;
  std::printf("%.3f %g\n", t.count(), acc);
}
CPP
g++ -O2 -o "$work/probe" "$work/probe.cpp"
for test in "compute 0 40000000" "memory 256 30"; do
  set -- $test
  for r in $(seq "$rounds"); do
    alone=$("$work/probe" "$2" "$3" | cut -d' ' -f1)
    "$work/probe" "$2" "$3" > "$work/a" & "$work/probe" "$2" "$3" > "$work/b"; wait
    a=$(cut -d' ' -f1 "$work/a"); b=$(cut -d' ' -f1 "$work/b")
    awk -v n="$1" -v s="$alone" -v a="$a" -v b="$b" \
      'BEGIN {printf "%-8s alone %.2f s, two copies %.2f s and %.2f s: slowdown %.2f, %.2f\n", n, s, a, b, a/s, b/s}'
  done
done
