#!/usr/bin/python3
"""Figures 9-11 from the replica study (replica_study.py; issue 34): the reverse-Poiseuille
cases of in.fig09 grouped into states (bulk phi, accel, W), each from independent starts.

  /usr/bin/python3 examples/fig09-migration/replica_analysis.py [study_dir] [out_dir]
  (study_dir default $DPDROT_RUNS/fig09-replicas, dpdrot.study.study_dir; out_dir default
  study_dir)

A case is a folder of study_dir holding `done` (dpdrot.runner.run_case finished it) and the
deck's cases.txt and outputs; its start is the _s<k> of the folder's name (replica_study.tag).
Per case, analyze.measure gives the folded profiles over the steady part, which is
analyze.py's choice: the second half of the case's output blocks (its migration times,
100-280 time units at phi 0.26, doc/migration.md, are well inside the first half of the
recorded 3000): phi(s) / phi_bulk (the colloid centres' density convolved with the sphere,
over the case's own bulk value), the centre/edge ratio (s >= 3H/8 over s < H/8), the
solvent's u_x(s) and the colloids' (count-weighted, flow.fold_weighted, in the solvent's
frame), Pe = (v_max / (H/2)) R^2 / D0, Re and Ma. This file adds the spread of each case's
four quarter-profiles (the two half-channels, each mirrored about its centreline) of the
same steady mean.

The combined error of a state's mean over its n starts (profiles slab by slab, the
centre/edge ratio, the velocities) is the largest of

    SD of the n starts' values / sqrt(n)        (independent starts: valid however slowly
                                                 the structure relaxes; needs n >= 2),
    rms of the cases' own block errors / sqrt(n) (the error of a mean of n independent
                                                 estimates; blocks of one run are
                                                 correlated when the structure outlasts
                                                 them, so this alone can be too small),
    rms of the cases' quarter spreads / sqrt(4 n) (the four quarters of a case are at most
                                                 four samples; their SD bounds the noise
                                                 of the folded mean from below; not for the
                                                 colloid velocity),

so the error is never smaller than any of them (an error of one start is flagged: no
spread). Pe, Re, Ma: the starts' mean and SD / sqrt(n).

Against the suspension-balance model (dpdrot.migration_model.solve_channel at the state's
mean Pe and bulk phi, Pe on the project's v_max scale; the model's profile averaged over
each slab of the fold after convolution with the sphere's cross-section of radius R / H,
ChannelSolution.band_mean, as the simulated phi is convolved): the L2 distance
L2 = sqrt(mean over slabs of (phi_sim - phi_model)^2) / phi_bulk, and as its error
sigma = sqrt(mean over slabs of err^2) with err the combined error above: a profile equal
to the model reads L2 about sigma (L2^2 - sigma^2 ~ 0), and the uncertainty of a larger L2
is below sigma. The centre/edge ratio of the model over the same slabs (analyze.centre_edge),
with its range at Pe +- its SE. Every W != 8 is compared with W = 8 at the same (phi, accel)
(L2 between the mean profiles, sigma from both, the centre/edge difference). The colloids'
u_x is checked slab by slab against the solvent's where the folded slab holds at least
PRESENT_COUNT colloid centres per sample: z = (u_col - u_sol) / hypot(err_col, err_sol),
the largest |z| printed (a few at most if the colloids follow the solvent).

Writes, in out_dir, fig09_replicas.png/.csv (phi(s) of every state with the model's curve,
one panel per bulk phi), fig10_replicas.png/.csv (solvent and colloid u_x(s) per state with
their fitted parabolas A s (H - s), one panel per bulk phi), fig11_replicas.png/.csv (phi(s)
at each Pe, one panel per bulk phi) and fig11_replicas_summary.csv (the printed table)."""

import re
import sys
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path[:0] = [str(HERE.parents[1] / "python"), str(HERE)]

