"""The stress of noncentral forces: computes pressure/rot and stress/rot/atom.

Exact identities on a small suspension of the shipped set with random spins (so that the
mean torques, and with them the antisymmetric virial A, are large), for both
integrators, newton on and off, 1 and 2 ranks, 2 OpenMP threads and hybrid/overlay:
the stock six components, the per-atom sum against the global virial, and angular
momentum (pair torques; the spin change of the Shardlow sweep). Then the physics: a
Lees-Edwards solvent, whose two shear components agree on average and give the shipped
viscosity."""

import numpy as np
import pytest

from dpdrot import block_average, parse_thermo, read_ave_time, read_last_dump, run_deck
from dpdrot.decks import overlay_pairs, solvent_box, suspension
from dpdrot.params import ETA_S, INERTIA_FACTOR, SHIPPED_SET, pair_lines, value
from dpdrot.rheology import lees_edwards_viscosity
from dpdrot.solvent import header as solvent_header

from conftest import REPO

DT = 0.001
STEPS = 3
# pxx pyy pzz pxy pxz pyz pyx pzx pzy: the transposed components 7-9 of 4-6, and the
# component of sum r x F (= -sum of the pair torques) that each difference is, with its sign
# round-off: the same terms summed in another grouping (per atom against global, the types'
# rows against the whole); in another order over the atoms (the per-atom sums, the
# antisymmetric parts); the angular momentum identity through spin differences of 3 steps
SUM_TOL, REORDERED_SUM_TOL, ANGULAR_MOMENTUM_TOL = 1e-12, 1e-10, 1e-9
# a part "carries stress": above round-off by far (the test can fail)
NONZERO = 1e-6
# set by hand: the antisymmetric part is at least 10 % of the component (a large signal)
ANTISYMMETRIC_MIN = 0.1
# Lees-Edwards solvent: p_xy and p_yx agree within 3 SE and 2 % of p_yx; eta within 3 SE
# of ETA_S (its own error a small fraction of this run's, doc/calibration.md); frozen spins:
# -<p_yx>/rate against RPF within 3 combined SE, and p_xy 10 SE off it (the test sees it)
STRESS_SIGMAS, XY_YX_REL_TOL = 3, 0.02
FROZEN_PXY_SIGMAS = 10

TRANSPOSED = {3: 6, 4: 7, 5: 8}
AXIS_SIGN = {3: (2, 1.0), 4: (1, -1.0), 5: (0, 1.0)}


def write_spun(path, **builder):
    """A suspension of the builder (L = 6) with its spins drawn at random (rms 3 per
    component), written once on one rank so that every variant starts identically."""
    run_deck(suspension(L=6, warmup=500, **builder) + """variable wx atom normal(0,3,11)
variable wy atom normal(0,3,12)
variable wz atom normal(0,3,13)
set group all omega v_wx v_wy v_wz
write_data spun.data nocoeff
""", path)
    return path / "spun.data"


@pytest.fixture(scope="module")
def spun_data(build, tmp_path_factory):
    """3 colloids in 616 solvent particles (L = 6), spins at random."""
    return write_spun(tmp_path_factory.mktemp("asym"), ncol=3)


def identity_deck(data, integrator, prefix="", pairs=""):
    """Both computes beside the stock ones, virial part only; thermo every step, the
    per-atom arrays dumped at the last step."""
    fixes = ("fix s all shardlow/rot\nfix 1 all mvv/rot\n" if integrator == "shardlow/rot"
             else "fix 1 all mvv/rot\n")
    cols9 = " ".join(f"c_sr[{k}]" for k in range(1, 10))
    cols6 = " ".join(f"c_sa[{k}]" for k in range(1, 7))
    pr = " ".join(f"c_pr[{k}]" for k in range(1, 10))
    p = " ".join(f"c_p[{k}]" for k in range(1, 7))
    return f"""{prefix}include {REPO}/examples/common/suspension_init.lmp
read_data {data}
include {SHIPPED_SET}
{pairs}{fixes}compute p all pressure NULL virial
compute pr all pressure/rot NULL virial
compute sa all stress/atom NULL virial
compute sr all stress/rot/atom NULL virial
compute pt all pressure/rot/types
compute tq all property/atom tqx tqy tqz
compute w all property/atom omegax omegay omegaz
variable lx atom {INERTIA_FACTOR}*mass*radius^2*c_w[1]
variable ly atom {INERTIA_FACTOR}*mass*radius^2*c_w[2]
variable lz atom {INERTIA_FACTOR}*mass*radius^2*c_w[3]
compute red all reduce sum c_tq[1] c_tq[2] c_tq[3] v_lx v_ly v_lz
thermo_style custom step vol {p} {pr} c_red[1] c_red[2] c_red[3] c_red[4] c_red[5] c_red[6]
thermo_modify format float %.17g norm no
thermo 1
timestep {DT}
dump d all custom {STEPS} atoms.dump id {cols9} {cols6}
dump_modify d sort id format float %.17g
run {STEPS}
"""


