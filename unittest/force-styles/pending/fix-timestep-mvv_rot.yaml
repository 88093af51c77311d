# fix mvv/rot through LAMMPS's test_fix_timestep (issue 24).
# System: in.dpdrot_mol (real units), 30 polydisperse spheres of 5 types; the harness's
# lj/cut force field is replaced by pair dpd/rot (linear and exponential conservative
# forces, s = 0.25, 0.5, 1, 1.5, gammaS = 0 and > 0, cutoffs 1.0-1.5 A) and the fix
# integrates positions, velocities and spins; positions, velocities and torques after
# 8 steps are checked for a plain run and for a restart at step 4.
# Not applicable, and why:
#   r-RESPA - fix mvv/rot is a single-level integrator (no *_respa methods; r-RESPA has no
#             meaning for DPD's velocity-dependent forces), and the harness has no skip key
#             for the r-RESPA part of its "plain" test: the post_command "run_style verlet"
#             turns that part into a repeat of the verlet run (it is set after the harness's
#             "run_style respa"), so the verlet and restart checks still run.
#   omp     - there is no fix mvv/rot/omp; the harness's omp test requires one.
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
  fix mvv/rot
pre_commands: ! ""
post_commands: ! |
  pair_style dpd/rot 300.0 1.2 24680
  pair_coeff * * 5.0 100.0 100.0 0.5
  pair_coeff 1 1 25.0 450.0 450.0 0.25 1.0
  pair_coeff 1 4 20.0 300.0 500.0 0.25 1.4 exp 3.0
  pair_coeff 4 4 40.0 50.0 50.0 0.25 1.5 exp 5.0
  pair_coeff 2 3 10.0 200.0 0.0 1.0 1.2
  pair_coeff 3 5 0.0 150.0 150.0 1.5 1.1
  fix test all mvv/rot
  run_style verlet
input_file: in.dpdrot_mol
natoms: 30
