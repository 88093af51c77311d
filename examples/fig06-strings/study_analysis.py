#!/usr/bin/python3
"""The dense-state study of issue 38 (study.py): order, banding and melting of every
finished case, per state and against Pe.

  /usr/bin/python3 examples/fig06-strings/study_analysis.py [study_dir] [out_dir]
  (defaults: $DPDROT_RUNS/fig06-study, and the same folder)

Writes into out_dir:
  dense_cases.csv   per case: run length, the last third's string fraction, Q6 / random and
                    psi6 (mean and SE: the larger of 5 blocks' and the autocorrelation
                    time's, dpdrot.stats.cautious_mean), the first frame's (the builder's
                    start), ordered yes/no, the ordering strain, and the velocity profiles'
                    linearity p and band/core rate ratio (dpdrot.flow.lees_edwards_banding)
                    over the ordered stretch for solvent and colloids;
  dense_order.csv   order against strain of every case;
  dense_states.csv  per (series, phi, Pe, L): starts ordered, the mean end string fraction
                    (SE from the starts' spread), and per (series, phi, L) the melting Pe;
  fig06_L20.png     string fraction against strain, a panel per Pe at phi 0.64;
  fig06_melting.png end string fraction against Pe with the isotropic reference;
  fig06_crystallites.png/.csv  the local solid-like fraction (ten Wolde's q6 connections,
                    dpdrot.structure.local_crystallinity), the global Q6 / random and the
                    string fraction against phi at Pe 1 and 25, L = 20.

The isotropic reference of a (phi, L): the string fractions along x, y and z of the first
frame of every distinct start (the same start k is the same build at every Pe and series),
mean and SE over those samples; a state is below it when its end fraction is under mean +
3 SE. A case is ordered when its last-third fraction exceeds the reference by more than
3 SE (its own and the reference's combined) and exceeds 0.5. The ordering strain is
analyze.py's: the first strain after which the x-string fraction stays above halfway
from the last third's z-string fraction to its final value. The profiles' stretch: the
50-unit blocks that start after the ordering strain (after strain 2 for an unordered case);
Hotelling's test on 2 Fourier modes needs 6 blocks, on 1 mode 4, fewer are skipped; per
state the starts' stretches are also pooled (independent blocks). Q6 / random grows as the
square root of the bonds: compare it within one L (fcc: about 15 at L = 10, 42 at 20)."""

import re
import sys
from collections import defaultdict
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parents[1] / "python"))
sys.path.insert(0, str(HERE))

from analyze import order_series, steps_of  # noqa: E402
from dpdrot import (cautious_mean, lees_edwards_banding, mean_sem, read_ave_chunk,  # noqa: E402
                    read_dump_cells, read_dump_frames)
from dpdrot.figure import plt, write_csv  # noqa: E402  (Agg)
from dpdrot.params import R_COLLOID  # noqa: E402
from dpdrot.readers import kept_outputs  # noqa: E402
from dpdrot.structure import BOND_CUT, find_strings, local_crystallinity  # noqa: E402
from dpdrot.study import study_dir  # noqa: E402
from study import STATES  # noqa: E402

BLOCK = 50.0          # time units per velocity-profile block (in.fig06)
LOCAL_FRAMES = 12     # frames of the last third read for the local crystallinity
COLOURS = {("rot", 20): "Blues", ("rot", 10): "Oranges", ("std", 20): "Greens",
           ("std", 10): "Purples"}
NAN = float("nan")


def spread_se(values):
    """The standard error of a state's mean from its starts' spread (NaN for one start)."""
    return float(mean_sem(values)[1]) if len(values) >= 2 else NAN


