"""Frozen spins (the nospin keyword of fix mvv/rot and fix shardlow/rot): the spins of a
group stay at the value they were set to, as for an infinite moment of inertia, while
the other spins move; fix shardlow/rot takes the group from the integrator; a colloid
that does not turn receives the Stokes torque of a non-rotating sphere in shear."""

import numpy as np
import pytest

from dpdrot import read_last_dump, run_deck
from dpdrot.friction import colloid_inertia, driven_friction
from dpdrot.params import ETA_S, M_COLLOID, R_COLLOID, value
from dpdrot.readers import read_ave_time

from conftest import REPO, mixture_deck

COLUMNS = "id type vx vy vz omegax omegay omegaz tqx tqy tqz"
TYPE, V, W, TQ = 1, slice(2, 5), slice(5, 8), slice(8, 11)
# 2 ranks against 1 with frozen spins: the round-off of the conservative force sums grown
# over 100 steps (6e-10), against 16 for a run whose spins turned
RANKS_TOL = 1e-8

INTEGRATORS = {
    # the provisional mixture with its explicit frictions at a step mvv/rot holds
    "mvv": ("fix 1 all mvv/rot{mvv}\ntimestep 0.0002\n", 300),
    # Lees-Edwards shear at the production step: pairs across the sheared boundary, the
    # sweep's mobilities with frozen spins
    "shardlow": ("change_box all triclinic\nfix s all shardlow/rot{sweep}\nfix 1 all mvv/rot{mvv}\n"
                 "fix 2 all deform 1 xy erate 0.5 remap v\ntimestep 0.005\n", 100),
}


def spin_run(build, data, path, integrator, mvv="", sweep="", nprocs=1):
    """The mixture with colloid spins set to 0 (odd IDs) or to a non-zero value (even
    IDs); the state after setup and after the run, id-sorted."""
    lines, steps = INTEGRATORS[integrator]
    dump = (f"dump d all custom {{every}} {{name}} {COLUMNS}\n"
            "dump_modify d sort id format float %.17g\n")
    deck = mixture_deck(build.plugin, data) + f"""group sol type 1
group col type 2
variable wx atom 0.7*((id%2)==0)
variable wy atom -0.5*((id%2)==0)
variable wz atom 0.25*((id%2)==0)
set group col omega v_wx v_wy v_wz
{lines.format(mvv=mvv, sweep=sweep)}thermo 100
{dump.format(every=1, name="start.dump")}run 0
undump d
{dump.format(every=steps, name="final.dump")}run {steps}
"""
    run_deck(deck, path, nprocs=nprocs)
    return read_last_dump(path / "start.dump"), read_last_dump(path / "final.dump")


@pytest.mark.parametrize("integrator", ["mvv", "shardlow"])
def test_frozen_spins_keep_their_values(build, tmp_path, mixture_data, integrator):
    start, final = spin_run(build, mixture_data, tmp_path / "frozen", integrator,
                            mvv=" nospin col")
    col, sol = start[:, TYPE] == 2, start[:, TYPE] == 1
    w0 = start[col, W]
    # the colloids start at zero spin and at a set non-zero spin
    assert (np.abs(w0).sum(axis=1) == 0).any() and (np.abs(w0).sum(axis=1) > 0.5).any()
    assert np.array_equal(final[col, W], w0)
    # they move, and the pair style does exert torques on them (mvv/rot: each step's)
    assert np.abs(final[col, V] - start[col, V]).max() > 1e-3
    if integrator == "mvv":
        assert np.abs(final[col, TQ]).max() > 1.0
    else:    # the sweep's impulses pass no torque array: the pair style's are zero
        assert np.all(final[:, TQ] == 0.0)
    # the solvent's spins move
    dw_sol = np.abs(final[sol, W] - start[sol, W]).max()
    assert dw_sol > 0.1, dw_sol
    print(f"\nMEASURED {integrator}: frozen colloid spins unchanged (bit for bit), solvent "
          f"spins changed by up to {dw_sol:.3g}")

    # the control: without nospin the same colloid spins move
    start_free, final_free = spin_run(build, mixture_data, tmp_path / "free", integrator)
    assert np.array_equal(start_free, start)
    assert np.abs(final_free[col, W] - w0).max() > 1e-3
    print(f"MEASURED {integrator}: the same run with free spins differs by "
          f"{np.abs(final_free - final).max():.2g}")

    if integrator == "shardlow":
        # fix shardlow/rot takes the group from the integrator: repeating it is the same run
        _, repeated = spin_run(build, mixture_data, tmp_path / "repeated", integrator,
                               mvv=" nospin col", sweep=" nospin col")
        assert np.array_equal(repeated, final)
        # on 2 ranks pairs change ghost copies of frozen spins too: the same run, to the
        # round-off of the conservative force sums grown over 100 steps (6e-10; the run
        # with free spins differs by 16)
        _, ranks = spin_run(build, mixture_data, tmp_path / "ranks", integrator,
                            mvv=" nospin col", nprocs=2)
        assert np.array_equal(ranks[col, W], w0)
        diff = np.abs(ranks - final).max()
        print(f"MEASURED shardlow nospin, 2 ranks against 1: max difference {diff:.1e}")
        assert diff < RANKS_TOL, diff