def check_identities(out, th, integrator):
    V = th["Volume"]
    p = np.stack([th[f"c_p[{k}]"] for k in range(1, 7)], axis=1)
    pr = np.stack([th[f"c_pr[{k}]"] for k in range(1, 10)], axis=1)
    torque = np.stack([th[f"c_red[{k}]"] for k in (1, 2, 3)], axis=1)
    spin = np.stack([th[f"c_red[{k}]"] for k in (4, 5, 6)], axis=1)
    scale = np.abs(pr).max()
    # the stored six: compute pressure's, computed by it
    assert np.array_equal(pr[:, :6], p), (pr[:, :6], p)

    # per atom: the stock six columns, and the sum of all nine = -V times the global ones
    atoms = read_last_dump(out / "atoms.dump")
    s9, s6 = atoms[:, 1:10], atoms[:, 10:16]
    assert np.array_equal(s9[:, :6], s6)
    total = s9.sum(axis=0)
    sum_err = np.abs(total + V[-1] * pr[-1]).max() / (V[-1] * scale)
    assert sum_err < SUM_TOL, (total, -V[-1] * pr[-1])

    # angular momentum: A_ab V = (p_ab - p_ba) V / nktv2p (lj: 1) is a component of
    # sum r x F over pairs. Pair forces: minus the total pair torque. The sweep of fix
    # shardlow/rot: its impulses J change the spins by -sum r x J, and its A is
    # sum r x J / dt (the pair style's conservative forces exert no torque).
    worst = 0.0
    for ab, ba in TRANSPOSED.items():
        axis, sign = AXIS_SIGN[ab]
        A = (pr[:, ab] - pr[:, ba]) * V
        if integrator == "shardlow/rot":
            lhs, rhs = sign * A[1:] * DT, -np.diff(spin[:, axis])
            assert np.abs(torque[:, axis]).max() == 0.0
        else:
            lhs, rhs = sign * A, -torque[:, axis]
        # the antisymmetric part is large here: the test can fail
        assert np.abs(pr[:, ab] - pr[:, ba]).max() > ANTISYMMETRIC_MIN * np.abs(pr[:, ab]).max()
        worst = max(worst, np.abs(lhs - rhs).max() / np.abs(rhs).max())
    assert worst < ANGULAR_MOMENTUM_TOL, worst
    return sum_err, worst


VARIANTS = [(integ, newton, nprocs) for integ in ("mvv/rot", "shardlow/rot")
            for newton in ("on", "off") for nprocs in (1, 2)]


@pytest.mark.parametrize("integrator,newton,nprocs", VARIANTS,
                         ids=[f"{i.split('/')[0]}-newton_{n}-{p}rank" for i, n, p in VARIANTS])
def test_exact_identities(build, tmp_path, spun_data, integrator, newton, nprocs):
    proc = run_deck(identity_deck(spun_data, integrator, prefix=f"newton {newton}\n"), tmp_path,
                    nprocs=nprocs)
    sum_err, worst = check_identities(tmp_path, parse_thermo(proc.stdout)[-1], integrator)
    print(f"\nMEASURED {integrator} newton {newton} {nprocs} rank(s): per-atom sum vs global "
          f"{sum_err:.1e}, angular momentum identity {worst:.1e} (relative)")


