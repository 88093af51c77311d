#!/usr/bin/python3
"""Figure 4's recorded studies, one LAMMPS process per case of in.fig04, resumable.

  /usr/bin/python3 examples/fig04-viscosity/study.py PLAN [workers] [out_dir] [tags]
  (workers 0: no runs, only the analysis of the cases finished so far; tags: a
  comma-separated subset of the plan's cases to run, e.g. frozen_phi0.3_Pe1_dt0.005_L10)

PLAN
  readings   : the readings of "DPD without the angular terms" against the rotational
               model at L = 10: series rot, std (gammaS = 0 everywhere), frozen (colloid
               spins not integrated) and colloid-std (gammaS = 0 for the colloid pairs
               only), phi = 0.05 (the dilute limit), 0.1-0.6, and the two solvents;
  zero-shear : the rotational model at phi = 0.4, 0.5, 0.6, Pe = 0.25-4 (the plateau);
  green-kubo : the rotational model at rest, phi = 0 and 0.3, every step's stress (the
               Green-Kubo viscosity, an independent check of the Lees-Edwards values);
  matched    : the standard model (std) at phi = 0.2-0.5 at the rotational readings' Pe on
               its own Brownian scale D0_std = STD_D0_RATIO D0 (the reading and the verdict
               fixed beforehand: doc/calibration.md, "Standard DPD at matched Peclet");
  low-pe     : the paper's regime of Figure 4: the rotational model at Pe 0.1 with Pe 0.2
               beside it (the plateau test), and Pe 0.05 at phi 0.4 and 0.5, where the
               structural time makes Pe 0.1 a Weissenberg number of 0.2-0.4; L = 20 (the
               paper's box) at phi >= 0.3, L = 10 at 0.1 and 0.2 and as the box-size
               column; 5 % from the noise estimate without a length cap, at least three
               structural times, three starts where a run holds fewer than ten (and at
               L = 10, phi 0.5: the frozen-in spread); phi 0.6 as a lower bound;
  green-kubo-dense : phi 0.4 and 0.5 at rest, L = 10, three starts each, from the stress
               file's one-time-unit means (the Green-Kubo integral of block means is
               exact at windows beyond the block), windows up to three structural times.
Every case runs in its own folder of out_dir (default $DPDROT_RUNS/fig04-PLAN,
dpdrot.study.study_dir) in segments that survive a kill (dpdrot.runner.run_case), and is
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

from analyze import green_kubo_main, low_pe_main, main as analyze, matched_verdict  # noqa: E402
from dpdrot.params import D0, ETA_S, ETA_S_STANDARD, R_COLLOID, value  # noqa: E402
from dpdrot.rheology import bicerano  # noqa: E402
from dpdrot.study import (figure_study, start_seeds, structural_time, study_dir,  # noqa: E402
                          viscosity_run_length)

DT = value("dt_production")
# Pe per volume fraction: the lowest Pe at which a case reaches its error in affordable time
# (Figure 4's full mode)
PE = {0.0: 5, 0.05: 5, 0.1: 2, 0.2: 2, 0.3: 1, 0.4: 1, 0.5: 0.5, 0.6: 0.5}
# the standard model's own D0 over the decks' rotational D0: kT / zeta_std with its measured
# drag 0.773 of 6 pi eta_s,std R (eta_s,std 1.651), against kT / (6 pi eta_s R)
# (doc/calibration.md, "Standard DPD at matched Peclet")
STD_D0_RATIO = ETA_S / (0.773 * 1.651)


def run_length(phi, Pe, L, eps, eta_s=ETA_S):
    """Time units for a relative error eps of the viscosity, eta guessed from Bicerano."""
    return viscosity_run_length(eta_s * float(bicerano(phi)), L**3, Pe * D0 / R_COLLOID**2, eps)


def case(series, phi, Pe=None, L=10, eps=0.03, min_strain=0.0, decompose=False):
    """A case of in.fig04: its run length for the relative error eps, and at least
    min_strain of production (the structure's own relaxation near phi_m); decompose: the
    stress by type pair and part too (couette_stress.lmp)."""
    Pe = PE[phi] if Pe is None else Pe
    gdot = Pe * D0 / R_COLLOID**2
    time = max(run_length(phi, Pe, L, eps, ETA_S_STANDARD if series == "std" else ETA_S),
               min_strain / gdot)
    c = dict(series=series, phi=phi, Pe=Pe, dt=DT, L=L, time=round(time),
             equil=round(max(50.0, 2.0 / gdot)))    # at least a strain of 2
    if decompose:
        c["decompose"] = "yes"
    return c


def low_pe_cases(phi, Pe, L, min_starts=1, eps=0.05):
    """The starts of a state of the paper's Figure 4 regime: eps from the noise estimate,
    uncapped; at least three structural times of production, and three independent
    starts (at least min_starts) when a run holds fewer than ten (issue 39: then only
    starts give the error); a start-up of three structural times or a strain of 2,
    whichever comes first (the stress of a slowly sheared fluid relaxes to its steady
    value in a few relaxation times). The structural times are those of D_L without the
    Yeh-Hummer correction (which would raise D_L): the longer, safe side."""
    gdot = Pe * D0 / R_COLLOID**2
    tau = structural_time(phi, gdot)
    time = max(viscosity_run_length(ETA_S * float(bicerano(phi)), L**3, gdot, eps,
                                    t_max=float("inf")), 3 * tau)
    c = dict(series="rot", phi=phi, Pe=Pe, dt=DT, L=L, time=round(time),
             equil=round(max(50.0, min(2.0 / gdot, 3 * tau))))
    starts = max(min_starts, 3 if time < 10 * tau else 1)
    return [dict(c, start=k, **start_seeds(k)) if k > 1 else c for k in range(1, starts + 1)]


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
        order += [(0.6, ("rot", "std", "frozen", "colloid-std"), 0.03)]
        for phi, series, eps in order:
            # the stress decomposition where the rotational model and gammaS = 0 part
            cases += [case(s, phi, eps=eps, min_strain=3.0 if phi >= 0.6 else 0.0,
                           decompose=s in ("rot", "std") and phi in (0.3, 0.5))
                      for s in series]
        return cases
    if name == "zero-shear":
        # the solvent is Newtonian: its 1 % at a high rate; five Pe per phi for the
        # four-parameter Cross fit, each over a strain of at least 3
        cases = [case("rot", 0.0, Pe=10, eps=0.01)]
        for phi in (0.4, 0.5, 0.6):
            cases += [case("rot", phi, Pe=Pe, eps=0.05, min_strain=3.0)
                      for Pe in (4, 2, 1, 0.5, 0.25)]
        return cases
    if name == "green-kubo":
        # at rest, every step recorded; lengths from the error of a Green-Kubo integral,
        # eps^2 ~ 2 window / (5 T) over five independent components: 4 % at the solvent's
        # window of 5, 8 % at the suspension's 50
        return [dict(series="rot", phi=phi, Pe=0, dt=DT, L=10, time=time, equil=50,
                     every_step="yes") for phi, time in ((0.0, 600), (0.3, 1500))]
    if name == "matched":
        # the deck's Pe is on the rotational scale: the standard model's Pe times its D0 ratio
        # both solvents and the rotational model at its Pe with this build (the verdict's
        # reference), then std on its own scale at L = 10 beside them and at L = 20, the
        # paper's box (the same cost: the run for a given error is 8 times shorter)
        phis = (0.2, 0.3, 0.4, 0.5)
        return ([case("rot", 0.0, eps=0.02), case("std", 0.0, eps=0.02)]
                + [case("rot", phi, eps=0.03) for phi in phis]
                + [case("std", phi, Pe=round(PE[phi] * STD_D0_RATIO, 2), L=L, eps=0.03)
                   for L in (10, 20) for phi in phis])
    if name == "low-pe":
        # the cheapest decisive points first: phi 0.5 (L = 10 starts, then the paper's box),
        # 0.4, 0.3, 0.6, then the Pe 0.05 partners, the dilute points and the L = 10 column
        # (phi, Pe, L, min_starts): three at L = 10, phi 0.5 (the frozen-in spread beside
        # the paper's box); elsewhere three where a run is shorter than ten structural times
        solvent = [case("rot", 0.0, Pe=10, eps=0.01)]
        order = [(0.5, 0.1, 10, 3), (0.5, 0.1, 20, 1), (0.5, 0.2, 20, 1), (0.4, 0.1, 20, 1),
                 (0.4, 0.2, 20, 1), (0.3, 0.1, 20, 1), (0.3, 0.2, 20, 1), (0.6, 0.1, 20, 1),
                 (0.5, 0.05, 20, 1), (0.4, 0.05, 20, 1), (0.2, 0.1, 10, 1), (0.2, 0.2, 10, 1),
                 (0.1, 0.1, 10, 1), (0.1, 0.2, 10, 1), (0.3, 0.1, 10, 1), (0.4, 0.1, 10, 1)]
        return solvent + [c for state in order for c in low_pe_cases(*state)]
    if name == "green-kubo-dense":
        # begun with three structural times of the table then (266 and 109): the analysis
        # drops each series up to three structural times of the present table after its build
        return [dict(series="rot", phi=phi, Pe=0, dt=DT, L=10, time=time, equil=equil,
                     **({"start": k, **start_seeds(k)} if k > 1 else {}))
                for phi, time, equil in ((0.5, 12000, 798), (0.4, 6000, 327)) for k in (1, 2, 3)]
    raise SystemExit(f"study.py: unknown plan {name}: use readings, zero-shear, green-kubo, "
                     "green-kubo-dense, matched or low-pe")


def tag(c):
    start = f"_s{c['start']}" if c.get("start", 1) > 1 else ""
    return f"{c['series']}_phi{c['phi']:g}_Pe{c['Pe']:g}_dt{c['dt']:g}_L{c['L']:g}{start}"


def main(plan_name="readings", workers="2", out_dir=None, tags=None):
    """The study; the readings' analysis adds the zero-shear study's eta0_r, the
    Green-Kubo analysis compares with the readings' Lees-Edwards values (their default
    folders)."""
    cases = plan(plan_name)
    def folder_of(name):
        return study_dir(f"fig04-{name}")
    if plan_name in ("green-kubo", "green-kubo-dense"):
        def reduce(run, mode):
            return green_kubo_main(run, folder_of("readings"))
    elif plan_name == "matched":
        def reduce(run, mode):
            sol, rows = analyze(run, mode, folder_of("zero-shear"))
            return matched_verdict(run, rows, STD_D0_RATIO)
    elif plan_name == "low-pe":
        def reduce(run, mode):
            return low_pe_main(run)
    else:
        def reduce(run, mode):
            return analyze(run, mode, folder_of("zero-shear"))
    figure_study(HERE / "in.fig04", cases, Path(out_dir or folder_of(plan_name)), tag,
                 int(workers), reduce, tags=tags, what=f"plan {plan_name}")


if __name__ == "__main__":
    main(*sys.argv[1:])
