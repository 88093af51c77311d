"""fix mvv/rot: equality with fix nve/sphere at lambda = 1/2, Lees-Edwards shear (flow
profile, temperatures, spins at half the vorticity in solvent and colloids), angular
momentum, exact continuation across runs and restarts, spins left alone without shear
friction."""


import numpy as np
import pytest

from dpdrot import block_average, parse_thermo, read_ave_chunk, read_last_dump, run_deck
from dpdrot.decks import dump_positions, solvent_box, suspension
from dpdrot.params import INERTIA_FACTOR, solvent_pair

from conftest import check_angular_momentum, mixture_deck


def from_data(plugin, data, integrator):
    return mixture_deck(plugin, data) + f"""fix 1 all {integrator}
timestep 0.0002
thermo 50
"""


def test_lambda_half_is_nve_sphere_bit_for_bit(build, tmp_path, mixture_data):
    states = {}
    for name in ("nve/sphere", "mvv/rot", f"mvv/rot lambda 0.5 inertia {INERTIA_FACTOR}"):
        d = tmp_path / name.replace("/", "_").replace(" ", "_")
        run_deck(from_data(build.plugin, mixture_data, name) + dump_positions("final.dump", 200)
                 + "run 200\n", d)
        states[name] = read_last_dump(d / "final.dump")
    ref = states["nve/sphere"]
    assert np.abs(ref[:, 7:10]).max() > 0.1    # spins did evolve
    for name, got in states.items():
        assert np.array_equal(got, ref), name
    # and lambda = 0.65 is a different integrator (10 steps: with these frictions it is
    # unstable at this dt, and fix mvv/rot stops it once an atom outruns the skin)
    d = tmp_path / "l065"
    run_deck(from_data(build.plugin, mixture_data, "mvv/rot lambda 0.65")
             + dump_positions("final.dump", 10) + "run 10\n", d)
    d2 = tmp_path / "l050"
    run_deck(from_data(build.plugin, mixture_data, "mvv/rot")
             + dump_positions("final.dump", 10) + "run 10\n", d2)
    assert not np.array_equal(read_last_dump(d / "final.dump"), read_last_dump(d2 / "final.dump"))


def test_angular_momentum_conserved_lambda_065(build, tmp_path):
    check_angular_momentum(build, tmp_path, "mvv/rot lambda 0.65")


SHEAR_L = 8.0
RATE = 0.5
# lambda = 0.65 cools the stiff spin relaxation of this solvent at larger dt
# (rotational kT 0.95 at dt = 0.005, 0.98 at 0.002 in equilibrium): 0.001 holds 2%
DT = 0.001
KT_TOL = 0.02
# the mean spin at -rate/2 within 4 SE, its error below 2 % of rate/2 (20000 steps); the
# Lees-Edwards profile's slope and largest deviation from its line within 2 % of the
# imposed (a kink at the periodic boundary would exceed it)
SPIN_SIGMAS, SPIN_SE_MAX_REL = 4, 0.02
PROFILE_TOL = 0.02
# a restart under shear against one run: fix deform's tilt, recomputed from the new run's
# start, can differ in the last bit; 100 steps carry that to below 1e-12 in positions and
# 1e-11 of the velocities' and spins' thermal scale
RESTART_X_TOL, RESTART_V_REL_TOL = 1e-12, 1e-11
# the sheared suspension's spins: 4 SE, and each error below 7 % of rate/2, 1.9 x the mean
# quoted error of eight realizations, 0.0185 (the 99.9 % point of a 10-block error;
# doc/calibration.md, "Measurements behind the test tolerances")
SUSPENSION_SPIN_SIGMAS, SUSPENSION_SPIN_SE_MAX_REL = 4, 0.07


def sheared_solvent(plugin, integrator, nprod):
    return solvent_box(plugin, L=SHEAR_L, seed=5151, shear_rate=RATE) + solvent_pair(34387) + f"""fix 1 all {integrator}
fix 2 all deform 1 xy erate {RATE} remap v
compute td all temp/deform
compute w all property/atom omegax omegay omegaz
variable erot atom {INERTIA_FACTOR}*mass*radius*radius*(c_w[1]^2+c_w[2]^2+(c_w[3]+{RATE / 2})^2)
compute erot all reduce sum v_erot
variable trot equal c_erot/(3*count(all))
compute wz all reduce ave c_w[3]
thermo_style custom step c_td v_trot c_wz
timestep {DT}
thermo 100
run 6000
compute layers all chunk/atom bin/1d y lower 0.0625 units reduced
fix prof all ave/chunk 10 100 1000 layers vx file profile.txt
thermo 10
run {nprod}
"""


