"""Statistics for correlated time series: block averages with standard errors."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass
class BlockStats:
    mean: float
    sem: float
    nblocks: int

    def __str__(self) -> str:
        return f"{self.mean:.5g} +- {self.sem:.2g}"


def block_average(series, nblocks: int = 20) -> BlockStats:
    """Mean of a correlated series and its standard error from nblocks contiguous
    blocks (blocks must be longer than the correlation time)."""
    x = np.asarray(series, dtype=float).ravel()
    if x.size < 2 * nblocks:
        raise ValueError(f"series of {x.size} points is too short for {nblocks} blocks")
    n = x.size // nblocks
    blocks = x[: n * nblocks].reshape(nblocks, n).mean(axis=1)
    return BlockStats(float(blocks.mean()), float(blocks.std(ddof=1) / np.sqrt(nblocks)), nblocks)
