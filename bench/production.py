#!/usr/bin/python3
"""Production throughput: simulated time units per wall-clock second (and per core-second)
of the figure decks' step (examples/common/integrator.lmp: fix shardlow/rot + fix mvv/rot at
the set's dt_production) for the shipped set's suspensions at phi = 0.1, 0.3, 0.5 and
L = 10, 20, one build or several alternated. Every state is built once (the one builder,
examples/common/suspension.lmp, then 200 production steps) and saved as a restart; each
round runs one LAMMPS process per build (A B A B ...), which times every state from its
restart; a build's ratio to the first build is taken between the same state of adjacent
processes. Medians and quartiles over the rounds.

  /usr/bin/python3 bench/production.py [BUILD ...] [--rounds 5] [--steps 2000] [--np 1]
      [--phi 0.1 0.3 0.5] [--L 10 20] [--out DIR] [--parallel] [--threads N ...]

Writes production-<date>-<time>.csv and summary-<date>-<time>.txt (with --parallel:
production_parallel-..., summary_parallel-...) into --out. A build is a directory with
dpdrotplugin.so and env.sh (default: build/). --steps is the
length at L = 10; larger boxes run steps (10/L)^3 so that every timing is about as long.
--parallel: each round and build runs one rank alone, two ranks, and two one-rank
processes side by side (the machine's own two-core limit: two independent runs); it
reports the two-rank rate over each of those, and the sweep's ghost exchanges per step
and their cost (fix shardlow/rot's line in the log).
--threads N ...: the last build also runs as the /omp styles on N threads (-sf omp -pk omp
N: pair dpd/rot/omp, fix shardlow/rot/omp), each thread count a contender of its own in the
rounds; ratios to the first build's plain run and to the last build on the first N."""

import argparse
import re
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "python"))

from dpdrot import Build, loop_times, run_deck  # noqa: E402
from dpdrot.decks import PATHS, suspension  # noqa: E402
from dpdrot.params import value  # noqa: E402

INIT = REPO / "examples/common/suspension_init.lmp"
INTEGRATOR = REPO / "examples/common/integrator.lmp"


def state_name(phi, L):
    return f"phi{phi:g}_L{L:g}"


def build_states(build, states, out):
    """The restart of every (phi, L), built once (kept between runs of the bench)."""
    for phi, L in states:
        restart = out / f"{state_name(phi, L)}.restart"
        if restart.exists():
            continue
        text = suspension(L=L, phi=phi) + f"include {INTEGRATOR}\nrun 200\nwrite_restart {restart}\n"
        run_deck(text, out / state_name(phi, L), variables=PATHS, build=build, timeout=3600)


def timing_deck(states, out, steps):
    """One process: every state from its restart, 50 untimed steps, then the timed run."""
    lines = []
    for phi, L in states:
        lines += ["clear", f"include {INIT}",
                  f"read_restart {out / (state_name(phi, L) + '.restart')}",
                  "include ${potentials}/suspension.lmp", f"include {INTEGRATOR}",
                  "thermo 0", "run 50", f"run {run_steps(steps, L)}"]
    return "\n".join(lines) + "\n"


def run_steps(steps, L):
    return max(50, int(round(steps * (10.0 / L) ** 3)))


def exchanges(text):
    """(ghost exchanges per step, microseconds per exchange) of every run on several ranks."""
    return [(int(n), float(us)) for n, us in re.findall(
        r"Fix shardlow/rot: \d+ colours, (\d+) ghost exchanges per step;.*\(([0-9.eE+-]+) us per", text)]


def write_results(out, csv_name, summary_name, stamp, text, header, rows):
    """Print the summary; keep it and the raw rows (a CSV) under time-stamped names."""
    print(text)
    (out / f"{summary_name}{stamp}.txt").write_text(text + "\n")
    with open(out / f"{csv_name}{stamp}.csv", "w") as f:
        f.write(header + "\n")
        for row in rows:
            f.write(",".join(f"{v:g}" if isinstance(v, float) else str(v) for v in row) + "\n")


def quartiles(x):
    return f"{np.median(x):.3g} ({np.percentile(x, 25):.3g}, {np.percentile(x, 75):.3g})"