def test_lees_edwards_linear_profile_and_temperatures(build, tmp_path):
    proc = run_deck(sheared_solvent(build.plugin, "mvv/rot lambda 0.65", 20000), tmp_path)
    th = parse_thermo(proc.stdout)[-1]
    t_trans = block_average(th["c_td"][1:], 10)
    t_rot = block_average(th["v_trot"][1:], 10)
    spin = block_average(th["c_wz"][1:], 10)
    print(f"\nMEASURED Lees-Edwards lambda=0.65 dt={DT}: kT trans {t_trans}, spin {t_rot};"
          f" mean spin {spin} (-rate/2 = {-RATE / 2})")
    assert abs(t_trans.mean - 1.0) < KT_TOL, str(t_trans)
    # kT about the mean spin
    assert abs(t_rot.mean - 1.0) < KT_TOL, str(t_rot)
    # the mean spin itself is half the vorticity, -rate/2: measured directly (the kT about
    # -rate/2 above cannot see an error in it, I (rate/2)^2 being ~2e-3 kT)
    assert abs(spin.mean + RATE / 2) < SPIN_SIGMAS * spin.sem, str(spin)
    assert spin.sem < SPIN_SE_MAX_REL * RATE / 2, str(spin)

    _, names, data = read_ave_chunk(tmp_path / "profile.txt")   # a profile per 1000 steps
    y = data[0, :, names.index("Coord1")] * SHEAR_L
    vx = data[:, :, names.index("vx")].mean(axis=0)
    slope, icept = np.polyfit(y, vx, 1)
    assert abs(slope - RATE) < PROFILE_TOL * RATE, slope
    # linear everywhere, including the layers at the periodic boundary (no kink)
    dev = np.abs(vx - (slope * y + icept)).max()
    print(f"MEASURED profile slope {slope:.4f} (rate {RATE}), max deviation {dev:.4f}"
          f" = {dev / (RATE * SHEAR_L):.2%} of rate*L; edge bins {vx[0]:.3f} {vx[-1]:.3f}")
    assert dev < PROFILE_TOL * RATE * SHEAR_L, (dev, vx[:2], vx[-2:])


@pytest.mark.parametrize("shear", [True, False], ids=["shear", "noshear"])
def test_restart_continues_exactly(build, tmp_path, shear):
    # Neighbor lists rebuilt every step and no atom sorting, so that the force sums
    # run in the same order in every variant (otherwise the rebuild at a restart
    # reorders them and chaos amplifies the round-off to ~1e-11 in 100 steps).
    deck = (sheared_solvent(build.plugin, "mvv/rot lambda 0.65", 100)
            .split("timestep")[0] + f"timestep {DT}\nthermo 50\n")
    deck = deck.replace("neigh_modify every 1 delay 0 check yes",
                        "neigh_modify every 1 delay 0 check no\natom_modify sort 0 0")
    deform = f"fix 2 all deform 1 xy erate {RATE} remap v\n"
    if not shear:
        deck = deck.replace(deform, "").replace("temp/deform", "temp")
    # one run of 200 steps
    run_deck(deck + dump_positions("final.dump", 200) + "run 200\n", tmp_path / "ref")
    ref = read_last_dump(tmp_path / "ref" / "final.dump")
    # 100 steps, a restart, and a new process for the other 100
    run_deck(deck + "run 100\nwrite_restart half.restart\n", tmp_path / "a")
    cont = f"""plugin load {build.plugin}
read_restart {tmp_path / 'a' / 'half.restart'}
comm_modify vel yes
neighbor 0.3 bin
neigh_modify every 1 delay 0 check no
atom_modify sort 0 0
fix 1 all mvv/rot lambda 0.65
{deform if shear else ""}timestep {DT}
thermo 50
""" + dump_positions("final.dump", 100) + "run 100\n"
    run_deck(cont, tmp_path / "b")
    # and two runs in one process
    run_deck(deck + "run 100\n" + dump_positions("final.dump", 100) + "run 100\n",
             tmp_path / "c")
    for variant in ("b", "c"):
        got = read_last_dump(tmp_path / variant / "final.dump")
        assert np.array_equal(got[:, 0], ref[:, 0])
        if not shear:
            assert np.array_equal(got, ref), variant    # bit for bit
            continue
        # Under shear fix deform recomputes the tilt from the new run's start, which
        # can differ in the last bit; positions still agree to 1e-12, velocities and
        # spins to 1e-12 of their thermal scale (sqrt(kT/m), sqrt(kT/I) ~ 6).
        print(f"\nMEASURED restart under shear ({variant}): dx {np.abs(got[:, 1:4] - ref[:, 1:4]).max():.1e}"
              f" dv {np.abs(got[:, 4:7] - ref[:, 4:7]).max():.1e}"
              f" dw {np.abs(got[:, 7:10] - ref[:, 7:10]).max():.1e}")
        assert np.abs(got[:, 1:4] - ref[:, 1:4]).max() < RESTART_X_TOL, variant
        for cols in (slice(4, 7), slice(7, 10)):
            scale = np.sqrt((ref[:, cols] ** 2).mean())
            assert np.abs(got[:, cols] - ref[:, cols]).max() < RESTART_V_REL_TOL * scale, variant


