"""examples/fig06-strings/band_layers.py: crystal layers found from the colloids' y and the
rate across each gap recovered from a solvent profile built with known gap rates."""

import numpy as np
import pytest

from conftest import example_module


def test_layers_and_gap_rates_are_recovered():
    band = example_module("fig06-strings", "band_layers")
    rng = np.random.default_rng(7)
    ly, gdot = 12.0, 0.02
    centres = np.array([1.25, 4.25, 7.25, 10.25])   # on bin centres: the kinks are exact
    counts = np.array([30, 33, 33, 30])
    # layers of thermal width 0.1, the first one centred on the periodic face (its run of
    # bins wraps from the top of the cell to the bottom)
    ys = [np.concatenate([c + 0.1 * rng.standard_normal(n) for c, n in zip(centres - 1.25, counts)])
          for _ in range(20)]
    found, occupancy = band.layers_of(ys, ly)
    expected = np.mod(centres - 1.25, ly)
    gap = np.abs((np.sort(found)[:, None] - np.sort(expected)[None, :] + ly / 2) % ly - ly / 2)
    assert np.allclose(gap.min(axis=1), 0, atol=0.05), found
    assert sorted(np.round(occupancy).astype(int)) == sorted(counts)
    # a profile whose gaps (between consecutive layers, the last across the face) have
    # rates 1.5, 0.5, 0.5, 1.5 gdot: piecewise linear, continued by the jump gdot ly
    rates = np.array([1.5, 0.5, 0.5, 1.5]) * gdot
    knots_y = np.append(centres, centres[0] + ly)
    knots_u = np.concatenate([[0.0], np.cumsum(rates * 3.0)])
    assert knots_u[-1] == pytest.approx(gdot * ly)
    y_bins = (np.arange(24) + 0.5) * 0.5
    u = np.interp(np.where(y_bins < centres[0], y_bins + ly, y_bins), knots_y, knots_u)
    u = np.where(y_bins < centres[0], u - gdot * ly, u)
    blocks = u + 1e-4 * rng.standard_normal((6, len(y_bins)))
    got = band.gap_rates(y_bins, blocks, centres, ly, gdot).mean(axis=0)
    assert np.allclose(got, rates, atol=0.02 * gdot)


def test_unlayered_positions_are_refused():
    band = example_module("fig06-strings", "band_layers")
    rng = np.random.default_rng(3)
    with pytest.raises(ValueError, match="no empty bin|not resolved"):
        band.layers_of([rng.uniform(0, 10.0, 400) for _ in range(5)], 10.0)


def test_sparse_dense_difference_and_its_shift_rank():
    band = example_module("fig06-strings", "band_layers")
    counts = np.array([100, 100, 100, 110, 110, 110])
    # gaps 0-1 and 1-2 between sparse layers, 3-4 and 4-5 between dense: rates 1.5 and 0.5
    rates = np.tile([1.5, 1.5, 1.0, 0.5, 0.5, 1.0], (4, 1))
    diff = band.sparse_minus_dense(rates, counts)
    assert np.allclose(diff, 1.0)
    assert band.shift_rank(rates, counts) == (1, 6)
    # the occupancy turned against the rates: the measured alignment is the smallest
    assert band.shift_rank(rates, np.roll(counts, 3))[0] == 6
    # alternating layers: no gap between two layers on one side of the median
    assert band.sparse_minus_dense(rates, np.array([100, 110] * 3)) is None
