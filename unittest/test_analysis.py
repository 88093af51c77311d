"""The analysis package on synthetic data with known answers."""

import numpy as np
import pytest

from dpdrot import (block_average, centre_fit, diffusion_coefficient, local_shear_rate,
                    msd_multi_origin, parse_thermo, rdf, rpf_shear_stress, rpf_viscosity)


def test_block_average_of_correlated_series():
    # AR(1) with correlation c: the standard error of the mean is
    # sigma / sqrt(n) * sqrt((1 + c) / (1 - c)); block averaging must recover it.
    rng = np.random.default_rng(1)
    c, n, reps = 0.9, 50000, 40
    sems, means = [], []
    for _ in range(reps):
        x = np.empty(n)
        x[0] = rng.normal()
        noise = rng.normal(size=n) * np.sqrt(1 - c * c)
        for k in range(1, n):
            x[k] = c * x[k - 1] + noise[k]
        s = block_average(x, 20)
        sems.append(s.sem)
        means.append(s.mean)
    expected = np.sqrt((1 + c) / (1 - c) / n)
    assert np.mean(sems) == pytest.approx(expected, rel=0.15)
    assert np.std(means) == pytest.approx(expected, rel=0.3)


def test_diffusion_of_random_walk():
    rng = np.random.default_rng(2)
    D, dt = 0.7, 0.1
    steps = rng.normal(scale=np.sqrt(2 * D * dt), size=(2000, 200, 3))
    x = np.cumsum(steps, axis=0)
    lags, msd = msd_multi_origin(x, 50)
    est = diffusion_coefficient(lags * dt, msd.mean(axis=1), fit_from=0.5)
    assert est == pytest.approx(D, rel=0.03)


def test_rdf_of_ideal_gas_is_one_and_excludes_overlaps():
    rng = np.random.default_rng(3)
    box = np.array([10.0, 10.0, 10.0])
    frames = rng.uniform(0, 10, size=(20, 2000, 3))
    r, g = rdf(frames, box, 4.0, 20)
    assert np.allclose(g[2:], 1.0, atol=0.05)
    # a simple cubic lattice: first neighbours at exactly the lattice spacing
    grid = np.stack(np.meshgrid(*[np.arange(10.0)] * 3, indexing="ij"), -1).reshape(-1, 3)
    r, g = rdf(grid[None] + 0.5, box, 1.5, 30)
    assert g[r < 0.95].max() == 0.0
    assert r[np.argmax(g)] == pytest.approx(1.0, abs=0.05)


def test_parse_thermo_reads_each_run():
    log = """LAMMPS
   Step          Temp          Press
         0   1.0            2.0
        10   1.1            2.1
Loop time of 0.1 on 1 procs
   Step          Temp
        10   1.1
        20   1.2
Loop time
"""
    runs = parse_thermo(log)
    assert len(runs) == 2
    assert list(runs[0]["Press"]) == [2.0, 2.1]
    assert list(runs[1]["Step"]) == [10, 20]


def test_rpf_fit_recovers_viscosity_from_noisy_profile():
    rng = np.random.default_rng(4)
    L, rho, g, eta, drift = 20.0, 3.0, 0.05, 3.7, 0.02
    y = (np.arange(80) + 0.5) * L / 80
    H = L / 2
    s = np.where(y < H, y, y - H)
    v = np.where(y < H, 1, -1) * rho * g / (2 * eta) * s * (H - s) + drift
    fits = [rpf_viscosity(y, v + rng.normal(scale=0.01, size=y.size), L, rho, g)
            for _ in range(50)]
    etas = np.array([f.eta for f in fits])
    assert np.mean(etas) == pytest.approx(eta, rel=0.01)
    assert np.mean([f.offset for f in fits]) == pytest.approx(drift, abs=0.002)
    assert fits[0].residual == pytest.approx(0.01, rel=0.3)
    # a Newtonian profile's centre curvature gives the same viscosity
    eta0, vc = centre_fit(y, v, centre=H / 2, halfwidth=H / 3, rho=rho, g=g)
    assert eta0 == pytest.approx(eta, rel=1e-9)
    assert vc == pytest.approx(rho * g * H * H / (8 * eta) + drift, rel=1e-9)


def test_local_shear_rate_and_stress():
    y = np.linspace(0, 5, 51)
    r, rate = local_shear_rate(y, 0.3 * y**2, spacing=0.1)
    assert np.allclose(rate, 0.6 * r, rtol=1e-6, atol=1e-6)
    assert np.allclose(rpf_shear_stress([0.0, 2.5, 5.0, 7.5], 10.0, 3.0, 0.1), [0.75, 0.0, 0.75, 0.0])
