#!/usr/bin/python3
"""Figure 4's recorded studies, one LAMMPS process per case of in.fig04, resumable.

  /usr/bin/python3 examples/fig04-viscosity/study.py PLAN [workers] [out_dir]
  (workers 0: no runs, only the analysis of the cases finished so far)

PLAN
  readings   : the readings of "DPD without the angular terms" against the rotational
               model at L = 10: series rot, std (gammaS = 0 everywhere), frozen (colloid
               spins not integrated) and colloid-std (gammaS = 0 for the colloid pairs
               only), phi = 0.05 (the dilute limit), 0.1-0.5, and the two solvents;
  zero-shear : the rotational model at phi = 0.4, 0.5, 0.6, Pe = 0.25-2 (the plateau).
Every case runs in its own folder of out_dir (default build/examples/fig04-PLAN) and is
skipped when it has finished there with the same variables, so an interrupted study
resumes; the cases run in the plan's order of priority. Run lengths come
from the stress-fluctuation estimate of the relative error of a Lees-Edwards viscosity,
eps^2 = 2 kT / (eta V T gdot^2), with eta guessed from Bicerano's law, for the target
error of each case. Then analyze.py runs on every case of out_dir that has finished (those
of earlier, interrupted invocations included)."""

from __future__ import annotations

import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
sys.path.insert(0, str(REPO / "python"))
sys.path.insert(0, str(HERE))

from analyze import main as analyze  # noqa: E402
from dpdrot.params import D0, ETA_S, ETA_S_STANDARD, R_COLLOID, value  # noqa: E402
from dpdrot.rheology import bicerano  # noqa: E402
from dpdrot.study import figure_study, viscosity_run_length  # noqa: E402

DT = value("dt_production")
# Pe per volume fraction: the lowest Pe at which a case reaches its error in affordable time
# (Figure 4's full mode)
PE = {0.0: 5, 0.05: 5, 0.1: 2, 0.2: 2, 0.3: 1, 0.4: 1, 0.5: 0.5, 0.6: 0.5}


def run_length(phi, Pe, L, eps, eta_s=ETA_S):
    """Time units for a relative error eps of the viscosity, eta guessed from Bicerano."""
    return viscosity_run_length(eta_s * float(bicerano(phi)), L**3, Pe * D0 / R_COLLOID**2, eps)


def case(series, phi, Pe=None, L=10, eps=0.03):
    Pe = PE[phi] if Pe is None else Pe
    gdot = Pe * D0 / R_COLLOID**2
    return dict(series=series, phi=phi, Pe=Pe, dt=DT, L=L,
                time=round(run_length(phi, Pe, L, eps,
                                      ETA_S_STANDARD if series == "std" else ETA_S)),
                equil=round(max(50.0, 2.0 / gdot)))    # at least a strain of 2


def plan(name):
    if name == "readings":
        # first what decides the question: the new readings at 0.2 and 0.4 against the
        # rotational and standard series recorded there (doc/calibration.md), then the
        # dilute limit of every series, then the rotational and standard series again (with
        # p_yx) and the other volume fractions
        cases = [case("rot", 0.0, eps=0.02), case("std", 0.0, eps=0.02)]
        order = [(phi, ("frozen", "colloid-std"), 0.03) for phi in (0.2, 0.4)]
        order += [(0.05, ("rot", "std", "frozen", "colloid-std"), 0.02)]
        order += [(phi, ("rot", "std"), 0.03) for phi in (0.2, 0.4)]
        order += [(phi, ("rot", "std", "frozen", "colloid-std"), 0.03) for phi in (0.1, 0.3, 0.5)]
        for phi, series, eps in order:
            cases += [case(s, phi, eps=eps) for s in series]
        return cases
    if name == "zero-shear":
        cases = [case("rot", 0.0, Pe=1, eps=0.01)]
        for phi in (0.4, 0.5, 0.6):
            cases += [case("rot", phi, Pe=Pe, eps=0.05) for Pe in (2, 1, 0.5, 0.25)]
        return cases
    raise SystemExit(f"study.py: unknown plan {name}: use readings or zero-shear")


def tag(c):
    return f"{c['series']}_phi{c['phi']:g}_Pe{c['Pe']:g}_dt{c['dt']:g}_L{c['L']:g}"


def main(plan_name="readings", workers="2", out_dir=None):
    figure_study(HERE / "in.fig04", plan(plan_name),
                 Path(out_dir or REPO / f"build/examples/fig04-{plan_name}"), tag, int(workers),
                 analyze)


if __name__ == "__main__":
    main(*sys.argv[1:])
