"""Recorded studies: one LAMMPS process per case of a figure deck, resumable, in parallel,
with run lengths from the stress-fluctuation estimate of a Lees-Edwards viscosity."""

from __future__ import annotations

import math
import re
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from .params import KT
from .runner import run_case, runs_dir


# The structural relaxation time R^2 / (6 D_L) at rest, time units, per nominal phi: the
# longest over the boxes of the record doc/figures/fig03_boxes.csv (L = 10 and 14; D_L
# without the Yeh-Hummer correction, which would raise D_L: the longer, safe side for run
# lengths). A phi whose colloids stay caged over the record's runs (the time exceeds the
# time sampled: they moved less than a radius) is a glass, inf here: phi 0.6, D_L/D0 1.0e-4
# at L = 10 and 8.6e-4 at L = 14 over 2800 time units (more than 12 500). The studies'
# start-ups, minimum lengths and Green-Kubo windows read it here (unittest/test_params.py
# checks it against the CSV).
STRUCTURAL_TIME = {0.1: 20, 0.2: 26, 0.3: 41, 0.4: 96, 0.5: 566, 0.6: math.inf}
# a glass's runs at rest: the length of the record's (marked in each record as less than
# one structural time: its g(r) and stresses are those of the start's cage, averaged over
# the box and over starts, not over time)
GLASS_REST_TIME, GLASS_REST_EQUIL = 2800, 933


def structural_time(phi: float, shear_rate: float = 0.0) -> float:
    """STRUCTURAL_TIME of the nominal phi nearest to phi (0 for the pure solvent). A glass
    under shear relaxes by the strain, which breaks its cages: 1 / shear_rate (a strain of
    one), inf at rest."""
    if phi < 0.05:
        return 0.0
    tau = float(STRUCTURAL_TIME[min(STRUCTURAL_TIME, key=lambda k: abs(k - phi))])
    return 1.0 / shear_rate if math.isinf(tau) and shear_rate > 0 else tau


def viscosity_run_length(eta: float, volume: float, shear_rate: float, eps: float,
                         t_min: float = 100.0, t_max: float = 2000.0, kT: float = KT) -> float:
    """Time units for a relative error eps of a Lees-Edwards viscosity eta in a box of the
    given volume, eps^2 = 2 kT / (eta V T gdot^2) (the Green-Kubo integral of the shear
    stress is eta kT / V), clipped to [t_min, t_max]."""
    t = 2 * kT / (eta * volume * eps**2 * shear_rate**2)
    return float(min(max(t, t_min), t_max))


def deck_cases(deck: str | Path, mode: str) -> list[dict[str, str]]:
    """The cases of a deck's mode: its parallel `"variable NAME index v1 v2 ..."` lists
    inside the `${mode} == <mode>` branch, one dict per position (the lists advance
    together, so the shortest ends the loop; a one-value list holds for every case)."""
    text = Path(deck).read_text().replace("&\n", " ")
    branch = re.search(r'"\$\{mode\} == ' + re.escape(mode) + r'"(.*?)(?:elif|else)', text, re.S)
    if not branch:
        raise ValueError(f"{deck}: no branch for mode {mode}")
    lists = {m.group(1): m.group(2).split()
             for m in re.finditer(r'"variable (\w+)\s+index\s+([^"]+)"', branch.group(1))}
    n = min([len(v) for v in lists.values() if len(v) > 1] or [1])
    return [{k: v[i] if len(v) > 1 else v[0] for k, v in lists.items()} for i in range(n)]


# Start k of a state is an independent build and noise: the builder's and the pair style's
# seeds, the decks' defaults for start 1, SEED_STRIDE apart for each further start.
BUILD_SEED, PAIR_SEED, SEED_STRIDE = 5871, 34387, 1000


def start_seeds(start: int) -> dict[str, int]:
    """The -var seeds of start k (build_seed, seed)."""
    return dict(build_seed=BUILD_SEED + SEED_STRIDE * (start - 1),
                seed=PAIR_SEED + SEED_STRIDE * (start - 1))


def run_plan(deck: Path, plan: list[dict], tag, what: str, name: str, workers="2",
             out_dir=None, tags=None, describe=lambda c: f"{c['time']:g} time units"):
    """A study's command line: the cases of plan whose tags are in tags (all if empty),
    each printed with describe(case), run by run_cases in out_dir (default study_dir(name))
    on `workers` processes."""
    cases = select_cases(plan, tags, tag, what)
    for c in cases:
        print(f"  {tag(c)}: {describe(c)}")
    return run_cases(deck, cases, Path(out_dir or study_dir(name)), tag, int(workers))


def study_dir(name: str) -> Path:
    """The default folder of a recorded study: runs_dir()/name (outside the work tree)."""
    return runs_dir() / name


def run_cases(deck: Path, cases: list[dict], out: Path, tag, workers: int = 2,
              mode: str = "full", segment: float = 200.0) -> list[Path]:
    """Run every case (a dict of -var values) of deck in its own folder out/tag(case),
    resumable (dpdrot.runner.run_case, in segments of `segment` time units), skipping
    those finished there with the same variables; a failed case is reported and the
    others go on. Then write out/cases.txt: the cases.txt lines of every finished case
    in out, each stress file prefixed with its folder. Returns the finished folders."""
    out.mkdir(parents=True, exist_ok=True)
    if workers > 0:
        with ThreadPoolExecutor(workers) as pool:
            jobs = [pool.submit(run_case, deck, out / tag(c), segment=segment, mode=mode, **c)
                    for c in cases]
            for job in jobs:
                try:
                    job.result()
                except Exception as err:
                    print(f"study: a case failed: {err}")
    done = sorted(p.parent for p in out.glob("*/done"))
    lines = []
    for path in done:
        if not (path / "cases.txt").exists():      # a deck that lists no cases (in.fig03)
            continue
        for line in (path / "cases.txt").read_text().splitlines():
            words = line.split()
            lines.append(" ".join(words[:-1] + [f"{path.name}/{words[-1]}"]))
    (out / "cases.txt").write_text("\n".join(lines) + "\n")
    return done


def select_cases(cases: list[dict], tags: str | None, tag, what: str) -> list[dict]:
    """The cases whose tag is in the comma-separated list tags (all when tags is empty);
    an unknown tag is an error naming it."""
    if not tags:
        return cases
    wanted = set(tags.split(","))
    unknown = wanted - {tag(c) for c in cases}
    if unknown:
        raise SystemExit(f"study: no case {', '.join(sorted(unknown))} in {what}")
    return [c for c in cases if tag(c) in wanted]


def figure_study(deck: Path, cases: list[dict], out: Path, tag, workers: int, analyze,
                 mode: str = "full", tags: str | None = None, what: str = "the plan"):
    """A figure's recorded study: print the cases (those of tags when given,
    select_cases), run them (run_cases; workers 0 runs none), then analyze(out, mode) on
    every finished case."""
    cases = select_cases(cases, tags, tag, what)
    for c in cases:
        print(f"  {tag(c)}: {c.get('time', '?')} time units after {c.get('equil', '?')}")
    run_cases(deck, cases, out, tag, workers, mode)
    return analyze(out, mode)