from analyze import centre_edge, chunks_in_time, measure, read_cases  # noqa: E402
from dpdrot import fold_halves, sphere_volume_fraction  # noqa: E402
from dpdrot.figure import Figure  # noqa: E402
from dpdrot.flow import channel_quarters  # noqa: E402
from dpdrot.migration_model import solve_channel  # noqa: E402
from dpdrot.params import R_COLLOID  # noqa: E402
from dpdrot.study import study_dir  # noqa: E402

PRESENT_COUNT = 0.5     # colloid centres per sample in a folded slab (as test_migration.py)
Z_FEW = 4.0             # "within a few SE": the colloid-solvent check's bound
REFERENCE_W = 8.0       # the recorded box: other widths are compared with it


# --- the cases ---

def start_of(folder: Path):
    """The start k of a case folder named ..._s<k> (replica_study.tag), else its name."""
    m = re.search(r"_s(\d+)$", folder.name)
    return int(m.group(1)) if m else folder.name


def finished_cases(study: Path):
    """Every case of the study's finished folders (a `done` file), each analyze.read_cases's
    dict with its folder, start and nominal phi (the first word of its cases.txt line)."""
    cases = []
    for marker in sorted(Path(study).glob("*/done")):
        folder = marker.parent
        if not (folder / "cases.txt").exists():
            print(f"  {folder.name}: done but no cases.txt, skipped")
            continue
        lines = [l.split() for l in (folder / "cases.txt").read_text().splitlines() if l.strip()]
        for words, c in zip(lines, read_cases(folder)):
            c.update(folder=folder, start=start_of(folder), phi_nominal=float(words[0]))
            cases.append(c)
    return cases


