"""The suspension-balance model of the reverse-Poiseuille channel (dpdrot.migration_model,
no LAMMPS): its two limits (uniform as Pe -> 0, the non-Brownian profile as Pe -> infinity,
the latter computed here independently), the mean, the balance it solves, the direction of
migration and its growth with Pe."""

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.optimize import brentq

from dpdrot.migration_model import (FRANK2003, centre_edge_ratio, non_brownian_profile,
                                    solve_channel, suspension_balance_profile)

P = FRANK2003

# "measured": the deviations of the solutions these tests check
# set by hand: phi and the centre/edge ratio leave uniform at O(Pe) (measured <= 5e-5 at 1e-3)
UNIFORM_TOL = 1e-3
# two bisections of the same balance, and its residual relative to its mean: round-off
# (measured 9e-16 and 2e-15)
ROUND_OFF = 1e-9
# ~2x the largest deviation at Pe 1e4 (measured 7e-4 at phi 0.1, 5e-4 at 0.26, 2e-4 at 0.5)
NON_BROWNIAN_TOL = 1.5e-3
APPROACH_RATIO = 0.5            # set by hand: Pe 1e4 at most half as far as Pe 1e3 (monotone)
# set by hand: adaptive quadrature of the bisected phi(s) (measured 4e-10 at Pe 1e4)
QUAD_MEAN_TOL = 1e-6
# the panel quadrature the solver fits phi_c to, solved to round-off (measured 4e-16)
PANEL_MEAN_TOL = 1e-10
# set by hand: quad (epsrel 1e-10) of the solution's shear rate (measured 5e-15)
VMAX_REL_TOL = 1e-7
# set by hand: Pe scale and bluntness leave uniform's at O(Pe) (measured 8e-6, 4e-6 at 1e-3)
SMALL_PE_TOL = 1e-4
# set by hand: the centre/edge ratio at Pe 0.01 is 1 + O(Pe) (measured 1 + 5e-4 at phi 0.5)
SMALL_PE_RATIO_MAX = 1.001
CS_PHI_MAX = 0.494              # Carnahan-Starling's range: below freezing
# phi(s) depends on s only through |1 - 2 s|: the edges agree to round-off (measured 0)
SYMMETRY_TOL = 1e-14


def ratio_independent(phi):
    """eta_n / eta_r of Morris & Boulay (1999), written out again from the constants."""
    x = phi / P.phi_m
    eta_n = P.K_n * x**2 / (1 - x) ** 2
    eta_r = 1 + 2.5 * phi / (1 - x) + P.K_s * x**2 / (1 - x) ** 2
    return eta_n / eta_r


def non_brownian_independent(phi_bulk, s):
    """phi(s) of eta_n(phi) |tau| / eta_r(phi) = k, |tau| proportional to t = |1 - 2 s|,
    pointwise by brentq; phi = phi_m where k / t exceeds the ratio's supremum K_n / K_s.
    k from the mean, which is int_0^phi_m min(1, k / ratio(p)) dp (the area under phi(t)
    over t in [0, 1], counted in phi: phi(t) > p on t < k / ratio(p)) = p1 + int_p1^phi_m
    k / ratio(p) dp, p1 = phi(t = 1) (ratio(p1) = k)."""
    top = P.K_n / P.K_s

    def mean(k):
        p1 = brentq(lambda p: ratio_independent(p) - k, 0.0, P.phi_m * (1 - 1e-15), xtol=1e-15)
        return p1 + quad(lambda p: k / ratio_independent(p), p1, P.phi_m,
                         epsabs=1e-14, epsrel=1e-13, limit=200)[0]

    k = brentq(lambda k: mean(k) - phi_bulk, 1e-12, ratio_independent(phi_bulk), xtol=1e-15)
    out = []
    for t in np.abs(1 - 2 * np.asarray(s)):
        if t == 0 or k / t >= top:
            out.append(P.phi_m)
        else:
            out.append(brentq(lambda p: ratio_independent(p) - k / t, 0.0,
                              P.phi_m * (1 - 1e-15), xtol=1e-15))
    return np.array(out)


@pytest.mark.parametrize("phi_bulk", [0.26, 0.5])
def test_uniform_as_pe_vanishes(phi_bulk):
    """Pe = 1e-3: the profile is uniform within 1e-3 (it is within ~2e-5), and the
    centre/edge ratio is 1 within 1e-3."""
    s, phi = suspension_balance_profile(phi_bulk, 1e-3)
    assert np.max(np.abs(phi - phi_bulk)) < UNIFORM_TOL
    assert abs(centre_edge_ratio(s, phi) - 1) < UNIFORM_TOL
    assert abs(solve_channel(phi_bulk, 1e-3).centre_edge_ratio() - 1) < UNIFORM_TOL
    # Pe = 0 exactly is the uniform profile
    assert np.all(suspension_balance_profile(phi_bulk, 0.0)[1] == phi_bulk)