@pytest.mark.parametrize("variant", ["omp", "hybrid/overlay"])
def test_exact_identities_omp_and_hybrid(build, tmp_path, spun_data, variant):
    # dpd/rot/omp on 2 threads (thread-local A, reduced); dpd/rot found under hybrid/overlay
    args = ["-sf", "omp", "-pk", "omp", "2"] if variant == "omp" else []
    pairs = overlay_pairs(pair_lines(SHIPPED_SET)) if variant == "hybrid/overlay" else ""
    proc = run_deck(identity_deck(spun_data, "mvv/rot", pairs=pairs), tmp_path, args=args)
    if variant == "omp":
        assert "dpd/rot/omp" in proc.stdout
    check_identities(tmp_path, parse_thermo(proc.stdout)[-1], "mvv/rot")


@pytest.mark.parametrize("integrator", ["mvv/rot", "shardlow/rot"])
def test_trajectory_unchanged_by_the_request(build, tmp_path, spun_data, integrator):
    # the trajectory with the computes (A tallied every step, per atom and per type pair
    # too) is the one
    # without (virial every step there too: the default thermo prints the pressure)
    deck = identity_deck(spun_data, integrator)
    plain = "\n".join(l for l in deck.splitlines() if not l.startswith(("compute", "variable",
                      "thermo_style", "dump"))) + "\n"
    final = "write_dump all custom final.dump id x y z vx vy vz omegax omegay omegaz fx fy fz " \
            "modify sort id format float %.17g\n"
    run_deck(deck + final, tmp_path / "with")
    run_deck(plain + final, tmp_path / "without")
    with_ = np.loadtxt(tmp_path / "with" / "final.dump", skiprows=9)
    without = np.loadtxt(tmp_path / "without" / "final.dump", skiprows=9)
    assert np.array_equal(with_, without)


def test_without_dpd_rot_warns_and_equals_stock(build, tmp_path):
    deck = solvent_box(build.plugin, L=6.0) + """pair_style dpd 1.0 1.0 3
pair_coeff 1 1 25 4.5
compute p all pressure NULL virial
compute pr all pressure/rot NULL virial
thermo_style custom step c_p[4] c_pr[4] c_pr[7]
thermo_modify format float %.17g
run 0
"""
    proc = run_deck(deck, tmp_path)
    assert "WARNING: Compute pressure/rot: no pair style dpd/rot" in proc.stdout
    th = parse_thermo(proc.stdout)[-1]
    assert th["c_pr[4]"][0] == th["c_p[4]"][0] == th["c_pr[7]"][0] != 0.0


def test_lees_edwards_solvent_shear_stress(build, tmp_path):
    """The shipped solvent (density 3, gammaS > 0) under Lees-Edwards shear at the
    production step (fix shardlow/rot + mvv/rot): the mean torque vanishes, so <p_xy> and
    <p_yx> agree, and eta = -<p_yx> / rate is the reverse-Poiseuille viscosity ETA_S.
    L = 8 for 70 time units, stress sampled every step (10-step means, 20 blocks)."""
    L, rate, dt = 8, 0.5, value("dt_production")
    equil, steps, every = round(5 / dt), round(70 / dt), 10
    deck = solvent_header(build.plugin, L, rate) + f"""fix 0 all shardlow/rot
fix 1 all mvv/rot
fix 2 all deform 1 xy erate {rate} remap v
compute td all temp/deform
compute pr all pressure/rot td
timestep {dt}
thermo 1000
run {equil}
fix ave all ave/time 1 {every} {every} c_pr[4] c_pr[7] file stress.txt
run {steps}
"""
    run_deck(deck, tmp_path)
    _, data = read_ave_time(tmp_path / "stress.txt")
    pxy, pyx = data[:, 1], data[:, 2]
    assert len(pxy) == steps // every
    sxy, syx, diff = block_average(pxy), block_average(pyx), block_average(pxy - pyx)
    eta, eta_se = lees_edwards_viscosity(pyx, rate)
    eta_xy, eta_xy_se = lees_edwards_viscosity(pxy, rate)
    print(f"\nMEASURED Lees-Edwards solvent L = {L}, rate {rate}, dt {dt}, {steps * dt:g} time "
          f"units: <p_xy> = {sxy}, <p_yx> = {syx}, <p_xy - p_yx> = {diff}; "
          f"eta = -<p_yx>/rate = {eta:.4g} +- {eta_se:.2g} (-<p_xy>/rate = {eta_xy:.4g} +- "
          f"{eta_xy_se:.2g}), ETA_S = {ETA_S}")
    # the two shear components: equal on average (their difference is minus the mean torque
    # per volume, a time derivative of the spin angular momentum)
    assert abs(diff.mean) < STRESS_SIGMAS * diff.sem, diff
    assert abs(diff.mean) < XY_YX_REL_TOL * abs(syx.mean)
    # the momentum flux gives the shipped viscosity (whose own error, doc/calibration.md,
    # is a small fraction of this run's)
    assert abs(eta - ETA_S) < STRESS_SIGMAS * eta_se, (eta, eta_se)


