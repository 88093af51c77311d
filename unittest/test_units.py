"""Units: as in stock pair_style dpd, pair_style dpd/rot's T is a temperature in the unit
system's temperature units and kT = boltz T, for the pair style's noise and for the exact
pair update of fix shardlow/rot (which also converts impulses to velocities with ftm2v).
In `units lj` boltz = ftm2v = 1 and the two readings agree; in `units real` a solvent at
T = 300 must equilibrate to 300 K, translationally and rotationally, with both integrators."""

import pytest

from dpdrot import block_average, parse_thermo, run_deck

# LAMMPS's units real: boltz (kcal/mol/K) and mvv2e (g/mol (A/fs)^2 to kcal/mol)
BOLTZ = 0.0019872067
MVV2E = 48.88821291**2
T = 300.0
# the statistics resolve 1 % (4 SE with SE < 0.25 %): a wrong kT or a missing ftm2v is off by
# orders of magnitude, the time-step error at this dt is smaller (set by hand)
SIGMAS, SE_MAX_REL = 4, 0.0025

# the shipped solvent in DPD units (rc = 1, m = 1, kT = 1: a = 25, gamma = 4.5, s = 0.25,
# R = 0.27, density 3) with rc = 10 A, m = 100 g/mol and kT = boltz * 300 K
RC, MASS = 10.0, 100.0
KT = BOLTZ * T
TAU = RC * (MASS * MVV2E / KT) ** 0.5        # fs: the DPD time unit rc sqrt(m / kT)
A = 25.0 * KT / RC                           # kcal/mol/A
GAMMA = 4.5 * KT * TAU / RC**2               # kcal/mol/A per A/fs
L = 5 * RC
DT = 0.004 * TAU                             # 25 fs

INTEGRATORS = {
    "mvv/rot": "fix 1 all mvv/rot\n",
    "shardlow/rot": "fix 0 all shardlow/rot\nfix 1 all nve/sphere\n",
}


@pytest.mark.parametrize("integrator", INTEGRATORS)
def test_real_units_solvent_equilibrates_to_T(build, tmp_path, integrator):
    equil, steps = int(5 * TAU / DT), int(100 * TAU / DT)
    deck = f"""plugin load {build.plugin}
units real
atom_style sphere
comm_modify vel yes
region box block 0 {L} 0 {L} 0 {L}
create_box 1 box
create_atoms 1 random {int(3 * (L / RC)**3)} 8191 NULL
set type 1 diameter {0.54 * RC}
set type 1 mass {MASS}
velocity all create {T} 4928 loop geom
neighbor {0.3 * RC} bin
neigh_modify every 1 delay 0 check yes
pair_style dpd/rot {T} {RC} 34387
pair_coeff 1 1 {A:.10g} {GAMMA:.10g} {GAMMA:.10g} 0.25
{INTEGRATORS[integrator]}compute rot all temp/sphere dof rotate
thermo_style custom step temp c_rot
timestep {DT:.10g}
run {equil}
thermo 20
run {steps}
"""
    th = parse_thermo(run_deck(deck, tmp_path).stdout)[-1]
    # blocks of 10 time units, far beyond the velocity and spin correlation times
    stats = {"translational": block_average(th["Temp"][1:], 10),
             "rotational": block_average(th["c_rot"][1:], 10)}
    print(f"\nMEASURED units real, {integrator}, T = {T}:",
          {k: str(v) for k, v in stats.items()})
    for name, stat in stats.items():
        assert stat.sem < SE_MAX_REL * T, (name, str(stat))
        assert abs(stat.mean - T) < SIGMAS * stat.sem, (name, str(stat))