# --- a colloid that does not turn, held in Lees-Edwards shear --------------------------

SHEAR_RATE = 0.3
HEAVY = 1e7
# the colloid's rotational friction over 8 pi eta_s R^3 at the production step (fix
# shardlow/rot + fix mvv/rot, dt_production): doc/calibration.md, "Hydrodynamics at the
# production step", driven torque
TORQUE_RATIO, TORQUE_RATIO_SE = 0.943, 0.021
SAMPLE = 0.1
# the frozen and the heavy colloid make the same run: their solvents within 1e-5 of the
# velocities' thermal scale (1) and 1e-4 of the spins' (sqrt(kT / I) = 5.9) after 40 steps,
# where chaos has grown the heavy spin's 1e-7 to about 1e-6; the heavy spin below 1e-3 of
# rate/2; the torque within 3 combined SE of the calibrated ratio
SAME_RUN_V_TOL, SAME_RUN_W_TOL = 1e-5, 1e-4
HEAVY_SPIN_MAX_REL = 1e-3
TORQUE_SIGMAS = 3


def one_colloid_in_shear(tmp_path):
    """examples/common/one_colloid.lmp (L = 8, the shipped set) with the colloid's spin at
    0, the solvent on the Lees-Edwards profile u_x = rate y and the colloid moving with the
    fluid at its centre, written to a data file."""
    path = tmp_path / "setup"
    run_deck(f"""variable L index 8
variable set index suspension.lmp
include {REPO}/examples/common/one_colloid.lmp
change_box all triclinic
velocity sol ramp vx 0 {SHEAR_RATE * 8} y 0 8 sum yes units box
velocity col set {SHEAR_RATE * 4} 0 0 units box
set group col omega 0 0 0
write_data start.data nocoeff
""", path, variables={"potentials": REPO / "potentials", "examples": REPO / "examples"})
    return path / "start.data"


def sheared_colloid_deck(data, spin, body):
    nospin = " nospin col" if spin == "frozen" else ""
    return f"""include {REPO}/examples/common/suspension_init.lmp
read_data {data}
include {REPO}/potentials/suspension.lmp
group sol type 1
group col type 2
set group col mass {HEAVY * M_COLLOID}
fix sweep all shardlow/rot
fix integrate all mvv/rot{nospin}
fix shear all deform 1 xy erate {SHEAR_RATE} remap v
timestep {value("dt_production")}
{body}"""


# The run's own (10-block) error of the torque ratio must leave the comparison its power: a
# typical 0.11 (the two releases' realizations: doc/releases.md, "Which tests ran on which
# release"), and a 10-block error scatters by 1/sqrt(2 x 9) = 24 % between realizations:
# 0.11 x (1 + 2 x 0.24) = 0.16. The torque is then tested to 3 x 0.16 of the calibrated
# ratio at worst.
MAX_TORQUE_RATIO_SE = 0.16