def test_frozen_spins_momentum_flux_is_the_profile_viscosity(build, tmp_path):
    """The shipped solvent with every spin held at zero (mvv/rot nospin all), where the
    mean torque does not vanish: LAMMPS's p_xy misses most of the stress (doc/calibration.md:
    0.82 against 6.86), while -<p_yx>/rate, the x-momentum flux across planes of constant y,
    must give the viscosity that an independent measurement, the velocity profile of
    reverse Poiseuille flow of the same fluid, gives. Both at L = 8, dt 0.005."""
    from dpdrot.solvent import rpf
    L, rate, dt, integrator = 8, 0.5, 0.005, "mvv/rot nospin all"
    _, _, eta_rpf, eta_rpf_se = rpf(build, tmp_path / "rpf", L, round(60 / dt), integrator,
                                    0.3, dt)
    deck = solvent_header(build.plugin, L, rate) + f"""fix 1 all {integrator}
fix 2 all deform 1 xy erate {rate} remap v
compute td all temp/deform
compute pr all pressure/rot td
timestep {dt}
run {round(5 / dt)}
fix ave all ave/time 1 10 10 c_pr[4] c_pr[7] file stress.txt
run {round(40 / dt)}
"""
    run_deck(deck, tmp_path / "le")
    _, data = read_ave_time(tmp_path / "le" / "stress.txt")
    eta_xy, eta_xy_se = lees_edwards_viscosity(data[:, 1], rate)
    eta_yx, eta_yx_se = lees_edwards_viscosity(data[:, 2], rate)
    se = np.hypot(eta_yx_se, eta_rpf_se)
    print(f"\nMEASURED frozen spins, L = {L}, dt {dt}: RPF eta = {eta_rpf:.4g} +- {eta_rpf_se:.2g};"
          f" Lees-Edwards -<p_yx>/rate = {eta_yx:.4g} +- {eta_yx_se:.2g}, -<p_xy>/rate = "
          f"{eta_xy:.4g} +- {eta_xy_se:.2g}")
    assert abs(eta_yx - eta_rpf) < STRESS_SIGMAS * se, (eta_yx, eta_rpf, se)
    # and the stored component is far from it: the test sees the difference
    assert eta_yx - eta_xy > FROZEN_PXY_SIGMAS * np.hypot(eta_yx_se, eta_xy_se)


@pytest.fixture(scope="module")
def dense_data(build, tmp_path_factory):
    """phi = 0.35 in L = 6 (13 colloids): every type pair within range, spins at random."""
    return write_spun(tmp_path_factory.mktemp("dense"), phi=0.35)


TYPE_VARIANTS = [("mvv/rot", 1, ""), ("shardlow/rot", 1, ""), ("shardlow/rot", 2, ""),
                 ("mvv/rot", 1, "omp"), ("mvv/rot", 1, "newton off"),
                 ("shardlow/rot", 1, "no cs shear"), ("mvv/rot", 1, "no cs shear")]


@pytest.mark.parametrize("integrator,nprocs,variant", TYPE_VARIANTS,
                         ids=[f"{i.split('/')[0]}-{n}rank{'-' + v.replace(' ', '_') if v else ''}"
                              for i, n, v in TYPE_VARIANTS])
