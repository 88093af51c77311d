"""Empirical zero-shear relative viscosities of hard-sphere suspensions (the paper's
eqs 14-17, maximum packing phi_m = 0.65) and the Lees-Edwards viscosity estimate."""

import numpy as np

from .stats import block_average

PHI_M = 0.65


def batchelor(phi):
    phi = np.asarray(phi, dtype=float)
    return 1 + 2.5 * phi + 6.2 * phi**2


def eilers(phi, phi_m=PHI_M):
    phi = np.asarray(phi, dtype=float)
    return (1 + 1.25 * phi / (1 - phi / phi_m)) ** 2


def krieger_dougherty(phi, phi_m=PHI_M):
    phi = np.asarray(phi, dtype=float)
    return (1 - phi / phi_m) ** (-2.5 * phi_m)


def bicerano(phi, phi_m=PHI_M):
    x = np.asarray(phi, dtype=float) / phi_m
    return (1 - x) ** -2 * (1 - 0.4 * x + 0.34 * x**2)


EMPIRICAL = {"Batchelor": batchelor, "Eilers": eilers, "Krieger-Dougherty": krieger_dougherty,
             "Bicerano": bicerano}


def lees_edwards_viscosity(pxy, shear_rate, nblocks=20):
    """eta = -<P_xy> / shear rate (LAMMPS's pressure is minus the stress) with its block
    standard error, from a series of P_xy samples (a Lees-Edwards run's c_p[4] thermo column
    or fix ave/time output, see decks.lees_edwards). The one Lees-Edwards viscosity of the
    package. LAMMPS's xy component is sum r_x F_y: it is the momentum flux only when the
    pair virial is symmetric on average (spins free); compute pressure/rot's 7th component
    p_yx (sum r_y F_x) is the momentum flux always."""
    s = block_average(-np.asarray(pxy, dtype=float) / shear_rate, nblocks)
    return s.mean, s.sem
