#!/usr/bin/python3
"""Figure 5: colloid pair distributions g in the flow (x,y), shear (x,z) and neutral (y,z)
planes of a sheared suspension, one row of images per Peclet number, over a window of
6 x 6 diameters (pairs within a slab of one diameter around the plane, sheared images
through the box tilt). Writes fig05.png, fig05.csv (the images) and fig05_shell.csv (the
first-shell numbers) and prints, per Pe:
  - <sin 2 theta> of the first-shell pairs in each plane (0 when isotropic; in the flow
    plane negative when pairs accumulate along the compressional axis, 135 degrees, and
    deplete along the extensional one, 45 degrees);
  - g over the flow plane's compressional (90-180 degrees) and extensional (0-90) quadrants
    of the first shell and their ratio;
  - the solvent and colloid temperatures (peculiar, temp/deform);
  - layering along the gradient: the colloids' density-wave structure factor S(k_n) along
    y and along the neutral z at the n where their mean peaks (structure.layer_structure;
    1 for random positions, of order N for layers), and the layer spacing L / n
    (fig05_layers.csv): a layering of the flow is S_y far above S_z at the same n.
Errors: each run's mean of the per-frame values has the error of its integrated
autocorrelation time (stats.correlated_mean; "independent samples" says how many the run
holds); a Pe with three or more replicas (independent builds) takes the larger of the
replicas' spread and that, since at low Pe the contact structure relaxes only by
diffusion, over tens of time units, and one run cannot see its own slow fluctuations.
The paper's claims tested: an isotropic ring at low Pe; at higher Pe the (x,y) anisotropy
grows with Pe with the sign of compressional-axis accumulation; (x,z) and (y,z) stay
isotropic. Stokesian dynamics (Foss & Brady 2000; Morris & Katyal 2002) gives the same
sign, with the compressional contact value growing like Pe^0.7 at Pe >> 1."""

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "python"))
from dpdrot import (combine_replicas, correlated_mean, ratio_error, read_ave_time,  # noqa: E402
                    read_dump_cells, read_dump_frames)
from dpdrot.figure import Figure, arguments  # noqa: E402
from dpdrot.params import R_COLLOID  # noqa: E402
from dpdrot.structure import (contact_angles, layer_structure, plane_pair_distribution,  # noqa: E402
                              sector_pair_density)

PLANES = ("xy", "xz", "yz")
PLANE_NAMES = {"xy": "flow (x,y)", "xz": "shear (x,z)", "yz": "neutral (y,z)"}
# the first shell of g(r) in units of R: from just inside contact (the soft wall lets
# pairs reach 1.8 R) to the first minimum's inner flank
SHELL = (1.8, 2.5)
CONTACT = (1.8, 2.1)   # the contact peak alone (the soft wall lets pairs reach 1.8 R)
WINDOW = 3.0           # half-width of the images in diameters (a 6 x 6 window)
NBINS = 24
LAYER_MIN_SPACING = 1.0   # shortest density wave examined, in R (layers touch at about 1.6 R)


def case_path(run, tag, kind, suffix):
    """A case's file kind_<tag><suffix>; a tag may carry its case folder (a study's
    cases.txt, dpdrot.study.run_cases: folder/tag)."""
    tag = Path(tag)
    return run / tag.parent / f"{kind}_{tag.name}{suffix}"


def read_cases(run):
    """The runs of cases.txt grouped by Pe: one dict per Pe with its replicas."""
    by_pe = {}
    for line in (run / "cases.txt").read_text().split("\n"):
        if line.strip():
            Pe, replica, gdot, phi, dt, L, tag = line.split()
            case = by_pe.setdefault(float(Pe), dict(Pe=float(Pe), gdot=float(gdot), dt=float(dt),
                                                    L=float(L), phi=[], tags=[]))
            case["phi"].append(float(phi))
            case["tags"].append(tag)
    return [by_pe[k] for k in sorted(by_pe)]


def replica_numbers(frames, boxes):
    """Per plane the mean of <sin 2 theta> of one run; in the flow plane the quadrant g's."""
    out = {}
    for plane in PLANES:
        angles = contact_angles(frames, boxes, plane=plane, shell=SHELL)
        out[f"sin2_{plane}"] = correlated_mean(angles.frame["sin2"])
    for name, sector in (("comp", (90.0, 180.0)), ("ext", (0.0, 90.0))):
        out[f"g_{name}"] = correlated_mean(sector_pair_density(frames, boxes, shell=SHELL,
                                                               sector=sector))
    # at contact, within 22.5 degrees of each axis (the boundary layer Stokesian dynamics
    # describes)
    for name, sector in (("contact_comp", (112.5, 157.5)), ("contact_ext", (22.5, 67.5))):
        out[f"g_{name}"] = correlated_mean(sector_pair_density(frames, boxes, shell=CONTACT,
                                                               sector=sector))
    return out