def parallel(args, builds, states, deck, out, dt):
    """One rank alone, two ranks, two one-rank processes side by side, per round and build."""
    keys = ("one", "two_ranks", "side_by_side")
    rate = {k: np.zeros((len(builds), args.rounds, len(states))) for k in keys}
    cost = np.zeros((len(builds), args.rounds, len(states), 2))
    rates = lambda text: [run_steps(args.steps, L) * dt / t
                          for (_, L), t in zip(states, loop_times(text)[1::2])]
    for r in range(args.rounds):
        for b, build in enumerate(builds):
            run = lambda name, n: run_deck(deck, out / f"{name}-{b}-{r}", nprocs=n,
                                           variables=PATHS, build=build, timeout=3600).stdout
            rate["one"][b, r] = rates(run("one", 1))
            text = run("two", 2)
            rate["two_ranks"][b, r] = rates(text)
            # builds before the exchange report print none
            cost[b, r] = exchanges(text)[1::2] or np.nan
            with ThreadPoolExecutor(2) as pool:
                pair = list(pool.map(lambda k: rates(run(f"pair{k}", 1)), (0, 1)))
            rate["side_by_side"][b, r] = np.mean(pair, axis=0)
    lines = [f"time units per wall-clock second, fix shardlow/rot + mvv/rot at dt {dt:g}, "
             f"{args.rounds} rounds: median (quartiles). one: one rank alone; two: one run on "
             "two ranks; pair: each of two one-rank runs side by side"]
    rows = []
    for s, (phi, L) in enumerate(states):
        for b, build in enumerate(builds):
            one, two, pair = (rate[k][b, :, s] for k in keys)
            n_ex, us = cost[b, :, s, 0], cost[b, :, s, 1]
            lines.append(f"  phi {phi:g} L {L:g} [{b}]: one {quartiles(one)}, two {quartiles(two)},"
                         f" pair {quartiles(pair)}; two/one {quartiles(two / one)}, two/pair "
                         f"{quartiles(two / pair)} (2 = as good as two independent runs); "
                         f"{n_ex[0]:.0f} exchanges per step, {quartiles(us)} us each")
            if b:
                lines.append(f"  phi {phi:g} L {L:g} [{b}]/[0] two ranks: "
                             f"{quartiles(two / rate['two_ranks'][0, :, s])}")
            rows += [(phi, L, b, r, one[r], two[r], pair[r], n_ex[r], us[r])
                     for r in range(args.rounds)]
    lines += [f"  [{b}] = {build.path}" for b, build in enumerate(builds)]
    text = "\n".join(lines)
    write_results(out, "production_parallel", "summary_parallel", args.stamp, text,
                  "phi,L,build,round,one_rank,two_ranks,side_by_side_each,exchanges_per_step,"
                  "us_per_exchange", rows)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("builds", nargs="*", default=[str(REPO / "build")])
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--steps", type=int, default=2000, help="timed steps at L = 10")
    ap.add_argument("--np", type=int, default=1, help="MPI ranks per run")
    ap.add_argument("--phi", type=float, nargs="+", default=[0.1, 0.3, 0.5])
    ap.add_argument("--L", type=float, nargs="+", default=[10.0, 20.0])
    ap.add_argument("--out", default=str(REPO / "build/bench/production"))
    ap.add_argument("--parallel", action="store_true",
                    help="one rank, two ranks and two one-rank runs side by side")
    ap.add_argument("--threads", type=int, nargs="*", default=[],
                    help="thread counts of the last build's /omp contenders")
    args = ap.parse_args()
    # each run keeps its own files (runs often share the folder, for its restarts)
    args.stamp = time.strftime("-%Y%m%d-%H%M%S")
    out = Path(args.out).resolve()
    out.mkdir(parents=True, exist_ok=True)
    builds = [Build(Path(b).resolve()) for b in args.builds]
    states = [(phi, L) for L in args.L for phi in args.phi]
    build_states(builds[0], states, out)
    dt = value("dt_production")
    deck = timing_deck(states, out, args.steps)
    if args.parallel:
        return parallel(args, builds, states, deck, out, dt)
    # contenders: every build plain, then the last one on each thread count of --threads
    contenders = [(f"[{b}]", build, []) for b, build in enumerate(builds)]
    contenders += [(f"[{len(builds) - 1}] omp {n}", builds[-1], ["-sf", "omp", "-pk", "omp", str(n)])
                   for n in args.threads]
    # rate[c][r][s]: time units per wall-clock second
    rate = np.zeros((len(contenders), args.rounds, len(states)))
    for r in range(args.rounds):
        for c, (_, build, lmp_args) in enumerate(contenders):
            text = run_deck(deck, out / f"run-{c}-{r}", nprocs=args.np, variables=PATHS,
                            build=build, args=lmp_args, timeout=3600).stdout
            timed = loop_times(text)[1::2]
            rate[c, r] = [run_steps(args.steps, L) * dt / t for (_, L), t in zip(states, timed)]
    q = quartiles
    lines = [f"time units per wall-clock second, fix shardlow/rot + mvv/rot at dt {dt:g}, "
             f"{args.np} rank(s), {args.rounds} rounds: median (quartiles); per core-second "
             f"divide by {args.np} (and by the threads)"]
    rows = []
    first_omp = len(builds)
    for s, (phi, L) in enumerate(states):
        words = [f"  phi {phi:g} L {L:g}:"]
        for c, (label, _, _) in enumerate(contenders):
            words.append(f"{label} {q(rate[c, :, s])}")
            if c:
                words.append(f"{label}/[0] {q(rate[c, :, s] / rate[0, :, s])}")
            if c > first_omp:
                words.append(f"{label}/{contenders[first_omp][0]} "
                             f"{q(rate[c, :, s] / rate[first_omp, :, s])}")
            rows += [(phi, L, label, r, rate[c, r, s]) for r in range(args.rounds)]
        lines.append(" ".join(words))
    lines += [f"  [{b}] = {build.path}" for b, build in enumerate(builds)]
    text = "\n".join(lines)
    write_results(out, "production", "summary", args.stamp, text,
                  "phi,L,contender,round,time_units_per_s", rows)


if __name__ == "__main__":
    main()