def test_type_pair_virial_sums_to_the_parts(build, tmp_path, dense_data, integrator, nprocs,
                                             variant):
    """compute pressure/rot/types: its rows (11, 12, 22) summed give compute pressure/rot
    NULL pair (columns 1-9) and NULL fix (10-18); the per-atom stress summed over each
    type gives its own pairs plus half of the mixed ones (an independent split). The
    noncentral parts (19-36) carry the whole antisymmetric virial, vanish for the
    conservative forces and for gammaS = 0, and not otherwise."""
    fixes = ("fix s all shardlow/rot\nfix 1 all mvv/rot\n" if integrator == "shardlow/rot"
             else "fix 1 all mvv/rot\n")
    cols = " ".join(f"c_pt[{r}][{k}]" for r in (1, 2, 3) for k in range(1, 37))
    parts = " ".join(f"c_{c}[{k}]" for c in ("pp", "pf") for k in range(1, 10))
    atom_sums = " ".join(f"c_s{t}[{k}]" for t in ("sol", "col") for k in range(1, 10))
    deck = f"""{'newton off' if variant == 'newton off' else ''}
include {REPO}/examples/common/suspension_init.lmp
read_data {dense_data}
include {SHIPPED_SET}
{'pair_coeff 1 2 350 500 0 0.25 1.33 exp 3' if variant == 'no cs shear' else ''}
group sol type 1
group col type 2
{fixes}compute pp all pressure/rot NULL pair
compute pf all pressure/rot NULL fix
compute pt all pressure/rot/types
compute sr all stress/rot/atom NULL virial
compute ssol sol reduce sum c_sr[*]
compute scol col reduce sum c_sr[*]
thermo_style custom step vol {cols} {parts} {atom_sums}
thermo_modify format float %.17g norm no
thermo 1
timestep {DT}
run {STEPS}
"""
    args = ["-sf", "omp", "-pk", "omp", "2"] if variant == "omp" else []
    th = parse_thermo(run_deck(deck, tmp_path, nprocs=nprocs, args=args).stdout)[-1]
    V = th["Volume"][:, None]
    row = {r: np.stack([th[f"c_pt[{r}][{k}]"] for k in range(1, 37)], axis=1) for r in (1, 2, 3)}
    pair = np.stack([th[f"c_pp[{k}]"] for k in range(1, 10)], axis=1)
    fix = np.stack([th[f"c_pf[{k}]"] for k in range(1, 10)], axis=1)
    total = row[1] + row[2] + row[3]
    scale = np.abs(pair).max() + np.abs(fix).max()
    assert np.abs(total[:, :9] - pair).max() < SUM_TOL * scale
    assert np.abs(total[:, 9:18] - fix).max() < SUM_TOL * scale
    shardlow = integrator == "shardlow/rot"
    for r in (1, 2, 3):
        whole, normal = row[r][:, :18], row[r][:, 18:]
        # every type pair carries stress here (the test can fail), the fix only with shardlow
        assert np.abs(whole[:, :9]).max() > NONZERO * scale, r
        assert (np.abs(whole[:, 9:]).max() > NONZERO * scale) == shardlow
        # a central force has a symmetric virial: the antisymmetric part is all noncentral
        for source in (0, 9):       # the pair style's columns, the fix's
            def anti(block):
                return block[:, source + 3:source + 6] - block[:, source + 6:source + 9]
            assert np.abs(anti(whole) - anti(normal)).max() < REORDERED_SUM_TOL * scale, (r, source)
        # conservative forces are central (pair columns under shardlow); gammaS = 0 leaves
        # no noncentral force between its types
        sheared = not (variant == "no cs shear" and r == 2)
        if shardlow:
            assert np.abs(normal[:, :9]).max() < SUM_TOL * scale, r
            assert (np.abs(normal[:, 9:]).max() > NONZERO * scale) == sheared, r
        else:
            assert (np.abs(normal[:, :9]).max() > NONZERO * scale) == sheared, r
    # the per-atom sums: -(sum over type-1 atoms) / V = ss + cs / 2, type 2: cc + cs / 2
    per = {r: row[r][:, :9] + row[r][:, 9:18] for r in (1, 2, 3)}
    sol = -np.stack([th[f"c_ssol[{k}]"] for k in range(1, 10)], axis=1) / V
    col = -np.stack([th[f"c_scol[{k}]"] for k in range(1, 10)], axis=1) / V
    assert np.abs(sol - (per[1] + per[2] / 2)).max() < REORDERED_SUM_TOL * scale, sol
    assert np.abs(col - (per[3] + per[2] / 2)).max() < REORDERED_SUM_TOL * scale