@pytest.mark.parametrize("phi_bulk", [0.1, 0.26, 0.5])
def test_non_brownian_limit_at_large_pe(phi_bulk):
    """Pe = 1e4 against the non-Brownian profile (computed above, independently of the
    module) away from the centreline, |s - 1/2| >= 0.1: within 1.5e-3 (measured: 7e-4 at
    phi 0.1, 5e-4 at 0.26, 2e-4 at 0.5); the approach is monotone (Pe 1e3 is further). The
    module's own non_brownian_profile equals the independent one."""
    s = np.linspace(0, 1, 101)
    reference = non_brownian_independent(phi_bulk, s)
    assert np.max(np.abs(non_brownian_profile(phi_bulk, n=101)[1] - reference)) < ROUND_OFF
    away = np.abs(s - 0.5) >= 0.1
    dev = {pe: np.max(np.abs(suspension_balance_profile(phi_bulk, pe, n=101)[1]
                             - reference)[away]) for pe in (1e3, 1e4)}
    assert dev[1e4] < NON_BROWNIAN_TOL, dev
    assert dev[1e4] < APPROACH_RATIO * dev[1e3], dev
    # on the centreline (phi_m in the limit) the osmotic term keeps phi below phi_m,
    # closer to it as Pe grows
    centre = [solve_channel(phi_bulk, pe).phi_c for pe in (1e3, 1e4)]
    assert phi_bulk < centre[0] < centre[1] < P.phi_m


@pytest.mark.parametrize("phi_bulk,pe", [(0.26, 1.2), (0.26, 129), (0.26, 1e4), (0.5, 12.6),
                                          (0.1, 0.1)])
def test_mean_is_bulk(phi_bulk, pe):
    """The mean of phi over the half-channel, by adaptive quadrature of the solution,
    equals phi_bulk within 1e-6."""
    sol = solve_channel(phi_bulk, pe)
    breaks = [0.5 - 10.0**-k for k in range(1, 6)]
    mean = 2 * quad(lambda s: float(sol.phi(s)), 0, 0.5, points=breaks, limit=500,
                    epsabs=1e-12, epsrel=1e-12)[0]
    assert abs(mean - phi_bulk) < QUAD_MEAN_TOL
    assert abs(sol.mean() - phi_bulk) < PANEL_MEAN_TOL


@pytest.mark.parametrize("phi_bulk,pe", [(0.26, 3.9), (0.26, 129), (0.4, 3.0)])
def test_particle_normal_stress_is_uniform(phi_bulk, pe):
    """The balance solved: lambda_2 eta_n |gdot| a^2/D0 + 6 pi Pi a^3/kT (Carnahan-Starling
    below phi 0.494) is the same at every s, with gdot = tau / eta_r and tau linear in
    |1 - 2 s|; and the channel's Pe is v_max / (H/2) of that shear rate."""
    sol = solve_channel(phi_bulk, pe)
    t = np.linspace(0, 1, 401)
    phi = sol.phi_t(t)
    assert phi.max() < CS_PHI_MAX
    x = phi / P.phi_m
    eta_r = 1 + 2.5 * phi / (1 - x) + P.K_s * x**2 / (1 - x) ** 2
    eta_n = P.K_n * x**2 / (1 - x) ** 2
    z = (1 + phi + phi**2 - phi**3) / (1 - phi) ** 3
    rate = sol.pe_edge * t / eta_r
    sigma = P.lambda_2 * eta_n * rate + 6 * np.pi * 3 * phi / (4 * np.pi) * z
    assert np.ptp(sigma) < ROUND_OFF * sigma.mean()
    vmax = quad(lambda tt: float(sol.shear_rate_t(tt)), 0, 1, epsrel=1e-10)[0]
    assert vmax == pytest.approx(pe, rel=VMAX_REL_TOL)


def test_pe_scale_of_a_nearly_uniform_channel():
    """At small Pe the profile is uniform and Pe = Pe_edge / (2 eta_r) (v_max / (H/2) of a
    parabola is half the edge shear rate)."""
    sol = solve_channel(0.26, 1e-3)
    assert sol.Pe == 1e-3
    assert sol.pe_edge / (2 * float(P.eta_r(0.26))) == pytest.approx(1e-3, rel=SMALL_PE_TOL)
    assert sol.bluntness == pytest.approx(1.0, abs=SMALL_PE_TOL)


@pytest.mark.parametrize("phi_bulk", [0.26, 0.5])
def test_centre_edge_ratio_grows_with_pe(phi_bulk):
    """The Brownian signature: the centre/edge ratio increases strictly with Pe, from 1 at
    Pe -> 0, and the velocity profile blunts."""
    pes = [0.01, 0.1, 1, 3, 10, 30, 100, 1e3, 1e4]
    sols = [solve_channel(phi_bulk, pe) for pe in pes]
    ratios = np.array([sol.centre_edge_ratio() for sol in sols])
    assert np.all(np.diff(ratios) > 0), ratios
    assert 1 < ratios[0] < SMALL_PE_RATIO_MAX
    assert np.all(np.diff([sol.bluntness for sol in sols]) < 0)


@pytest.mark.parametrize("phi_bulk,pe", [(0.26, 1.2), (0.26, 14.4), (0.5, 5.4), (0.1, 1e4)])
def test_migration_is_towards_the_centreline(phi_bulk, pe):
    """Would catch a sign error: for Pe > 0, phi is largest on the centreline (s = 1/2),
    smallest at the edges (s = 0, 1, the largest shear), monotone between, symmetric."""
    s, phi = suspension_balance_profile(phi_bulk, pe, n=201)
    assert phi[100] > phi_bulk > phi[0]
    assert phi[0] == pytest.approx(phi[-1], abs=SYMMETRY_TOL)
    assert np.all(np.diff(phi[:101]) > 0) and np.all(np.diff(phi[100:]) < 0)
    assert centre_edge_ratio(s, phi) > 1
