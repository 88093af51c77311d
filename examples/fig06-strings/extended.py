"""The dense-state cases run on beyond the plan's strain, and the run-length rule they
share with study.py (no imports: extend.py reads it beside a pinned build's own code)."""

MIN_TIME = 100.0
# tag -> the strain it runs to: at L = 20 the Pe 1 and 1.5 string fractions were still
# creeping up at a strain of 20 (from 0.13 to 0.19-0.28 over its last 10), so that strain
# did not decide them
EXTENDED = {f"rot_phi0.64_Pe{Pe:g}_L20_s{k}": 40.0 for Pe in (1, 1.5) for k in (1, 2)}
# Pe 5: ordered by strain 10-12 but only 2-3 profile blocks after it at strain 19: the
# layer-banding test of Figure 8 (band_layers.py) at a higher rate needs about ten
EXTENDED.update({f"rot_phi0.64_Pe5_L20_s{k}": 60.0 for k in (1, 2)})


def run_time(gdot: float, strain: float) -> float:
    """Time units to a strain at the rate gdot, in whole 50-unit profile blocks, at least
    MIN_TIME."""
    return max(MIN_TIME, round(strain / gdot / 50) * 50)