def test_sheared_suspension_spins_at_half_the_vorticity(build, tmp_path):
    # the calibrated set's suspension (8 colloids, L = 6) under Lees-Edwards shear: the mean
    # spin of the solvent and of the colloids is -rate/2, each within 4 of its block
    # standard errors (the measured spins: doc/calibration.md, "Measurements behind the test
    # tolerances"). With the error bound the test sees a spin error of about 28 % of
    # rate/2; spins that ignored the flow (0) or took the full vorticity (-rate) fail by 14 SE.
    # fix shardlow/rot takes the stiff colloid frictions at dt = 0.005; rate 1 heats the
    # suspension by 5 %, which leaves the mean spin alone (it is odd in the rate).
    rate, dt, L = 1.0, 0.005, 6.0
    deck = suspension(L=L, ncol=8, box="tilted") + f"""velocity all ramp vx 0 {rate * L} y 0 {L} sum yes units box
fix s all shardlow/rot
fix 1 all mvv/rot
fix 2 all deform 1 xy erate {rate} remap v
compute w all property/atom omegaz
compute wsol sol reduce ave c_w
compute wcol col reduce ave c_w
thermo_style custom step c_wsol c_wcol
timestep {dt}
thermo 20
run 400
run 4000
"""
    th = parse_thermo(run_deck(deck, tmp_path).stdout)[-1]
    spins = {g: block_average(th[f"c_w{g}"][1:], 10) for g in ("sol", "col")}
    print(f"\nMEASURED sheared suspension (rate {rate}, dt {dt}): mean spin solvent "
          f"{spins['sol']}, colloids {spins['col']} (-rate/2 = {-rate / 2})")
    for group, s in spins.items():
        assert abs(s.mean + rate / 2) < SUSPENSION_SPIN_SIGMAS * s.sem, (group, str(s))
        assert s.sem < SUSPENSION_SPIN_SE_MAX_REL * rate / 2, (group, str(s))


def test_no_shear_friction_leaves_spins_alone(build, tmp_path):
    # gammaS = 0 everywhere: the fix does no rotational work, so point particles (radius
    # 0, no moment of inertia) run, and the spins they start with persist exactly (a fix
    # that integrated them, dividing by I = 0, or changed them would show); the
    # velocities do evolve
    deck = f"""plugin load {build.plugin}
units lj
atom_style sphere
comm_modify vel yes
region box block 0 5 0 5 0 5
create_box 1 box
create_atoms 1 random 375 1 NULL
set type 1 diameter 0.0
set type 1 mass 1.0
velocity all create 1.0 4928 loop geom
variable wx atom 0.3*sin(id)
variable wy atom 0.2*cos(3*id)
variable wz atom -0.5+0.01*id
set group all omega v_wx v_wy v_wz
pair_style dpd/rot 1.0 1.0 7
pair_coeff 1 1 25.0 4.5 0.0 1.0
fix 1 all mvv/rot lambda 0.65
timestep 0.01
""" + dump_positions("start.dump", 100) + "run 0\nundump pos\n" + dump_positions("final.dump", 100) + "run 100\n"
    run_deck(deck, tmp_path)
    start, final = read_last_dump(tmp_path / "start.dump"), read_last_dump(tmp_path / "final.dump")
    assert np.abs(start[:, 7:10]).max() > 0.2          # the spins were set
    assert np.array_equal(final[:, 7:10], start[:, 7:10])
    assert np.all(np.isfinite(final)) and np.abs(final[:, 4:7] - start[:, 4:7]).max() > 0.1