def steady(n: int) -> slice:
    """The steady blocks of n: analyze.measure's (the second half)."""
    return slice(n // 2, None)


def measure_case(c):
    """analyze.measure of one case, and the quarters of its steady means: the SD of the four
    quarter-profiles of phi / phi_bulk (phi_quarters) and of the solvent's u_x with the
    box's drift removed (v_quarters), the SD of the quarters' centre/edge ratios
    (ratio_quarters), the colloid centres per sample of each folded slab (col_count), and
    the production and steady lengths in time units."""
    measure(c["folder"], c)
    height = 2 * c["H"]
    times, y, _, u_sol = chunks_in_time(c["folder"], "sol", c)
    late = steady(len(u_sol))
    block = times[1] - times[0] if len(times) > 1 else np.nan
    c["production"] = len(times) * block
    c["steady_time"] = len(times[late]) * block
    drift_free = u_sol[late] - u_sol[late].mean(axis=1, keepdims=True)
    c["v_quarters"] = fold_halves(y, drift_free.mean(axis=0), height, -1)[2]
    if c["phi"] > 0:
        _, _, n_col, _ = chunks_in_time(c["folder"], "col", c)
        phi_blocks = np.array([sphere_volume_fraction(y, n, R_COLLOID, height) for n in n_col])
        quarters = channel_quarters(phi_blocks[late].mean(axis=0) / c["bulk"], +1)
        c["phi_quarters"] = quarters.std(axis=0, ddof=1)
        c["ratio_quarters"] = float(np.std(centre_edge(c["s"], quarters, c["H"]), ddof=1))
        dy = y[1] - y[0]
        c["col_count"] = channel_quarters(n_col[late].mean(axis=0)).mean(axis=0) * c["W"] ** 2 * dy
    return c


# --- combining the starts ---

def combine(values, own, quarters=None):
    """The mean over n starts (values: (n, ...)) and its error, the largest of the starts'
    SD / sqrt(n), the rms of their own errors / sqrt(n) and the rms of their quarter spreads
    / sqrt(4 n) (the module's rule; nan parts are ignored). Returns (mean, error, parts) with
    parts a dict of the three terms (starts, blocks, quarters)."""
    v = np.asarray(values, dtype=float)
    n = len(v)
    with np.errstate(invalid="ignore"):
        starts = (v.std(axis=0, ddof=1) / np.sqrt(n) if n >= 2
                  else np.full(v.shape[1:], np.nan))
        parts = dict(starts=starts,
                     blocks=np.sqrt(np.nanmean(np.asarray(own, dtype=float) ** 2, axis=0) / n))
        if quarters is not None:
            parts["quarters"] = np.sqrt(np.nanmean(np.asarray(quarters, dtype=float) ** 2, axis=0)
                                        / (4 * n))
        error = np.fmax.reduce([np.asarray(p, dtype=float) for p in parts.values()])
    return v.mean(axis=0), error, parts


def rms(values):
    """The root mean square of the finite values (nan if none)."""
    v = np.asarray(values, dtype=float)
    v = v[np.isfinite(v)]
    return float(np.sqrt(np.mean(v**2))) if v.size else float("nan")


def spread_of(values):
    """(mean, SD / sqrt(n)) of independent starts' scalars (nan error for one start)."""
    v = np.asarray(values, dtype=float)
    return float(v.mean()), float(v.std(ddof=1) / np.sqrt(len(v))) if len(v) > 1 else float("nan")


def l2_distance(a, b, err_a, err_b=0.0):
    """(L2, sigma): the rms over slabs of a - b, and the rms of their combined errors (the
    L2 that a profile equal to b reads on average; an upper bound on the error of a larger
    L2)."""
    d = np.asarray(a, dtype=float) - np.asarray(b, dtype=float)
    e2 = np.asarray(err_a, dtype=float) ** 2 + np.asarray(err_b, dtype=float) ** 2
    keep = np.isfinite(d) & np.isfinite(e2)
    return float(np.sqrt(np.mean(d[keep] ** 2))), float(np.sqrt(np.mean(e2[keep])))


def model_profile(phi_bulk, Pe, s, H):
    """The suspension-balance model's phi / phi_bulk over the fold's slabs (centres s, width
    s[1] - s[0]), the model convolved with the sphere (radius R / H) and averaged over each
    slab; and its ChannelSolution."""
    sol = solve_channel(phi_bulk, Pe)
    dy = s[1] - s[0]
    prof = np.array([sol.band_mean(max(sk - dy / 2, 0.0) / H, min(sk + dy / 2, H / 2) / H,
                                   smoothing=R_COLLOID / H) for sk in s])
    return sol, prof / phi_bulk


def parabola_fit(s, u, err, H):
    """The weighted least-squares u = A s (H - s) over the finite points: (A, its SE)."""
    f = s * (H - s)
    keep = np.isfinite(u) & np.isfinite(err) & (err > 0)
    w = 1.0 / err[keep] ** 2
    A = np.sum(w * f[keep] * u[keep]) / np.sum(w * f[keep] ** 2)
    return float(A), float(1.0 / np.sqrt(np.sum(w * f[keep] ** 2)))


def combine_state(key, cases):
    """One state (phi, accel, W) from its cases (starts)."""
    phi, accel, W = key
    H = cases[0]["H"]
    s = cases[0]["s"]
    if any(c["H"] != H or len(c["s"]) != len(s) for c in cases):
        raise ValueError(f"state {key}: the starts differ in H or slabs")
    starts = [c["start"] for c in cases]
    if len(set(starts)) < len(starts):
        print(f"  state {key}: repeated start in {starts}: not independent")
    st = dict(key=key, phi_nominal=phi, accel=accel, W=W, H=H, s=s, cases=cases, n=len(cases),
              starts=starts, production=[c["production"] for c in cases],
              steady_time=[c["steady_time"] for c in cases])
    for name in ("Pe", "Re", "Ma", "bluntness"):
        st[name] = spread_of([c[name] for c in cases])
    st["v"] = combine([c["v"] for c in cases], [c["v_se"] for c in cases],
                      [c["v_quarters"] for c in cases])
    st["A_sol"] = parabola_fit(s, st["v"][0], st["v"][1], H)
    if phi > 0:
        st["phi_bulk"] = float(np.mean([c["phi"] for c in cases]))
        st["phi_s"] = combine([c["phi_s"] for c in cases], [c["phi_se"] for c in cases],
                              [c["phi_quarters"] for c in cases])
        ratio = combine([c["ratio"][0] for c in cases], [c["ratio"][1] for c in cases],
                        [c["ratio_quarters"] for c in cases])
        st["ratio"] = (float(ratio[0]), float(ratio[1]), {k: float(v) for k, v in ratio[2].items()})
        st["u_col"] = combine([c["u_col"][0] for c in cases], [c["u_col"][1] for c in cases])
        st["col_count"] = np.mean([c["col_count"] for c in cases], axis=0)
        present = st["col_count"] >= PRESENT_COUNT
        z = (st["u_col"][0] - st["v"][0]) / np.hypot(st["u_col"][1], st["v"][1])
        st["z"] = np.where(present, z, np.nan)
        st["z_max"] = float(np.nanmax(np.abs(st["z"]))) if np.any(np.isfinite(st["z"])) \
            else float("nan")
        st["A_col"] = parabola_fit(s, np.where(present, st["u_col"][0], np.nan),
                                   st["u_col"][1], H)
        # the model at the state's Pe and bulk phi
        sol, st["model"] = model_profile(st["phi_bulk"], st["Pe"][0], s, H)
        st["model_ratio"] = float(centre_edge(s, st["model"], H))
        pe, pe_se = st["Pe"]
        st["model_ratio_range"] = (
            tuple(float(centre_edge(s, model_profile(st["phi_bulk"], p, s, H)[1], H))
                  for p in (pe - pe_se, pe + pe_se))
            if np.isfinite(pe_se) and 0 < pe_se < pe else None)
        st["L2"] = l2_distance(st["phi_s"][0], st["model"], st["phi_s"][1])
    return st


def states_of(cases):
    """The cases grouped by (nominal phi, accel, W), each group combined (combine_state),
    sorted by phi, W, accel."""
    groups = {}
    for c in cases:
        groups.setdefault((c["phi_nominal"], c["accel"], c["W"]), []).append(c)
    return [combine_state(k, sorted(groups[k], key=lambda c: str(c["start"])))
            for k in sorted(groups, key=lambda k: (k[0], k[2], k[1]))]


def width_comparisons(states):
    """Every state at W != REFERENCE_W (or, without it, the smallest W) against the state of
    the same (phi, accel) at the reference width: rows (phi, accel, W, W_ref, L2, sigma,
    centre/edge difference, its error, Pe difference, its error)."""
    rows = []
    by = {}
    for st in states:
        if st["phi_nominal"] > 0:
            by.setdefault((st["phi_nominal"], st["accel"]), []).append(st)
    for (phi, accel), group in by.items():
        widths = [g["W"] for g in group]
        ref_W = REFERENCE_W if REFERENCE_W in widths else min(widths)
        ref = next(g for g in group if g["W"] == ref_W)
        for g in group:
            if g is ref:
                continue
            if len(g["s"]) != len(ref["s"]) or g["H"] != ref["H"]:
                print(f"  phi {phi:g}, accel {accel:g}: W {g['W']:g} and {ref_W:g} differ in H"
                      " or slabs")
                continue
            L2, sigma = l2_distance(g["phi_s"][0], ref["phi_s"][0], g["phi_s"][1], ref["phi_s"][1])
            d = g["ratio"][0] - ref["ratio"][0]
            dse = np.hypot(g["ratio"][1], ref["ratio"][1])
            dpe = g["Pe"][0] - ref["Pe"][0]
            dpe_se = np.hypot(g["Pe"][1], ref["Pe"][1])
            rows.append((phi, accel, g["W"], ref_W, L2, sigma, d, dse, dpe, dpe_se))
    return rows


# --- the figures ---

def regime(states):
    """The regime of a set of states, for a title: box, H, H/W, Pe range, run lengths and
    starts."""
    Ws = sorted({st["W"] for st in states})
    Hs = sorted({st["H"] for st in states})
    pes = [st["Pe"][0] for st in states]
    prod = [p for st in states for p in st["production"]]
    stead = [p for st in states for p in st["steady_time"]]
    ns = [st["n"] for st in states]

    def span(v, f="g"):
        lo, hi = min(v), max(v)
        return f"{lo:{f}}" if lo == hi else f"{lo:{f}}-{hi:{f}}"
    ratios = ", ".join(f"{h / w:.2f}" for h in Hs for w in Ws)
    return (f"RPF box W x 2H x W, W = {', '.join(f'{w:g}' for w in Ws)}, H = "
            f"{', '.join(f'{h:g}' for h in Hs)} (H/W = {ratios}),"
            f" Pe {span(pes, '.1f')};\n{span(prod, '.0f')} time units per start (steady part:"
            f" the last {span(stead, '.0f')}), {span(ns, 'd')} independent starts per state")


def panels(fig, phis, height=3.4):
    """One panel per bulk phi, stacked, room on the right for the legends."""
    ax = fig.axes(nrows=len(phis), ncols=1, figsize=(8.5, height * len(phis) + 0.8),
                  suptitle=None, squeeze=False)
    return {phi: a for phi, a in zip(phis, ax[:, 0])}


def panel_figure(out, name, title, states):
    """A figure of one panel per bulk phi of states: (figure, panels by phi, their legend
    entries by phi, the CSV rows to fill)."""
    fig = Figure(out, name, title)
    phis = sorted({st["phi_nominal"] for st in states})
    return fig, panels(fig, phis), {phi: [] for phi in phis}, []


def outside_legend(ax, entries=None):
    """The panel's legend to the right of its data; entries: (handle, label) in order (each
    series beside its curve), else the panel's own."""
    handles, labels = zip(*entries) if entries else ax.get_legend_handles_labels()
    ax.legend(handles, labels, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0,
              fontsize=6.5, frameon=False)


def colours(k):
    """The k-th series' colour of a panel: tab10, then tab20's light shades."""
    import matplotlib
    if k < 10:
        return matplotlib.colormaps["tab10"](k)
    return matplotlib.colormaps["tab20"](2 * (k - 10) % 20 + 1)


def state_label(st):
    pe, pe_se = st["Pe"]
    err = f" +- {pe_se:.2g}" if np.isfinite(pe_se) else ""
    return (f"W {st['W']:g}, accel {st['accel']:g}, Pe {pe:.1f}{err} ({st['n']} start"
            f"{'s' if st['n'] > 1 else ''})")


def figure9(out, states):
    sus = [st for st in states if st["phi_nominal"] > 0]
    fig, axes, entries, rows = panel_figure(
        out, "fig09_replicas", "Figure 9 (replicas): phi(s) / phi_bulk across the channel"
        " against the suspension-balance model at the same Pe and phi", sus)
    for st in sus:
        ax, legend = axes[st["phi_nominal"]], entries[st["phi_nominal"]]
        colour = colours(len(legend) // 2)
        x = st["s"] / st["H"]
        mean, err, parts = st["phi_s"]
        legend.append((ax.errorbar(x, mean, yerr=err, fmt="o" if st["W"] == REFERENCE_W else "s",
                                   ms=3.5, color=colour, capsize=2), state_label(st)))
        legend.append((ax.plot(x, st["model"], "--", color=colour, lw=1.2)[0],
                       f"  its model at Pe {st['Pe'][0]:.1f} (L2 {st['L2'][0]:.3f} +- "
                       f"{st['L2'][1]:.3f})"))
        rows += [(st["phi_nominal"], st["phi_bulk"], st["accel"], st["W"], st["n"], st["Pe"][0],
                  st["Pe"][1], xi, m, e, ps, pb, pq, mo)
                 for xi, m, e, ps, pb, pq, mo in zip(x, mean, err, parts["starts"], parts["blocks"],
                                                      parts["quarters"], st["model"])]
    for phi, ax in axes.items():
        ax.axhline(1, color="0.5", lw=0.6)
        ax.set_title(f"bulk phi {phi:g}", fontsize=9)
        ax.set_xlabel("s / H (distance from the channel edge)")
        ax.set_ylabel("phi / phi_bulk")
        outside_legend(ax, entries[phi])
    if sus:
        fig.fig.suptitle(f"Figure 9: phi(s) and the suspension-balance model; {regime(sus)}",
                         fontsize=8)
    fig.save(["phi", "phi_bulk", "accel", "W", "starts", "Pe", "Pe_se", "s_over_H", "phi_over_bulk",
              "se", "se_starts", "se_blocks", "se_quarters", "model"], rows,
             fmt=["g", ".5f", "g", "g", "d", ".3f", ".3f", ".4f", ".4f", ".4f", ".4f", ".4f",
                  ".4f", ".4f"])


def figure10(out, states):
    fig, axes, entries, rows = panel_figure(
        out, "fig10_replicas", "Figure 10 (replicas): solvent and colloid u_x(s) with their"
        " fitted parabolas A s (H - s)", states)
    for st in states:
        ax, legend = axes[st["phi_nominal"]], entries[st["phi_nominal"]]
        s, H = st["s"], st["H"]
        fine = np.linspace(0, H / 2, 101)
        series = [("solvent", st["v"], st["A_sol"], "o")]
        if st["phi_nominal"] > 0:
            present = st["col_count"] >= PRESENT_COUNT
            u = (np.where(present, st["u_col"][0], np.nan), st["u_col"][1])
            series.append(("colloids", u, st["A_col"], "^"))
        for name, (u, e, *_), (A, A_se), marker in series:
            colour = colours(len(legend) // 2)
            legend.append((ax.errorbar(s, u, yerr=e, fmt=marker, ms=3.5, color=colour,
                                       capsize=2), f"{name}, {state_label(st)}"))
            legend.append((ax.plot(fine, A * fine * (H - fine), "-", color=colour, lw=1)[0],
                           f"  its parabola, v_max {A * H * H / 4:.4f} +- {A_se * H * H / 4:.4f}"))
        z = st.get("z", np.full_like(s, np.nan))
        ucol = st["u_col"] if "u_col" in st else (np.full_like(s, np.nan),) * 2
        count = st.get("col_count", np.full_like(s, np.nan))
        a_sol, a_col = st["A_sol"][0], st["A_col"][0] if "A_col" in st else np.nan
        rows += [(st["phi_nominal"], st["accel"], st["W"], st["n"], st["Pe"][0], si, v, ve,
                  a_sol * si * (H - si), uc, ue, a_col * si * (H - si), cnt, zz)
                 for si, v, ve, uc, ue, cnt, zz in
                 zip(s, st["v"][0], st["v"][1], ucol[0], ucol[1], count, z)]
    for phi, ax in axes.items():
        ax.set_title(f"bulk phi {phi:g}" if phi > 0 else "solvent", fontsize=9)
        ax.set_xlabel("s (distance from the channel edge)")
        ax.set_ylabel("u_x (folded, the box's drift removed)")
        outside_legend(ax, entries[phi])
    fig.fig.suptitle(f"Figure 10: velocity profiles; {regime(states)}", fontsize=8)
    fig.save(["phi", "accel", "W", "starts", "Pe", "s", "u_solvent", "u_solvent_se",
              "parabola_solvent", "u_colloid", "u_colloid_se", "parabola_colloid",
              "colloids_per_sample", "z_colloid_solvent"], rows,
             fmt=["g", "g", "g", "d", ".3f", ".4f", ".5f", ".5f", ".5f", ".5f", ".5f", ".5f",
                  ".3f", ".2f"])


def figure11(out, states, table_columns, table_rows):
    sus = [st for st in states if st["phi_nominal"] > 0]
    fig, axes, entries, rows = panel_figure(
        out, "fig11_replicas", "Figure 11 (replicas): phi(s) / phi_bulk at each Pe", sus)
    count = {phi: 0 for phi in entries}
    for st in sorted(sus, key=lambda st: (st["W"] != REFERENCE_W, st["Pe"][0])):
        ax = axes[st["phi_nominal"]]
        colour = colours(count[st["phi_nominal"]])
        count[st["phi_nominal"]] += 1
        x = st["s"] / st["H"]
        mean, err, _ = st["phi_s"]
        r, r_se, _ = st["ratio"]
        ls = "-" if st["W"] == REFERENCE_W else ":"
        ax.plot(x, mean, ls, marker="o", ms=3, color=colour,
                label=f"Pe {st['Pe'][0]:.1f}, W {st['W']:g} ({st['n']} starts): centre/edge"
                      f" {r:.3f} +- {r_se:.3f}")
        ax.fill_between(x, mean - err, mean + err, color=colour, alpha=0.2, lw=0)
        rows += [(st["phi_nominal"], st["accel"], st["W"], st["n"], st["Pe"][0], xi, m, e)
                 for xi, m, e in zip(x, mean, err)]
    for phi, ax in axes.items():
        ax.axhline(1, color="0.5", lw=0.6)
        ax.set_title(f"bulk phi {phi:g} (bands: the combined error)", fontsize=9)
        ax.set_xlabel("s / H (distance from the channel edge)")
        ax.set_ylabel("phi / phi_bulk")
        outside_legend(ax)
    if sus:
        fig.fig.suptitle(f"Figure 11: migration with Pe; {regime(sus)}", fontsize=8)
    fig.save(["phi", "accel", "W", "starts", "Pe", "s_over_H", "phi_over_bulk", "se"], rows,
             fmt=["g", "g", "g", "d", ".3f", ".4f", ".4f", ".4f"])
    fig.table("summary", table_columns, table_rows)


# --- the report ---

SUMMARY = ["phi", "accel", "W", "starts", "Pe", "Pe_se", "Re", "Ma", "production", "steady",
           "centre_edge", "centre_edge_se", "ce_se_starts", "ce_se_blocks", "ce_se_quarters",
           "model_centre_edge", "L2_model", "L2_sigma", "z_max_colloid", "bluntness",
           "bluntness_se"]


def summary(states):
    print("Summary: one row per state (errors by the combined rule of the docstring)")
    print(f"  {'phi':>5} {'accel':>6} {'W':>3} {'n':>2} {'Pe':>12} {'Re':>5} {'Ma':>5} "
          f"{'T (steady)':>12} {'centre/edge':>15} {'[starts blocks quarters]':>25} "
          f"{'model':>6} {'L2 to model':>15} {'|z|max':>6}")
    rows = []
    for st in states:
        pe, pe_se = st["Pe"]
        T = f"{min(st['production']):.0f} ({min(st['steady_time']):.0f})"
        if st["phi_nominal"] > 0:
            r, r_se, parts = st["ratio"]
            ce = f"{r:.3f} +- {r_se:.3f}"
            pp = " ".join(f"{parts[k]:.3f}" for k in ("starts", "blocks", "quarters"))
            model, (L2, sig), zmax = st["model_ratio"], st["L2"], st["z_max"]
        else:
            r = r_se = model = L2 = sig = zmax = np.nan
            parts = dict(starts=np.nan, blocks=np.nan, quarters=np.nan)
            ce, pp = "-", "-"
        print(f"  {st['phi_nominal']:5g} {st['accel']:6g} {st['W']:3g} {st['n']:2d} "
              f"{pe:5.2f} +- {pe_se:4.2f} {st['Re'][0]:5.2f} {st['Ma'][0]:5.3f} {T:>12} {ce:>15}"
              f" {pp:>25} {model:6.3f} {L2:6.3f} +- {sig:5.3f} {zmax:6.1f}")
        rows.append((st["phi_nominal"], st["accel"], st["W"], st["n"], pe, pe_se, st["Re"][0],
                     st["Ma"][0], min(st["production"]), min(st["steady_time"]), r, r_se,
                     parts["starts"], parts["blocks"], parts["quarters"], model, L2, sig, zmax,
                     *st["bluntness"]))
    return rows


def report(states, widths):
    for st in states:
        if st["phi_nominal"] <= 0:
            continue
        r, r_se, parts = st["ratio"]
        L2, sig = st["L2"]
        lo_hi = st["model_ratio_range"]
        rng = f" ({lo_hi[0]:.3f}-{lo_hi[1]:.3f} at Pe +- SE)" if lo_hi else ""
        one = " (one start: no spread of starts)" if st["n"] < 2 else ""
        print(f"  phi {st['phi_nominal']:g}, {state_label(st)}{one}: centre/edge {r:.3f} +- "
              f"{r_se:.3f} against the model's {st['model_ratio']:.3f}{rng}: "
              f"{(r - st['model_ratio']) / r_se:+.1f} SE; phi(s) L2 to the model {L2:.4f} +- "
              f"{sig:.4f} ({L2 / sig:.1f} sigma; a profile equal to the model reads at most"
              " about 1)")
        terms = st["phi_s"][2]
        print(f"    the error's terms for phi(s) (rms over slabs): starts "
              f"{rms(terms['starts']):.4f}, blocks {rms(terms['blocks']):.4f}, quarters "
              f"{rms(terms['quarters']):.4f}; per start: "
              + ", ".join(f"s{c['start']} {c['ratio'][0]:.3f} +- {c['ratio'][1]:.3f}"
                          for c in st["cases"]))
        present = np.isfinite(st["z"])
        print(f"    colloid u_x against the solvent's in the {present.sum()} of {len(present)}"
              f" slabs with >= {PRESENT_COUNT} colloids per sample: largest |z| "
              f"{st['z_max']:.1f} "
              + ("(within a few SE)" if st["z_max"] < Z_FEW else f"(BEYOND {Z_FEW:g} SE)")
              + "; z by slab " + " ".join(f"{z:+.1f}" if np.isfinite(z) else "-" for z in st["z"]))
        print(f"    fitted parabola v_max: solvent {st['A_sol'][0] * st['H'] ** 2 / 4:.4f}, "
              f"colloids {st['A_col'][0] * st['H'] ** 2 / 4:.4f}")
    for phi, accel, W, ref_W, L2, sig, d, dse, dpe, dpe_se in widths:
        print(f"  box width: phi {phi:g}, accel {accel:g}, W {W:g} against W {ref_W:g}: phi(s)"
              f" L2 {L2:.4f} +- {sig:.4f} ({L2 / sig:.1f} sigma), centre/edge {d:+.3f} +- "
              f"{dse:.3f} ({d / dse:+.1f} SE), Pe {dpe:+.2f} +- {dpe_se:.2f}")


def main(study=None, out=None):
    study = Path(study) if study else study_dir("fig09-replicas")
    out = Path(out) if out else study
    cases = finished_cases(study)
    if not cases:
        raise SystemExit(f"replica_analysis: no finished case (a folder with `done`) in {study}")
    out.mkdir(parents=True, exist_ok=True)
    print(f"replica_analysis: {len(cases)} finished cases in {study}")
    for c in cases:
        measure_case(c)
        print(f"  {c['folder'].name}: Pe {c['Pe']:.2f}, Ma {c['Ma']:.3f}"
              + (f", centre/edge {c['ratio'][0]:.3f} +- {c['ratio'][1]:.3f}"
                 if c["phi"] > 0 else "")
              + f", {c['production']:.0f} time units")
    states = states_of(cases)
    widths = width_comparisons(states)
    report(states, widths)
    rows = summary(states)
    if any(st["phi_nominal"] > 0 for st in states):
        figure9(out, states)
    figure10(out, states)
    if any(st["phi_nominal"] > 0 for st in states):
        figure11(out, states, SUMMARY, rows)
    else:
        print("  no suspension state: no Figures 9 and 11")
    return states, widths


if __name__ == "__main__":
    main(*sys.argv[1:3])
