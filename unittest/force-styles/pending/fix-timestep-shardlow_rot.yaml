# fix shardlow/rot through LAMMPS's test_fix_timestep (issue 24).
# System: in.dpdrot_mol (real units), 30 polydisperse spheres of 5 types; the harness's
# lj/cut force field is replaced by pair dpd/rot (linear and exponential conservative
# forces, s = 0.25, 0.5, 1, 1.5, gammaS = 0 and > 0, cutoffs 1.0-1.5 A). With the fix
# defined the pair style computes only the conservative forces and the fix ("test")
# integrates every pair's friction and noise exactly; fix nve/sphere integrates the rest.
# Positions, velocities, torques and the fix's impulse virial after 8 steps are checked
# for a plain run and for a restart at step 4.
# Not applicable, and why:
#   r-RESPA - fix shardlow/rot (like fix shardlow) works only with run_style verlet, and the
#             harness has no skip key for the r-RESPA part of its "plain" test: the
#             post_command "run_style verlet" turns that part into a repeat of the verlet
#             run (it is set after the harness's "run_style respa"), so the verlet and
#             restart checks still run.
#   omp     - there is no fix shardlow/rot/omp; the harness's omp test requires one.
#   rmass   - the harness's per-atom-mass rerun needs an atom style without rmass; sphere
#             has rmass, so the harness skips it by itself.
---
lammps_version: ""
tags: ""
date_generated: ""
epsilon: 2e-13
skip_tests: omp
prerequisites: ! |
  atom full
  atom sphere
  pair dpd/rot
  fix shardlow/rot
pre_commands: ! ""
post_commands: ! |
  pair_style dpd/rot 300.0 1.2 13579
  pair_coeff * * 5.0 100.0 100.0 0.5
  pair_coeff 1 1 25.0 450.0 450.0 0.25 1.0
  pair_coeff 1 4 20.0 300.0 500.0 0.25 1.4 exp 3.0
  pair_coeff 4 4 40.0 50.0 50.0 0.25 1.5 exp 5.0
  pair_coeff 2 3 10.0 200.0 0.0 1.0 1.2
  pair_coeff 3 5 0.0 150.0 150.0 1.5 1.1
  fix test all shardlow/rot
  fix integrate all nve/sphere
  run_style verlet
input_file: in.dpdrot_mol
natoms: 30