def layering(runs, L):
    """runs: one (frames, boxes) per replica. The density waves along y (gradient) and z
    (neutral) at the n where their pooled mean peaks (the same n for both, so that the
    choice favours neither): (n, spacing in 2R, S_y, S_z) with S per run from
    correlated_mean and combined over replicas."""
    n_max = int(L / (LAYER_MIN_SPACING * R_COLLOID))
    per_run = [(layer_structure(f, b, 1, n_max), layer_structure(f, b, 2, n_max)) for f, b in runs]
    mean = np.mean([sy.mean(axis=0) + sz.mean(axis=0) for sy, sz in per_run], axis=0)
    n = int(np.argmax(mean)) + 1
    sy = combine_replicas([correlated_mean(a[:, n - 1]) for a, _ in per_run])
    sz = combine_replicas([correlated_mean(b[:, n - 1]) for _, b in per_run])
    return n, L / n / (2 * R_COLLOID), sy, sz


def main(run_dir=".", mode="quick"):
    run = Path(run_dir)
    cases = read_cases(run)
    fig = Figure(run, "fig05", "Figure 5: pair distributions in the flow, shear and neutral "
                 "planes under shear (first-shell anisotropy against the paper's claims)")
    axes = fig.axes(ncols=3, nrows=len(cases), figsize=(9.5, 3.1 * len(cases)), squeeze=False)
    image_rows, shell_rows, layer_rows = [], [], []
    for row, c in zip(axes, cases):
        frames, boxes, per_run, t_sol, t_col, runs = [], [], [], [], [], []
        for tag in c["tags"]:
            f = read_dump_frames(case_path(run, tag, "colloids", ".dump"), ["x", "y", "z"])
            b = read_dump_cells(case_path(run, tag, "colloids", ".dump"))
            frames += list(f)
            boxes += b
            per_run.append(replica_numbers(f, b))
            runs.append((f, b))
            names, temps = read_ave_time(case_path(run, tag, "temps", ".dat"))
            t_sol.append(correlated_mean(temps[:, names.index("c_tsol")]))
            t_col.append(correlated_mean(temps[:, names.index("c_tcol")]))
        n = {k: combine_replicas([r[k] for r in per_run]) for k in per_run[0]}
        ratio, ratio_se = ratio_error(n["g_comp"].mean, n["g_comp"].sem,
                                      n["g_ext"].mean, n["g_ext"].sem)
        c.update(n, ratio=(ratio, ratio_se))
        t_sol, t_col = combine_replicas(t_sol), combine_replicas(t_col)
        c["layers"] = n_wave, spacing, s_y, s_z = layering(runs, c["L"])
        layer_rows.append((c["Pe"], c["L"], len(runs), n_wave, spacing, s_y.mean, s_y.sem,
                           s_z.mean, s_z.sem))
        fig.say(f"Pe = {c['Pe']:g} (gdot {c['gdot']:.4g}, phi {np.mean(c['phi']):.3f}, L"
                f" {c['L']:g}, {len(c['tags'])} replicas, {len(frames)} frames): T_sol {t_sol},"
                f" T_col {t_col}")
        fig.say("  independent samples of <sin 2 theta> (x,y) per run: "
                + ", ".join(str(r["sin2_xy"].nblocks) for r in per_run)
                + "; replica means " + ", ".join(f"{r['sin2_xy'].mean:+.3f}" for r in per_run))
        for plane in PLANES:
            v = n[f"sin2_{plane}"]
            fig.say(f"  <sin 2 theta> {PLANE_NAMES[plane]:14s} {v.mean:+.4f} +- {v.sem:.4f}"
                    f" ({v.mean / v.sem:+.1f} SE)")
        fig.say(f"  flow-plane first shell: g compressional {n['g_comp']}, extensional"
                f" {n['g_ext']}, ratio {ratio:.3f} +- {ratio_se:.3f}")
        fig.say(f"  density waves at n = {n_wave} (spacing {spacing:.2f} x 2R, L {c['L']:g}):"
                f" S along y (gradient) {s_y}, along z (neutral) {s_z}; y - z"
                f" {(s_y.mean - s_z.mean) / np.hypot(s_y.sem, s_z.sem):+.1f} SE")
        for plane in PLANES:
            v = n[f"sin2_{plane}"]
            shell_rows.append((c["Pe"], plane, v.mean, v.sem,
                               *((n["g_comp"].mean, n["g_comp"].sem, n["g_ext"].mean,
                                  n["g_ext"].sem) if plane == "xy" else (np.nan,) * 4),
                               t_sol.mean, t_col.mean))
        for ax, plane in zip(row, PLANES):
            centres, g = plane_pair_distribution(frames, boxes, plane, R_COLLOID,
                                                 WINDOW * 2 * R_COLLOID, NBINS)
            d = centres / (2 * R_COLLOID)
            half = d[1] - d[0]
            image = ax.imshow(g.T, origin="lower", vmin=0, vmax=3, cmap="viridis",
                              extent=(d[0] - half / 2, d[-1] + half / 2) * 2)
            a, b = plane
            ax.set_xlabel(f"{a} / 2R")
            ax.set_ylabel(f"{b} / 2R")
            ax.set_title(f"Pe = {c['Pe']:g}, {PLANE_NAMES[plane]}", fontsize=9)
            if plane == PLANES[-1]:
                fig.fig.colorbar(image, ax=ax, shrink=0.8, label="g")
            image_rows += [(c["Pe"], plane, d1, d2, g[i, j]) for i, d1 in enumerate(d)
                           for j, d2 in enumerate(d)]
    claims(fig, cases)
    fig.table("shell", ["Pe", "plane", "sin2", "sin2_se", "g_comp", "g_comp_se", "g_ext",
                        "g_ext_se", "T_sol", "T_col"], shell_rows,
              fmt=["g", "s", ".5f", ".5f", ".4f", ".4f", ".4f", ".4f", ".4f", ".4f"])
    fig.table("layers", ["Pe", "L", "replicas", "n", "spacing_over_2R", "S_y", "S_y_se", "S_z",
                         "S_z_se"], layer_rows,
              fmt=["g", "g", "d", "d", ".3f", ".3f", ".3f", ".3f", ".3f"])
    fig.save(["Pe", "plane", "d1_over_2R", "d2_over_2R", "g"], image_rows,
             fmt=["g", "s", ".4f", ".4f", ".4f"])
    return cases