def test_non_rotating_colloid_in_shear_receives_the_stokes_torque(build, tmp_path):
    """A sphere held at rest and kept from turning in simple shear u_x = rate y, whose
    vorticity is -rate (the fluid turns at -rate/2 about z), receives the torque
    T_z = -zeta_r rate / 2 that turns it towards the fluid, with zeta_r = 8 pi eta_s R^3
    times the recorded ratio 0.943 +- 0.021 of this step.

    The colloid's spin is kept from turning in one of two equivalent ways: frozen by
    nospin, or given a moment of inertia 1e7 times its own (its spin then stays below 1e-4
    of rate/2). With fix shardlow/rot the torque is the sweep's angular impulses, which a
    frozen spin absorbs unseen (the pair style's torque is zero then: the conservative
    forces are central), while the heavy spin integrates them: I dOmega/dt between samples
    is the torque, at the production step, where the recorded friction applies. (An
    explicit mvv/rot run at dt 0.0002, where the pair torque is all of it, advances 0.15
    time units per second of this machine, 5 times slower: in 40 s the error
    sqrt(2 kT zeta_r / t) of its mean torque would be 5, against a signal of 12.) So the
    torque is measured on the heavy spin, after a check that the frozen and the heavy
    colloid make the same run: their solvents agree to 1e-6 after 40 steps (chaos
    amplifies the heavy spin's 1e-7 to O(1) by 200 steps)."""
    data = one_colloid_in_shear(tmp_path)
    dump = (f"dump d all custom 40 final.dump {COLUMNS}\n"
            "dump_modify d sort id format float %.17g\nrun 40\n")
    final = {}
    for spin in ("frozen", "heavy"):
        run_deck(sheared_colloid_deck(data, spin, dump), tmp_path / spin)
        final[spin] = read_last_dump(tmp_path / spin / "final.dump")
    sol = final["frozen"][:, TYPE] == 1
    diff = {k: np.abs(final["frozen"][sol][:, c] - final["heavy"][sol][:, c]).max()
            for k, c in (("v", V), ("w", W))}
    print(f"\nMEASURED frozen vs heavy colloid after 40 steps: solvent dv {diff['v']:.1e}, "
          f"dw {diff['w']:.1e}")
    # thermal scales: 1 for velocities, sqrt(kT / I) = 5.9 for solvent spins
    assert diff["v"] < SAME_RUN_V_TOL and diff["w"] < SAME_RUN_W_TOL, diff
    assert np.all(final["frozen"][~sol][:, W] == 0.0)

    equil, time = 5.0, 60.0
    dt = value("dt_production")
    every = round(SAMPLE / dt)
    body = f"""compute wz col property/atom omegaz
compute W col reduce sum c_wz
compute td sol temp/deform
thermo_style custom step c_td
thermo 1000
run {round(equil / dt)}
fix samples all ave/time {every} 1 {every} c_W format " %.17g" file spin.dat
run {round(time / dt)}
"""
    run_deck(sheared_colloid_deck(data, "heavy", body), tmp_path / "torque")
    _, samples = read_ave_time(tmp_path / "torque" / "spin.dat")
    spin = samples[:, 1]
    inertia = colloid_inertia(HEAVY * M_COLLOID, R_COLLOID)
    # the sphere turns at +rate/2 relative to the fluid: T = -zeta (rate / 2)
    zeta = driven_friction(spin, SAMPLE, inertia, SHEAR_RATE / 2)
    stokes = 8 * np.pi * ETA_S * R_COLLOID**3
    ratio, se = zeta.mean / stokes, zeta.sem / stokes
    torque = -zeta.mean * SHEAR_RATE / 2
    print(f"MEASURED non-rotating colloid in shear (rate {SHEAR_RATE}, {time:g} time units): "
          f"T_z = {torque:.2f} +- {zeta.sem * SHEAR_RATE / 2:.2f} (expected "
          f"{-TORQUE_RATIO * stokes * SHEAR_RATE / 2:.2f}), zeta_r / (8 pi eta_s R^3) = "
          f"{ratio:.3f} +- {se:.3f} against {TORQUE_RATIO} +- {TORQUE_RATIO_SE}; "
          f"final spin {spin[-1]:.2e} (rate/2 = {SHEAR_RATE / 2})")
    assert abs(spin).max() < HEAVY_SPIN_MAX_REL * SHEAR_RATE / 2     # the colloid did not turn
    assert se < MAX_TORQUE_RATIO_SE, (ratio, se)
    assert abs(ratio - TORQUE_RATIO) < TORQUE_SIGMAS * np.hypot(se, TORQUE_RATIO_SE), (ratio, se)
