"""pair_style exp/colloid: force law, conservation, equivalence with the fused
dpd/rot ... exp b path, and input errors."""


import numpy as np
import pytest

from dpdrot import parse_thermo, read_last_dump, read_pair_table, run_deck
from dpdrot.decks import MIXTURE_PAIRS, MIXTURE_PAIRS_OVERLAY, dump_positions, mixture

A, B, RC = 30.0, 3.0, 1.6
# round-off: the tabulated law, F and E at rc, fix adapt's half a; a sum repeated in another
# grouping or order (fused against overlay, threads); the pressure's virial sums more terms
ROUNDOFF = 1e-12
REORDERED_TOL, PRESSURE_REL_TOL = 1e-10, 1e-8
# central differences of E on the 2001-point grid, and F(0) from the first point at
# r = 1e-6: both to 1e-5 of a
GRADIENT_TOL = 1e-5
# the third law: the total force of a random configuration vanishes to round-off; NVE at
# dt 0.0025 conserves the energy per particle to 5e-5 kT over 20 000 steps (3e-5
# measured, 8e-5 at dt 0.005)
NET_FORCE_MAX, ENERGY_DRIFT_MAX = 1e-9, 5e-5


def atomic_box(plugin, n=400, L=8.0, style="atomic"):
    mass = "mass * 1.0" if style == "atomic" else "set group all mass 1.0"
    return f"""plugin load {plugin}
units lj
atom_style {style}
region box block 0 {L} 0 {L} 0 {L}
create_box 2 box
create_atoms 1 random {n} 4242 NULL
create_atoms 2 random {n // 10} 4343 NULL
{mass}
velocity all create 1.0 87287 loop geom
neighbor 0.3 bin
neigh_modify every 1 delay 0 check yes
"""


def test_pair_write_force_is_minus_energy_gradient(build, tmp_path):
    deck = atomic_box(build.plugin) + f"""pair_style exp/colloid {RC}
pair_coeff * * {A} {B}
pair_write 1 2 2001 r 1e-6 {RC} table.txt EXP
"""
    run_deck(deck, tmp_path)
    r, e, f = read_pair_table(tmp_path / "table.txt", "EXP")
    expect_f = A / (1 - np.exp(-B)) * (np.exp(-B * r / RC) - np.exp(-B))
    assert np.allclose(f, expect_f, rtol=ROUNDOFF, atol=ROUNDOFF)
    # central differences of the energy on the uniform grid
    h = r[1] - r[0]
    fd = -(e[2:] - e[:-2]) / (2 * h)
    assert np.abs(fd - f[1:-1]).max() < GRADIENT_TOL * A
    assert f[0] == pytest.approx(A, rel=GRADIENT_TOL)     # F(0) = a
    assert abs(f[-1]) < ROUNDOFF and abs(e[-1]) < ROUNDOFF    # F(rc) = E(rc) = 0


def test_third_law_and_energy_conservation(build, tmp_path):
    # random configuration: the total force vanishes; then NVE (no thermostat): after
    # the overlaps of the random start have relaxed, velocity Verlet conserves the total
    # energy (its error scales as dt^2)
    deck = atomic_box(build.plugin) + f"""pair_style exp/colloid {RC}
pair_coeff * * {A} {B}
compute fsum all reduce sum fx fy fz
variable fabs equal sqrt(c_fsum[1]^2+c_fsum[2]^2+c_fsum[3]^2)
variable etot equal etotal
thermo_style custom step v_fabs pe ke etotal
thermo_modify format float %.15g norm yes
run 0
fix 1 all nve
timestep 0.0025
thermo 100
run 2000
run 20000
"""
    runs = parse_thermo(run_deck(deck, tmp_path).stdout)
    assert runs[0]["PotEng"][0] > 1.0     # the random start has real overlaps
    assert runs[0]["v_fabs"][0] < NET_FORCE_MAX
    nve = runs[-1]
    drift = np.abs(nve["TotEng"] - nve["TotEng"][0]).max()
    print(f"\nMEASURED exp/colloid NVE energy drift per particle, dt=0.0025, 20000 steps: {drift:.2e}")
    assert drift < ENERGY_DRIFT_MAX, drift
    assert np.ptp(nve["PotEng"]) > 0.01    # energy does flow between kinetic and potential
    assert nve["v_fabs"].max() < NET_FORCE_MAX


@pytest.mark.parametrize("nprocs", [1, 2])
def test_overlay_equals_fused(build, tmp_path, nprocs):
    tail = ("fix 1 all nve/sphere\ntimestep 0.0002\nthermo_style custom step pe press\n"
            "thermo_modify format float %.15g\nthermo 50\n" + dump_positions("final.dump", 100)
            + "run 100\n")
    out = {}
    for name, pairs in (("fused", MIXTURE_PAIRS), ("overlay", MIXTURE_PAIRS_OVERLAY)):
        proc = run_deck(mixture(pairs=pairs) + tail, tmp_path / name, nprocs=nprocs)
        out[name] = (read_last_dump(tmp_path / name / "final.dump"),
                     parse_thermo(proc.stdout)[-1])
    (xf, tf), (xo, to) = out["fused"], out["overlay"]
    print(f"\nMEASURED fused vs overlay on {nprocs} rank(s): max dx {np.abs(xf[:, 1:4] - xo[:, 1:4]).max():.1e}")
    assert np.abs(xf[:, 1:4] - xo[:, 1:4]).max() < REORDERED_TOL
    assert np.allclose(tf["PotEng"], to["PotEng"], rtol=REORDERED_TOL)
    assert np.allclose(tf["Press"], to["Press"], rtol=PRESSURE_REL_TOL)


def test_omp_and_fix_adapt(build, tmp_path):
    deck = atomic_box(build.plugin) + f"""pair_style exp/colloid {RC}
pair_coeff * * {A} {B}
fix 1 all nve
timestep 0.0025
thermo_style custom step pe press
thermo_modify format float %.15g
""" + dump_positions("final.dump", 200).replace("omegax omegay omegaz", "") + "run 200\n"
    run_deck(deck, tmp_path / "serial")
    run_deck(deck, tmp_path / "omp", args=["-sf", "omp", "-pk", "omp", "2"])
    a = read_last_dump(tmp_path / "serial" / "final.dump")
    b = read_last_dump(tmp_path / "omp" / "final.dump")
    assert np.abs(a - b).max() < REORDERED_TOL
    adapt = atomic_box(build.plugin) + f"""pair_style exp/colloid {RC}
pair_coeff * * {A} {B}
variable half equal {A / 2}
run 0
fix ad all adapt 1 pair exp/colloid a * * v_half
run 0
"""
    runs = parse_thermo(run_deck(adapt, tmp_path / "adapt").stdout)
    assert runs[-1]["E_pair"][0] == pytest.approx(runs[0]["E_pair"][0] / 2, rel=ROUNDOFF)