def stats(x, nblocks=5):
    """(mean, SE) of a correlated series (cautious_mean over at most nblocks blocks)."""
    x = np.asarray(x, dtype=float)
    x = x[np.isfinite(x)]
    if len(x) < 4:
        return (float(x.mean()) if len(x) else NAN), NAN
    s = cautious_mean(x, min(nblocks, len(x) // 2))
    return s.mean, s.sem


def profiles(folder, c, tag, start_strain):
    """{species: (y / L bin centres, u_x / (gdot L) per block)} of the 50-unit blocks that
    start at or after start_strain (blocks with an empty slab dropped)."""
    out = {}
    for species in ("sol", "col"):
        steps, names, data = read_ave_chunk(folder / f"u{species}_{tag}.dat")
        col = {n: k for k, n in enumerate(names)}
        begin = c["gdot"] * c["dt"] * (steps - round(BLOCK / c["dt"]))
        keep = (begin >= start_strain - 1e-9) & np.all(data[:, :, col["Ncount"]] > 0, axis=1)
        u = data[keep][:, :, col["vx"]] / (c["gdot"] * c["L"])
        out[species] = (data[0, :, col["Coord1"]], u)
    return out


def band_test(y, u, L):
    """(p_linear, band/core, its SE, blocks, Fourier modes tested, note) of
    lees_edwards_banding on the blocks u: 2 modes from 6 blocks, 1 from 4, else skipped;
    blocks correlated in time are merged first (the note says by how many)."""
    modes = min(2, (len(u) - 2) // 2)
    if modes < 1:
        return NAN, NAN, NAN, len(u), 0, f"{len(u)} blocks (< 4)"
    try:
        band = lees_edwards_banding(y, u, 1.0, 1.0, 2 * R_COLLOID / L, modes=modes)
    except ValueError as err:
        return NAN, NAN, NAN, len(u), 0, str(err)
    note = f"merged by {band.merged}" if band.merged > 1 else ""
    return band.p_linear, *band.ratio, len(u), band.modes.shape[0] // 2, note


def analyse(folder):
    series, phi, phi_actual, Pe, gdot, dt, ly, tag = (folder / "cases.txt").read_text().split()
    c = dict(series=series, phi=float(phi), phi_actual=float(phi_actual), Pe=float(Pe),
             gdot=float(gdot), dt=float(dt), L=round(float(ly)), folder=folder.name,
             start=int(re.search(r"_s(\d+)$", folder.name).group(1)))
    dump = folder / f"colloids_{tag}.dump"
    frames, boxes = read_dump_frames(dump, ["x", "y", "z"]), read_dump_cells(dump)
    steps = steps_of(dump)
    steps = steps[kept_outputs(steps)]
    if len(steps) != len(frames):
        raise ValueError(f"{dump}: {len(steps)} steps for {len(frames)} frames")
    c["strain"] = c["gdot"] * c["dt"] * steps
    c["time"] = c["dt"] * steps[-1]
    c["order"] = order = order_series(frames, boxes)
    last = slice(2 * len(frames) // 3, None)
    c["f"], c["q6"], c["psi6"] = (stats(order[last, k]) for k in (0, 3, 1))
    c["first"] = order[0]
    # local crystallites (ten Wolde's solid-like colloids), the last third and the start
    picks = np.unique(np.linspace(2 * len(frames) // 3, len(frames) - 1, LOCAL_FRAMES).astype(int))
    local = [local_crystallinity(frames[k], boxes[k], BOND_CUT * R_COLLOID) for k in picks]
    c["solid"] = mean_sem([q.solid_fraction for q in local])
    c["largest"] = float(np.mean([q.largest_fraction for q in local]))
    c["first_solid"] = local_crystallinity(frames[0], boxes[0], BOND_CUT * R_COLLOID).solid_fraction
    # the start's isotropic samples (untilted at step 0: every axis projects periodically)
    c["start_key"] = frames[0].round(4).tobytes()
    c["start_axes"] = [find_strings(frames[0], boxes[0], axis=a).fraction for a in range(3)]
    z_last = np.mean([find_strings(x, b, axis=2).fraction
                      for x, b in zip(frames[last], boxes[last])])
    above = order[:, 0] > 0.5 * (c["f"][0] + z_last)
    onset = next((k for k in range(len(above)) if above[k:].all()), None)
    c["onset"] = c["strain"][onset] if onset is not None else NAN
    c["frames_done"] = len(frames)
    return c, tag


def reference(cases):
    """{(phi, L): (mean, SE)} of the string fractions along x, y, z of the distinct starts."""
    samples = defaultdict(dict)
    for c in cases:
        samples[c["phi"], c["L"]][c["start_key"]] = c["start_axes"]
    return {k: mean_sem(list(v.values())) + (len(v),) for k, v in samples.items()}


def melting(states, thr):
    """The Pe at which the end string fraction first falls below thr (log-Pe interpolation
    between the bracketing states), or a note."""
    pe = np.array([s["Pe"] for s in states])
    f = np.array([s["f"] for s in states])
    below = f < thr
    for k in range(len(f) - 1):
        if not below[k] and below[k + 1]:
            x = np.log(pe[k]) + (thr - f[k]) / (f[k + 1] - f[k]) * np.log(pe[k + 1] / pe[k])
            return float(np.exp(x)), f"between Pe {pe[k]:g} and {pe[k + 1]:g}"
    if below.all():
        return NAN, f"not bracketed: below the reference at every Pe ({pe.min():g}-{pe.max():g})"
    if not below.any():
        return NAN, f"not bracketed: above the reference at every Pe ({pe.min():g}-{pe.max():g})"
    return NAN, "not bracketed: below at low Pe, above at high Pe"


def shades(series, L, n):
    cmap = plt.get_cmap(COLOURS.get((series, L), "Greys"))
    return [cmap(0.85 - 0.4 * k / max(n - 1, 1)) for k in range(n)]


def regime(cases):
    pe = sorted({c["Pe"] for c in cases})
    Ls = " and ".join(f"{L:g}" for L in sorted({c["L"] for c in cases}))
    time, strain = [c["time"] for c in cases], [c["strain"][-1] for c in cases]
    return (f"L = {Ls}, Pe {pe[0]:g}-{pe[-1]:g}, runs of {min(time):g}-{max(time):g} time"
            f" units (strain {min(strain):.0f}-{max(strain):.0f})")


def strain_figure(out, cases, ref):
    dense = [c for c in cases if c["phi"] == 0.64]
    pes = sorted({c["Pe"] for c in dense})
    ncols = min(4, len(pes))
    nrows = -(-len(pes) // ncols)
    fig, axes = plt.subplots(nrows, ncols, figsize=(3.6 * ncols, 3.0 * nrows + 0.9),
                             sharey=True, squeeze=False)
    handles = {}
    for ax, Pe in zip(axes.flat, pes):
        for L in sorted({c["L"] for c in dense}):
            m, se, _ = ref[0.64, L]
            ax.axhspan(m - 3 * se, m + 3 * se, color=shades("rot", L, 1)[0], alpha=0.15, lw=0)
        group = defaultdict(list)
        for c in dense:
            if c["Pe"] == Pe:
                group[c["series"], c["L"]].append(c)
        for (series, L), cs in sorted(group.items()):
            for c, colour in zip(sorted(cs, key=lambda c: c["start"]), shades(series, L, len(cs))):
                h, = ax.plot(c["strain"], c["order"][:, 0], color=colour, lw=1)
                handles.setdefault(f"{series} L = {L} (starts dark to light)", h)
        ax.axhline(0.5, color="k", ls=":", lw=0.8)
        ax.set_title(f"Pe = {Pe:g}", fontsize=9)
        ax.set_xlabel("strain")
    for ax in axes[:, 0]:
        ax.set_ylabel("fraction in x-strings")
    for ax in axes.flat[len(pes):]:
        ax.axis("off")
    missing = "" if any(c["L"] == 20 for c in dense) else " (no L = 20 case finished yet)"
    fig.suptitle("String fraction from disordered starts, phi = 0.64: " + regime(dense) + missing
                 + "\nshaded: isotropic reference (first frames) +- 3 SE per L; dotted: 0.5",
                 fontsize=9)
    fig.legend(handles.values(), handles.keys(), loc="lower center", ncol=4, fontsize=8,
               frameon=False)
    fig.tight_layout(rect=(0, 0.06, 1, 1))
    fig.savefig(out / "fig06_L20.png", dpi=120)
    plt.close(fig)


def melting_figure(out, cases, states, ref):
    fig, ax = plt.subplots(figsize=(7.5, 4.2))
    groups = defaultdict(list)
    for s in states:
        groups[s["series"], s["phi"], s["L"]].append(s)
    # one colour per series (series, phi, L); a reference band in its rotational series'
    colours = {key: f"C{k}" for k, key in enumerate(sorted(groups))}
    for (phi, L), (m, se, _) in sorted(ref.items()):
        ax.axhspan(m - 3 * se, m + 3 * se, color=colours.get(("rot", phi, L), "0.5"),
                   alpha=0.15, lw=0, hatch=None if phi == 0.64 else "//",
                   label=f"isotropic reference phi {phi:g} L {L} (+- 3 SE)")
    for (series, phi, L), ss in sorted(groups.items()):
        colour = colours[series, phi, L]
        cs = [c for c in cases if (c["series"], c["phi"], c["L"]) == (series, phi, L)]
        ax.plot([c["Pe"] for c in cs], [c["f"][0] for c in cs], ".", color=colour, alpha=0.4)
        ax.errorbar([s["Pe"] for s in ss], [s["f"] for s in ss],
                    yerr=[s["se"] if np.isfinite(s["se"]) else s["se_within"] for s in ss],
                    fmt="o-" if phi == 0.64 else "s--", color=colour, ms=5, capsize=3,
                    mfc=colour if phi == 0.64 else "white",
                    label=f"{series} phi {phi:g} L {L}")
    ax.set_xscale("log")
    pes = sorted({c["Pe"] for c in cases})
    # a label only where it clears the previous one (20 and 25 would overlap)
    shown = [pes[0]] if pes else []
    for p in pes[1:]:
        if p / shown[-1] >= 1.4:
            shown.append(p)
    ax.set_xticks(pes, [f"{p:g}" if p in shown else "" for p in pes])
    ax.minorticks_off()
    ax.set_ylim(0, 1.02)
    ax.set_xlabel("Pe")
    ax.set_ylabel("end string fraction (last third)")
    fig.suptitle("Shear melting of strings: " + regime(cases) + "\nsmall dots: single starts;"
                 " error bars: the starts' spread (one start: its own SE)", fontsize=9)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1), frameon=False)
    fig.tight_layout()
    fig.savefig(out / "fig06_melting.png", dpi=120)
    plt.close(fig)


CRYSTALLITE_PE = (1.0, 25.0)


def crystallite_figure(out, cases, states):
    """Issue 38 item 3, "local crystallites above phi 0.5, long-range order only near
    0.64": the local solid-like fraction, the global Q6 / random and the string fraction
    against phi at Pe 1 and 25 in the paper's box (rot, L = 20). Returns the rows."""
    pick = [s for s in states if s["series"] == "rot" and s["L"] == 20 and s["Pe"] in CRYSTALLITE_PE]
    if not pick:
        return []
    # (state key, its SE, a case's value, the starts' value, title)
    panels = (("solid", "solid_se", lambda c: c["solid"][0], "first_solid",
               "solid-like colloids (local q6)"),
              ("q6", "q6_se", lambda c: c["q6"][0], None, "global Q6 / random"),
              ("f", "se", lambda c: c["f"][0], "first", "fraction in x-strings"))
    fig, axes = plt.subplots(1, 3, figsize=(11, 3.6))
    for ax, (key, se_key, of_case, start_key, title) in zip(axes, panels):
        for k, Pe in enumerate(CRYSTALLITE_PE):
            ss = sorted((s for s in pick if s["Pe"] == Pe), key=lambda s: s["phi"])
            if not ss:
                continue
            cs = [c for c in cases if c["series"] == "rot" and c["L"] == 20 and c["Pe"] == Pe]
            ax.plot([c["phi"] for c in cs], [of_case(c) for c in cs], ".", color=f"C{k}",
                    alpha=0.4)
            ax.errorbar([s["phi"] for s in ss], [s[key] for s in ss],
                        yerr=[s[se_key] if np.isfinite(s[se_key]) else 0.0 for s in ss],
                        fmt="o-", color=f"C{k}", capsize=3, label=f"Pe {Pe:g}")
        if start_key:
            ss = sorted({s["phi"]: s for s in pick}.values(), key=lambda s: s["phi"])
            ax.plot([s["phi"] for s in ss], [s[start_key] for s in ss], ":", color="0.4",
                    marker="x", label="the starts (first frames)")
        ax.set_xlabel("phi")
        ax.set_title(title, fontsize=9)
    fig.legend(*axes[0].get_legend_handles_labels(), loc="lower center", ncol=3, fontsize=8,
               frameon=False)
    fig.suptitle("Local crystallites and long-range order, rot, L = 20, from disordered starts: "
                 + regime([c for c in cases if c["L"] == 20 and c["Pe"] in CRYSTALLITE_PE])
                 + "\nsmall dots: single starts; error bars: the starts' spread", fontsize=9)
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    fig.savefig(out / "fig06_crystallites.png", dpi=120)
    plt.close(fig)
    return [(s["Pe"], s["phi"], s["n"], s["solid"], s["solid_se"], s["largest"], s["first_solid"],
             s["q6"], s["q6_se"], s["f"], s["se"], s["first"], s["ordered"])
            for s in sorted(pick, key=lambda s: (s["Pe"], s["phi"]))]


def main(study=None, out_dir=None):
    study = Path(study or study_dir("fig06-study"))
    out = Path(out_dir or study)
    out.mkdir(parents=True, exist_ok=True)
    folders = sorted(p.parent for p in study.glob("*/done"))
    if not folders:
        raise SystemExit(f"study_analysis: no finished case in {study}")
    cases, tags = zip(*(analyse(f) for f in folders))
    ref = reference(cases)
    case_rows, order_rows = [], []
    print(f"{len(cases)} finished cases in {study}")
    print("isotropic reference (x, y, z strings of the distinct starts' first frames): "
          + "; ".join(f"phi {p:g} L {L}: {m:.3f} +- {se:.3f} ({n} starts)"
                      for (p, L), (m, se, n) in sorted(ref.items())))
    for c, tag in zip(cases, tags):
        m, se, _ = ref[c["phi"], c["L"]]
        c["ordered"] = c["f"][0] - m > 3 * np.hypot(c["f"][1], se) and c["f"][0] > 0.5
        stretch = c["onset"] if c["ordered"] and np.isfinite(c["onset"]) else 2.0
        c["blocks"] = profiles(study / c["folder"], c, tag, stretch)
        prof = {sp: band_test(*yu, c["L"]) for sp, yu in c["blocks"].items()}
        notes = "; ".join(f"{sp}: {v[5]} after strain {stretch:.1f}" for sp, v in prof.items()
                          if v[5])
        case_rows.append((c["series"], c["phi"], c["Pe"], c["L"], c["start"], c["time"],
                          c["strain"][-1], *c["f"], *c["q6"], *c["psi6"], *c["first"][[0, 3, 1]],
                          *c["solid"], c["largest"], c["first_solid"],
                          "yes" if c["ordered"] else "no", c["onset"] if c["ordered"] else NAN,
                          stretch, *(v for sp in ("sol", "col") for v in prof[sp][:5]),
                          notes or "-"))
        order_rows += [(c["folder"], s, o[0], o[1], o[3]) for s, o in zip(c["strain"], c["order"])]
        print(f"  {c['folder']:26s} strain {c['strain'][-1]:5.1f}: fraction {c['first'][0]:.2f}"
              f" -> {c['f'][0]:.3f} +- {c['f'][1]:.3f}, Q6/rnd {c['first'][3]:.2f} ->"
              f" {c['q6'][0]:.2f} +- {c['q6'][1]:.2f}, psi6 {c['psi6'][0]:.2f}, solid-like"
              f" {c['first_solid']:.3f} -> {c['solid'][0]:.3f} (largest {c['largest']:.3f});"
              f" {'ordered from strain %.1f' % c['onset'] if c['ordered'] else 'not ordered'};"
              + "".join(f" {sp} p {v[0]:.2g} band/core {v[1]:.2f} +- {v[2]:.2f} ({v[3]} blocks"
                        + (f", {v[5]})" if v[5] else ")") if v[4] else f" {sp}: {v[5]}"
                        for sp, v in prof.items()))
    write_csv(out / "dense_cases.csv",
              ["series", "phi", "Pe", "L", "start", "time", "strain", "fraction", "fraction_se",
               "q6_ratio", "q6_ratio_se", "psi6", "psi6_se", "first_fraction", "first_q6_ratio",
               "first_psi6", "solid_fraction", "solid_fraction_se", "largest_crystallite",
               "first_solid_fraction", "ordered", "ordering_strain", "profile_from_strain",
               "sol_p_linear", "sol_band_core", "sol_band_core_se", "sol_blocks", "sol_modes",
               "col_p_linear", "col_band_core", "col_band_core_se", "col_blocks", "col_modes",
               "note"], case_rows,
              ["s", "g", "g", "d", "d", "g", ".2f", ".4f", ".4f", ".3f", ".3f", ".4f", ".4f",
               ".4f", ".3f", ".4f", ".4f", ".4f", ".4f", ".4f", "s", ".2f", ".2f"]
              + [".3g", ".3f", ".3f", "d", "d"] * 2
              + ["s"])
    write_csv(out / "dense_order.csv", ["tag", "strain", "fraction", "psi6", "q6_ratio"],
              order_rows, ["s", ".3f", ".4f", ".4f", ".3f"])

    # states
    planned = {(s, p, Pe, L): n for s, p, Pe, L, n in STATES}
    by_state = defaultdict(list)
    for c in cases:
        by_state[c["series"], c["phi"], c["Pe"], c["L"]].append(c)
    states = []
    for key in sorted(by_state, key=lambda k: (k[0], -k[1], k[3], k[2])):
        cs = by_state[key]
        f = [c["f"][0] for c in cs]
        states.append(dict(zip(("series", "phi", "Pe", "L"), key), n=len(cs),
                           planned=planned.get(key, 0), ordered=sum(c["ordered"] for c in cs),
                           f=float(np.mean(f)), se=spread_se(f),
                           se_within=float(np.sqrt(sum(c["f"][1] ** 2 for c in cs)) / len(cs)),
                           first=float(np.mean([c["first"][0] for c in cs])),
                           q6=float(np.mean([c["q6"][0] for c in cs])),
                           q6_se=spread_se([c["q6"][0] for c in cs]),
                           solid=float(np.mean([c["solid"][0] for c in cs])),
                           solid_se=spread_se([c["solid"][0] for c in cs]),
                           largest=float(np.mean([c["largest"] for c in cs])),
                           first_solid=float(np.mean([c["first_solid"] for c in cs])),
                           onset=", ".join(f"{c['onset']:.1f}" for c in cs if c["ordered"]) or "-",
                           # the starts' stretches pooled: independent blocks of one state
                           prof={sp: band_test(cs[0]["blocks"][sp][0],
                                               np.concatenate([c["blocks"][sp][1] for c in cs]),
                                               key[3]) for sp in ("sol", "col")}))
    groups = defaultdict(list)
    for s in states:
        groups[s["series"], s["phi"], s["L"]].append(s)
    melt = {}
    for (series, phi, L), ss in groups.items():
        m, se, _ = ref[phi, L]
        melt[series, phi, L] = melting(ss, m + 3 * se)
    print("\nstate                    starts  ordered  end fraction       (within)  first  Q6/rnd"
          "  ordering strains")
    for s in states:
        print(f"  {s['series']} phi {s['phi']:g} L {s['L']:2d} Pe {s['Pe']:<5g}"
              f"  {s['n']}/{s['planned']}     {s['ordered']}/{s['n']}    {s['f']:.3f} +-"
              f" {s['se']:.3f}   ({s['se_within']:.3f})"
              f"  {s['first']:.3f}  {s['q6']:5.2f}   {s['onset']}")
        print("      profiles, starts' stretches pooled:" + "".join(
            f" {sp} p {v[0]:.2g}, band/core {v[1]:.3f} +- {v[2]:.3f} ({v[3]} blocks, {v[4]} modes"
            + (f", {v[5]});" if v[5] else ");") if v[4] else f" {sp}: {v[5]};"
            for sp, v in s["prof"].items()))
    print("\nmelting Pe (end fraction below the isotropic reference + 3 SE):")
    for (series, phi, L), (pe, note) in sorted(melt.items()):
        m, se, _ = ref[phi, L]
        print(f"  {series} phi {phi:g} L {L}: threshold {m + 3 * se:.3f}:"
              f" {'Pe %.3g, ' % pe if np.isfinite(pe) else ''}{note}")
    missing = [k for k in planned if k not in by_state]
    print(f"{len(states)} of {len(planned)} planned states have a finished case"
          + (f"; waiting for {len(missing)}" if missing else ""))
    write_csv(out / "dense_states.csv",
              ["series", "phi", "Pe", "L", "starts", "planned", "ordered", "fraction_ordered",
               "fraction", "fraction_se_starts", "fraction_se_within", "first_fraction",
               "q6_ratio", "q6_ratio_se", "solid_fraction", "solid_fraction_se",
               "largest_crystallite", "first_solid_fraction", "ordering_strains",
               "sol_p_linear", "sol_band_core", "sol_band_core_se", "sol_blocks", "sol_modes",
               "col_p_linear", "col_band_core",
               "col_band_core_se", "col_blocks", "col_modes", "reference", "reference_se",
               "melting_Pe", "melting_note"],
              [(s["series"], s["phi"], s["Pe"], s["L"], s["n"], s["planned"], s["ordered"],
                s["ordered"] / s["n"], s["f"], s["se"], s["se_within"], s["first"], s["q6"],
                s["q6_se"], s["solid"], s["solid_se"], s["largest"], s["first_solid"],
                s["onset"].replace(", ", " "), *s["prof"]["sol"][:5], *s["prof"]["col"][:5],
                *ref[s["phi"], s["L"]][:2],
                *melt[s["series"], s["phi"], s["L"]]) for s in states],
              ["s", "g", "g", "d", "d", "d", "d", ".3f", ".4f", ".4f", ".4f", ".4f", ".3f", ".3f",
               ".4f", ".4f", ".4f", ".4f", "s"]
              + [".3g", ".3f", ".3f", "d", "d"] * 2 + [".4f", ".4f", ".4g", "s"])
    strain_figure(out, cases, ref)
    melting_figure(out, cases, states, ref)
    rows = crystallite_figure(out, cases, states)
    if rows:
        write_csv(out / "fig06_crystallites.csv",
                  ["Pe", "phi", "starts", "solid_fraction", "solid_fraction_se",
                   "largest_crystallite", "start_solid_fraction", "q6_ratio", "q6_ratio_se",
                   "string_fraction", "string_fraction_se", "start_string_fraction", "ordered"],
                  rows, ["g", "g", "d", ".4f", ".4f", ".4f", ".4f", ".3f", ".3f", ".4f", ".4f",
                         ".4f", "d"])
        print("\nlocal crystallites against long-range order (rot, L = 20; starts' spread):")
        for r in rows:
            print(f"  Pe {r[0]:g} phi {r[1]:g} ({r[2]} starts): solid-like {r[3]:.3f} +- {r[4]:.3f}"
                  f" (start {r[6]:.3f}, largest crystallite {r[5]:.3f}), Q6/rnd {r[7]:.2f} +-"
                  f" {r[8]:.2f}, strings {r[9]:.3f} +- {r[10]:.3f} (start {r[11]:.3f}),"
                  f" ordered {r[12]}/{r[2]}")
    print("wrote " + ", ".join(str(out / n) for n in ("dense_cases.csv", "dense_order.csv",
                                                       "dense_states.csv", "fig06_L20.png",
                                                       "fig06_melting.png",
                                                       "fig06_crystallites.png/.csv")))


if __name__ == "__main__":
    main(*sys.argv[1:])