def claims(fig, cases):
    """The paper's statements as numbers: low-Pe isotropy, growth of the compressional
    accumulation with Pe, isotropy of the other planes; the Stokesian-dynamics exponent."""
    low, high = cases[0], cases[-1]
    s_low, s_high = low["sin2_xy"], high["sin2_xy"]
    fig.say(f"paper: isotropic ring at low Pe: <sin 2 theta>(x,y) at Pe = {low['Pe']:g} is"
            f" {s_low.mean:+.4f} +- {s_low.sem:.4f}, "
            + ("isotropic within 3 SE" if abs(s_low.mean) < 3 * s_low.sem
               else "NOT isotropic beyond 3 SE"))
    growth = s_low.mean - s_high.mean
    growth_se = np.hypot(s_low.sem, s_high.sem)
    fig.say(f"paper: anisotropy grows with Pe, compressional accumulation: <sin 2 theta>(x,y)"
            f" falls by {growth:+.4f} +- {growth_se:.4f} from Pe = {low['Pe']:g} to"
            f" {high['Pe']:g} ({growth / growth_se:+.1f} SE): "
            + ("reproduced" if growth > 3 * growth_se and s_high.mean < -3 * s_high.sem
               else "NOT reproduced beyond 3 SE"))
    for plane in ("xz", "yz"):
        worst = max(abs(c[f"sin2_{plane}"].mean) / c[f"sin2_{plane}"].sem for c in cases)
        fig.say(f"paper: {PLANE_NAMES[plane]} stays isotropic: largest |<sin 2 theta>| over the"
                f" Pe's {worst:.1f} SE")
    for c in cases:
        comp, ext = c["g_contact_comp"], c["g_contact_ext"]
        fig.say(f"contact (1.8-2.1 R) g at Pe = {c['Pe']:g}: compressional axis +-22.5 deg"
                f" {comp}, extensional {ext}")
    if len(cases) >= 2:
        a, b = cases[-2], cases[-1]
        ga, gb = a["g_contact_comp"], b["g_contact_comp"]
        slope = np.log(gb.mean / ga.mean) / np.log(b["Pe"] / a["Pe"])
        slope_se = np.hypot(ga.sem / ga.mean, gb.sem / gb.mean) / np.log(b["Pe"] / a["Pe"])
        fig.say(f"Stokesian dynamics (Morris & Katyal 2002): the compressional contact value"
                f" grows like Pe^0.7 at Pe >> 1; here as Pe^{slope:.2f} +- {slope_se:.2f} from"
                f" Pe = {a['Pe']:g} to {b['Pe']:g}")


if __name__ == "__main__":
    main(*arguments())
