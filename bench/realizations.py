#!/usr/bin/python3
"""Realization spread of the examples' quick-mode statistics: each quick run repeated with
other seeds (realization 0 is the default, the run the tests make), the statistics the
tests assert collected per realization. It shows whether a quick run's quoted standard
error describes its realization-to-realization spread, and sets the margins of the tests
on a build whose arithmetic gives other trajectories (another instruction set, another
sweep order). A physics check, not a timing.

  /usr/bin/python3 bench/realizations.py [fig05|fig06|fig09|calibration|equipartition ...] [-n 6]
      [--workers 2] [--out DIR] [--vars "-var time 200"]

Writes realizations.csv (one row per example, realization and statistic: value, quoted
error) and prints per statistic the mean over realizations, their standard deviation and
the mean quoted error. Runs are resumable (a finished realization is kept)."""

import argparse
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO / "python"))

from dpdrot import Build, block_average, read_ave_time, read_csv, rows_by, run_deck  # noqa: E402
from dpdrot.stats import mean_sem  # noqa: E402


def seeds(r):
    """The pair style's and the builder's seeds of realization r (0: the decks' defaults)."""
    return [] if r == 0 else ["-var", "seed", str(34387 + 7919 * r),
                              "-var", "build_seed", str(5871 + 7919 * r)]


def fig05_vars(r):
    # the deck derives both seeds from the replica number: Pe 0.25 takes three, Pe 20 one
    # (kept apart from the low-Pe replicas of other realizations)
    return [] if r == 0 else ["-var", "replica", str(3 * r + 1), str(3 * r + 2), str(3 * r + 3),
                              str(100 + r)]


def fig05_stats(path):
    rows = rows_by(read_csv(path / "fig05_shell.csv"), "Pe", "plane")
    pes = sorted({pe for pe, _ in rows})
    low, high = rows[(pes[0], "xy")], rows[(pes[-1], "xy")]
    return {"sin2_low": (low["sin2"], low["sin2_se"]),
            "sin2_high": (high["sin2"], high["sin2_se"]),
            "growth": (low["sin2"] - high["sin2"], np.hypot(low["sin2_se"], high["sin2_se"])),
            "comp_over_ext_high": (high["g_comp"] / high["g_ext"], np.nan)}


def fig06_stats(path):
    order = read_csv(path / "fig06.csv")
    fraction = np.asarray(order["string_fraction"], dtype=float)
    q6 = np.asarray(order["q6_ratio"], dtype=float)
    last = slice(2 * len(fraction) // 3, None)
    blocks = np.array_split(fraction[last], 5)
    mean, se = mean_sem([b.mean() for b in blocks])
    return {"fraction_start": (fraction[0], np.nan), "fraction_last_third": (mean, se),
            "q6_last_over_start": (q6[last].mean() / q6[0], np.nan)}


def fig09_stats(path):
    data = read_csv(path / "fig11.csv")
    out = {}
    for k, phi in enumerate(data["phi"]):
        name = "solvent" if float(phi) == 0 else "suspension"
        for q in ("eta", "slip", "stress_balance"):
            if q in data and f"{q}_se" in data:
                out[f"{q}_{name}"] = (float(data[q][k]), float(data[f"{q}_se"][k]))
        out[f"phi_symmetry_p_{name}"] = (float(data["phi_symmetry_p"][k]), np.nan)
    return out


def calibration_stats(path):
    data = read_csv(path / "calibration.csv")
    return {q: (float(v), float(e) if e not in ("", "nan") else np.nan)
            for q, v, e in zip(data["quantity"], data["value"], data["stderr"])
            if q in ("drag_ratio", "torque_ratio", "eta_s_rpf", "eta_s_le")}


def equipartition_stats(path):
    """test_shardlow_rot's equipartition deck at dt 0.005 and 0.01 (one rank: the sweep's
    order, and so the trajectory, does not depend on the ranks): the four temperatures'
    means and block errors."""
    out = {}
    for dt in (0.005, 0.01):
        _, data = read_ave_time(path / f"temperatures_dt{dt}.txt")
        skip = len(data) // 15                      # the first time unit, as the test
        for k, name in enumerate(("T_sol", "T_sol_spin", "T_col", "T_col_spin")):
            b = block_average(data[skip:, k + 1], 10)
            out[f"{name}_dt{dt}"] = (b.mean, b.sem)
    return out


def run_equipartition(path, seed_args):
    from dpdrot.decks import GROUP_TEMPERATURES, suspension
    build = Build.find()
    start = path.parent / "start.data"                # one start for every realization
    if not start.exists():
        run_deck(suspension(L=10, phi=0.2) + f"write_data {start} nocoeff\n", path.parent,
                 build=build, name="in.start")
    for dt in (0.005, 0.01):
        deck = f"""include {REPO}/examples/common/suspension_init.lmp
read_data {start}
include {REPO}/potentials/suspension.lmp
group sol type 1
group col type 2
fix s all shardlow/rot
fix 1 all mvv/rot
{GROUP_TEMPERATURES}fix t all ave/time 10 1 10 c_ts c_rs c_tc c_rc file temperatures_dt{dt}.txt
timestep {dt}
run {round(15 / dt)}
"""
        run_deck(deck, path, build=build, args=seed_args, name=f"in.dt{dt}")


EXAMPLES = {"fig05": ("fig05-microstructure", fig05_vars, fig05_stats),
            "fig06": ("fig06-strings", seeds, fig06_stats),
            "fig09": ("fig09-migration", seeds, fig09_stats),
            # the seeds of the colloid decks (drag, torque, free colloids); the solvent
            # runs keep theirs
            "calibration": ("calibration", seeds, calibration_stats),
            # not an example: test_shardlow_rot's deck, run here directly
            "equipartition": (None, lambda r: seeds(r)[:3], equipartition_stats)}


def run_one(name, r, out, extra):
    folder, variables, _ = EXAMPLES[name]
    path = out / name / f"r{r}"
    done = path / "done"
    if done.exists():
        return path
    path.mkdir(parents=True, exist_ok=True)
    if folder is None:
        run_equipartition(path, variables(r))
        done.write_text("equipartition\n")
        return path
    env = dict(os.environ, DPDROT_OUT=str(path), OMP_NUM_THREADS="1")
    # on one rank, as the examples' tests run them
    cmd = ["bash", str(REPO / f"examples/{folder}/run.sh"), "quick", "1"]
    if name == "calibration":
        cmd += ["shardlow", "default"]
    cmd += variables(r) + extra
    proc = subprocess.run(cmd, env=env, stdin=subprocess.DEVNULL, capture_output=True, text=True)
    (path / "screen.txt").write_text(proc.stdout + proc.stderr)
    if proc.returncode != 0:
        raise RuntimeError(f"{name} realization {r} failed: see {path}/screen.txt")
    done.write_text(" ".join(cmd) + "\n")
    return path


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("examples", nargs="*", default=list(EXAMPLES), choices=list(EXAMPLES))
    ap.add_argument("-n", type=int, default=6, help="realizations per example")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--out", type=Path, default=None)
    ap.add_argument("--vars", default="", help="further LAMMPS arguments of every run "
                    "(e.g. a longer quick mode to try)")
    args = ap.parse_args()
    build = Build.find()
    out = (args.out or build.path / "bench" / "realizations").resolve()
    jobs = [(name, r) for r in range(args.n) for name in args.examples]
    with ThreadPoolExecutor(args.workers) as pool:
        paths = list(pool.map(lambda job: run_one(*job, out, args.vars.split()), jobs))
    rows = []
    for (name, r), path in zip(jobs, paths):
        for stat, (v, e) in EXAMPLES[name][2](path).items():
            rows.append((name, r, stat, v, e))
    with open(out / "realizations.csv", "w") as f:
        f.write("example,realization,statistic,value,quoted_se\n")
        for row in rows:
            f.write(",".join(str(x) for x in row) + "\n")
    print(f"build {build.path}; {args.n} realizations; {out / 'realizations.csv'}")
    print(f"{'example':12s} {'statistic':26s} {'mean':>9s} {'SD':>8s} {'mean SE':>8s}  values")
    for name in args.examples:
        stats = sorted({s for n, _, s, _, _ in rows if n == name}, key=lambda s: s)
        for stat in stats:
            vals = np.array([v for n, _, s, v, _ in rows if n == name and s == stat])
            ses = np.array([e for n, _, s, _, e in rows if n == name and s == stat])
            sd = vals.std(ddof=1) if len(vals) > 1 else np.nan
            print(f"{name:12s} {stat:26s} {vals.mean():9.4f} {sd:8.4f} {np.nanmean(ses) if np.isfinite(ses).any() else np.nan:8.4f}  "
                  + " ".join(f"{v:.4f}" for v in vals))


if __name__ == "__main__":
    main()
