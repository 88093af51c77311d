#!/usr/bin/python3
"""Figures 9-11: shear-induced migration in reverse Poiseuille flow. Every profile is
folded onto the distance s from the nearer channel edge (two halves, each mirrored about
its centreline: dpdrot.flow.fold_halves), and the spread of the four quarters is printed as
the check of that symmetry. Per case:
  - the solvent alone (phi = 0): its viscosity from the parabola of both halves
    (flow.rpf_viscosity) against eta_s of the parameter set, the control;
  - a suspension: the colloid volume fraction phi(s) from the centres' number density
    convolved with the sphere (flow.sphere_volume_fraction), over its bulk value; the
    centre/edge ratio (phi over the central quarter of the half-channel, s in
    [3H/8, H/2], over the quarter at the edges, s in [0, H/8]) by successive quarters of
    the run (the drift towards the steady state); the velocity profile against the
    parabola of the same flow rate, with the bluntness v_max / (1.5 v_mean) (1 for a
    parabola); the zero-shear viscosity of the centre fit (flow.centre_fit);
  - the flow numbers: Pe = (v_max / (H/2)) R^2 / D0, Reynolds rho v_max H / eta and Mach
    v_max / c_s (c_s of the solvent's Groot-Warren equation of state).
  - the stress across the channel (compute stress/rot/atom summed per slab): S_yx against
    the force balance of the measured mass density (flow.rpf_stress_from_density; the
    colloids' mass sits at their centres, so migration bends it), and N1(s), N2(s)
    (fig10_stress.csv).
Writes fig09.png + fig09.csv (phi(s) / phi_bulk of every suspension), fig10.png + fig10.csv
(velocity profiles and their parabolas) and fig11.png + fig11.csv (the centre/edge ratio
against Pe). Errors come from the output blocks of the second half of each run."""

import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "python"))
from dpdrot import (cautious_mean, centre_fit, fold_halves, mean_sem,  # noqa: E402
                    read_ave_chunk, rpf_viscosity, slab_stress, sphere_volume_fraction)
from dpdrot.flow import (channel_halves, first_crossing, fold_contrasts_p,  # noqa: E402
                         fold_symmetry_p, fold_weighted, relaxation_fit,
                         rpf_stress_from_density)
from dpdrot.figure import Figure, arguments  # noqa: E402
from dpdrot.params import D0, ETA_S, R_COLLOID, SOLVENT_DENSITY, value  # noqa: E402
from dpdrot.solvent import groot_warren_sound_speed  # noqa: E402

MASS_DENSITY = SOLVENT_DENSITY    # solvent mass 1 (the set); the colloids are neutrally buoyant
SOLVENT_MASS = 1.0


def read_cases(run):
    cases = []
    for line in (run / "cases.txt").read_text().split("\n"):
        if line.strip():
            phi, phi_actual, accel, dt, W, H, tag = line.split()
            cases.append(dict(phi=float(phi_actual), accel=float(accel), dt=float(dt), W=float(W),
                              H=float(H), tag=tag))
    return cases


def case_file(run, kind, case):
    """A case's output file: <kind>_<tag>.dat in the run folder, or in its own folder when
    the tag is folder/tag (the cases.txt of study.py)."""
    folder, _, tag = case["tag"].rpartition("/")
    return run / folder / f"{kind}_{tag}.dat"


def chunks(run, species, case):
    """(y, number density per block, u_x per block) of one species."""
    return chunks_in_time(run, species, case)[1:]


def chunks_in_time(run, species, case):
    """(the time of each block's end, y, number density per block, u_x per block)."""
    steps, names, data = read_ave_chunk(case_file(run, species, case))
    col = {n: k for k, n in enumerate(names)}
    return (steps * case["dt"], data[0, :, col["Coord1"]], data[:, :, col["density/number"]],
            data[:, :, col["vx"]])


def folded(y, blocks, height, parity):
    """The blocks' mean profile folded: (s, mean, SE, symmetry), SE from the spread of the
    folded blocks, symmetry the rms spread of the four quarters of the mean profile over
    the SE of one unfolded bin (about 1 when the halves agree within noise)."""
    if parity < 0:
        # the box's uniform drift (the halves' masses fluctuate, so the net body force does)
        # enters the halves with opposite signs: remove it before folding
        blocks = blocks - blocks.mean(axis=1, keepdims=True)
    mean, se = mean_sem(blocks, axis=0)
    s, fold, spread = fold_halves(y, mean, height, parity)
    fold_se = mean_sem([fold_halves(y, b, height, parity)[1] for b in blocks], axis=0)[1]
    return s, fold, fold_se, float(np.sqrt(np.mean(spread**2)) / np.sqrt(np.mean(se**2)))


def centre_edge(s, phi, H):
    centre, edge = s >= 3 * H / 8, s < H / 8
    return phi[..., centre].mean(axis=-1) / phi[..., edge].mean(axis=-1)


def measure(run, c):
    height = 2 * c["H"]
    y, n_sol, u_sol = chunks(run, "sol", c)
    late = slice(len(u_sol) // 2, None)
    s, v, v_se, v_spread = folded(y, u_sol[late], height, -1)
    fit = rpf_viscosity(y, u_sol[late].mean(axis=0), height, MASS_DENSITY, c["accel"])
    # its error from the blocks' own fits
    eta_se = mean_sem([rpf_viscosity(y, b, height, MASS_DENSITY, c["accel"]).eta
                       for b in u_sol[late]])[1]
    c.update(s=s, v=v, v_se=v_se, v_spread=v_spread, fit=fit, eta_se=eta_se)
    # the solvent's number density across the channel
    c["n_sol"] = folded(y, n_sol[late], height, +1)[1:3]
    vmax, vmean = v.max(), v.mean()
    c["bluntness"] = vmax / (1.5 * vmean)
    # its error from the blocks (each folded free of the box drift, as in folded)
    late_blocks = u_sol[late] - u_sol[late].mean(axis=1, keepdims=True)
    c["bluntness_se"] = mean_sem([f.max() / (1.5 * f.mean()) for f in
                                  (fold_halves(y, b, height, -1)[1] for b in late_blocks)])[1]
    c["Pe"] = vmax / (c["H"] / 2) * R_COLLOID**2 / D0
    c["u_col"] = (np.full_like(s, np.nan), np.full_like(s, np.nan))
    if c["phi"] > 0:
        times, _, n_col, u_col = chunks_in_time(run, "col", c)
        # the colloids' velocity (their centres per slab), against the solvent's: each slab
        # of each block weighted by its colloid count, in the solvent profile's frame (its
        # slab mean, the drift folded() removes). At phi 0.5 the colloids form layers, and a
        # slab between two is often empty for a whole block; fix ave/chunk writes u_x = 0
        # there, which folded() averaged in as a measured velocity, after its removal of the
        # (colloid) slab mean as minus the box's drift. The box does drift: the net body
        # force is accel times the mass below y = H less the mass above, which the layers
        # keep unequal, so it accelerates (by several v_max over the recorded 600 time units)
        frame = u_sol[late].mean(axis=1, keepdims=True)
        c["u_col"] = fold_weighted(y, u_col[late] - frame, n_col[late], height, -1)[1:3]
        # the colloids' slip: their velocity less the solvent's, weighted by the colloid
        # count of each slab, per block (the flow reverses between halves: signed by the
        # half), over v_max; a rigid sphere in a parabola lags by Faxen's (R^2/6) u'' =
        # (4/3) (R/H)^2 v_max
        half = channel_halves(y, height)[0]
        n_late = n_col[late]
        slip = np.sum(n_late * half * (u_col[late] - u_sol[late]), axis=1) / n_late.sum(axis=1)
        c["slip"] = [v / vmax for v in mean_sem(slip)]
        c["faxen"] = -4.0 / 3.0 * (R_COLLOID / c["H"]) ** 2
        phi_blocks = np.array([sphere_volume_fraction(y, n, R_COLLOID, height) for n in n_col])
        bulk = phi_blocks.mean()
        s, phi, phi_se, phi_spread = folded(y, phi_blocks[late] / bulk, height, +1)
        ratios = [centre_edge(s, folded(y, phi_blocks[q] / bulk, height, +1)[1], c["H"])
                  for q in np.array_split(np.arange(len(phi_blocks)), 4)]
        late_ratio = np.array([centre_edge(s, fold_halves(y, b / bulk, height, 1)[1], c["H"])
                               for b in phi_blocks[late]])
        # the blocks' ratios fluctuate over hundreds of time units, longer than a block
        ratio = cautious_mean(late_ratio)
        c.update(phi_s=phi, phi_se=phi_se, phi_spread=phi_spread, quarters=ratios,
                 ratio=(ratio.mean, ratio.sem), bulk=bulk)
        # the halves' symmetry against the configuration's own count fluctuations (the
        # block noise misses them: the structure relaxes over hundreds of time units)
        dy = y[1] - y[0]
        centres = n_col[late].mean(axis=0) * c["W"] ** 2 * dy
        c["symmetry_p"] = fold_symmetry_p(centres, dy, 2 * R_COLLOID)
        c["contrasts_p"] = fold_contrasts_p(n_col[late] * c["W"] ** 2 * dy, dy, 2 * R_COLLOID)
        # the migration time: the centre/edge ratio of every block against time; the
        # depletion width: where phi / phi_bulk first reaches 1 from the edge
        every = np.array([centre_edge(s, fold_halves(y, b / bulk, height, 1)[1], c["H"])
                          for b in phi_blocks])
        c["migration"] = relaxation_fit(times, every)
        c["ratio_series"] = (times, every)
        widths = [first_crossing(s, fold_halves(y, b / bulk, height, 1)[1])
                  for b in phi_blocks[late]]
        c["depletion"] = (first_crossing(s, phi), mean_sem(widths)[1])
        c["eta0"] = centre_fit(s, v, centre=c["H"] / 2, halfwidth=c["H"] / 4,
                               rho=MASS_DENSITY, g=c["accel"])[0]
    stress_file = case_file(run, "stress", c)
    if stress_file.exists():
        # the measured momentum flux against the force balance's, and N1, N2 across the
        # channel (even in s: N does not change sign with the flow direction)
        _, names, frames = read_ave_chunk(stress_file)
        S = slab_stress(names, frames, c["W"] ** 2 * height / frames.shape[1])
        # the force balance of the measured mass density (the colloids' mass at their
        # centres: migration makes it non-uniform)
        mass = n_sol[late].mean(axis=0) * SOLVENT_MASS
        if c["phi"] > 0:
            mass = mass + chunks(run, "col", c)[1][late].mean(axis=0) * value("m_colloid")
        imposed = rpf_stress_from_density(y, mass, height, c["accel"])
        c["stress_ratio"] = mean_sem([np.sum(b * imposed) / np.sum(imposed**2)
                                      for b in S["yx"][late]])
        c["S_yx"] = folded(y, S["yx"][late] * np.sign(imposed), height, +1)[1:3]
        c["N1_s"] = folded(y, S["N1"][late], height, +1)[1:3]
        c["N2_s"] = folded(y, S["N2"][late], height, +1)[1:3]
        c["S_imposed"] = np.abs(imposed[: len(s)])
        # channel means per block (the slabs of one block are correlated: the box's modes)
        c["N1_mean"] = mean_sem(S["N1"][late].mean(axis=1))
        c["N2_mean"] = mean_sem(S["N2"][late].mean(axis=1))
    eta = c.get("eta0", fit.eta)
    c["Re"] = MASS_DENSITY * vmax * c["H"] / eta
    c["Ma"] = vmax / groot_warren_sound_speed()
    return c


def main(run_dir=".", mode="quick"):
    run = Path(run_dir)
    cases = [measure(run, c) for c in read_cases(run)]
    fig9 = Figure(run, "fig09", "Figure 9: colloid volume fraction across the channel in"
                  " reverse Poiseuille flow (migration towards the centreline)")
    ax9 = fig9.axes(figsize=(5.5, 4))
    fig10 = Figure(run, "fig10", "Figure 10: velocity profile against the parabola of the"
                   " same flow rate")
    ax10 = fig10.axes(figsize=(5.5, 4))
    fig11 = Figure(run, "fig11", "Figure 11: migration against Pe (centre/edge volume"
                   " fraction ratio)")
    ax11 = fig11.axes(figsize=(5.5, 4))
    rows9, rows10, rows11, stress_rows = [], [], [], []
    for c in cases:
        label = f"phi {c['phi']:.2f}, accel {c['accel']:g}"
        fig10.say(f"{label} (W {c['W']:g}, H {c['H']:g}): v_max {c['v'].max():.3f}, Pe"
                  f" {c['Pe']:.1f}, Re {c['Re']:.2f}, Ma {c['Ma']:.3f}, bluntness"
                  f" {c['bluntness']:.3f}; the four quarters of the velocity profile differ"
                  f" by {c['v_spread']:.2f} x their noise")
        u = c["s"] / c["H"]
        parabola = 6 * c["v"].mean() * u * (1 - u)      # the same flow rate, Newtonian
        ax10.errorbar(c["s"], c["v"], yerr=c["v_se"], fmt="o", ms=3, label=label)
        ax10.plot(c["s"], parabola, "--", lw=0.8)
        rows10 += [(c["phi"], c["accel"], si, vi, ei, pi, ni, nie, ui, uie)
                   for si, vi, ei, pi, ni, nie, ui, uie in
                   zip(c["s"], c["v"], c["v_se"], parabola, *c["n_sol"], *c["u_col"])]
        if c["phi"] > 0:
            fig10.say(f"{label}: colloid slip (velocity less the solvent's, colloid-weighted, "
                      f"over v_max) {c['slip'][0]:+.4f} +- {c['slip'][1]:.4f} against Faxen's "
                      f"{c['faxen']:+.4f} for a rigid sphere in the parabola; solvent density "
                      f"{c['n_sol'][0].min():.3f}-{c['n_sol'][0].max():.3f} (lower where "
                      f"colloids gather)")
        if "stress_ratio" in c:
            k, k_se = c["stress_ratio"]
            fig10.say(f"{label}: measured S_yx (compute stress/rot/atom per slab) / the force "
                      f"balance of the measured mass density = {k:.4f} +- {k_se:.4f} ({(k - 1) / k_se:+.1f} SE "
                      f"from 1); channel-mean N1 = {c['N1_mean'][0]:+.4f} +- "
                      f"{c['N1_mean'][1]:.4f}, N2 = {c['N2_mean'][0]:+.4f} +- {c['N2_mean'][1]:.4f}")
            stress_rows += [(c["phi"], c["accel"], si, a, b, imp, n1, n1e, n2, n2e)
                            for si, a, b, imp, n1, n1e, n2, n2e in
                            zip(c["s"], *c["S_yx"], c["S_imposed"], *c["N1_s"], *c["N2_s"])]
        if c["phi"] == 0:
            fig10.compare(f"solvent viscosity from its parabola ({label})", c["fit"].eta,
                          target=ETA_S, se=c["eta_se"], what="eta_s of the set")
            rows11.append((0.0, c["accel"], c["Pe"], np.nan, np.nan, c["bluntness"], c["Ma"],
                           c["fit"].eta, c["eta_se"], *c.get("stress_ratio", (np.nan, np.nan)),
                           np.nan, np.nan, np.nan, np.nan, np.nan))
            continue
        fig9.say(f"{label}: centre/edge phi ratio {c['ratio'][0]:.3f} +- {c['ratio'][1]:.3f}"
                 f" over the second half; by quarter of the run "
                 + ", ".join(f"{r:.3f}" for r in c["quarters"])
                 + f"; the four quarters of phi(y) differ by {c['phi_spread']:.2f} x their"
                 f" block noise, symmetry p = {c['symmetry_p']:.3g} against the configuration's"
                 f" count fluctuations (fold_symmetry_p), p = {c['contrasts_p'][0]:.3g} from the"
                 f" blocks' contrasts in up to 8 batches (fold_contrasts_p; the batch means' lag-1"
                 f" correlation {c['contrasts_p'][1]:+.2f});"
                 f" eta0 of the centre fit {c['eta0']:.2f}")
        m = c["migration"]
        fig9.say(f"{label}: migration time (exponential approach of the centre/edge ratio, "
                 f"every block) " + (f"tau = {m[2]:.0f} +- {m[3]:.0f} time units towards "
                                     f"{m[0]:.3f} +- {m[1]:.3f} (run {c['ratio_series'][0][-1]:.0f})"
                                     if m else "not resolved") +
                 f"; depletion width (phi / phi_bulk < 1 from the edge) {c['depletion'][0]:.2f}"
                 f" +- {c['depletion'][1]:.2f} = {c['depletion'][0] / c['H']:.3f} H")
        ax9.errorbar(c["s"] / c["H"], c["phi_s"], yerr=c["phi_se"], fmt="o-", ms=3, label=label)
        rows9 += [(c["phi"], c["accel"], c["Pe"], si / c["H"], p, e)
                  for si, p, e in zip(c["s"], c["phi_s"], c["phi_se"])]
        rows11.append((c["phi"], c["accel"], c["Pe"], *c["ratio"], c["bluntness"], c["Ma"],
                       c["eta0"], np.nan, *c.get("stress_ratio", (np.nan, np.nan)),
                       c["phi_spread"], c["symmetry_p"], c["contrasts_p"][0], *c["slip"]))
        ax11.errorbar([c["Pe"]], [c["ratio"][0]], yerr=[c["ratio"][1]], fmt="o", label=label)
    suspensions = [c for c in cases if c["phi"] > 0]
    controls = {c["accel"]: c for c in cases if c["phi"] == 0}
    for c in suspensions:
        ref = controls.get(c["accel"])
        if ref is not None:
            d = c["bluntness"] - ref["bluntness"]
            dse = np.hypot(c["bluntness_se"], ref["bluntness_se"])
            fig10.say(f"paper: the suspension's profile is flattened at the centre: phi "
                      f"{c['phi']:.2f}, accel {c['accel']:g}: bluntness {c['bluntness']:.4f} +- "
                      f"{c['bluntness_se']:.4f} against the solvent's {ref['bluntness']:.4f} +- "
                      f"{ref['bluntness_se']:.4f} at the same force: {d:+.4f} +- {dse:.4f} "
                      f"({d / dse:+.1f} SE)")
    for c in suspensions:
        r, se = c["ratio"]
        fig9.say(f"paper: enriched at the centre, depleted at the walls: phi {c['phi']:.2f},"
                 f" Pe {c['Pe']:.1f}: centre/edge {r:.3f} +- {se:.3f} "
                 + ("(enriched beyond 3 SE)" if r - 1 > 3 * se else "(undecided within 3 SE)"))
    ax9.axhline(1, color="k", lw=0.6)
    ax9.set_xlabel("s / H (distance from the channel edge)")
    ax9.set_ylabel("phi / phi_bulk")
    ax9.legend(fontsize=7)
    ax10.set_xlabel("s (distance from the channel edge)")
    ax10.set_ylabel("u_x (folded)")
    ax10.legend(fontsize=7)
    ax11.axhline(1, color="k", lw=0.6)
    ax11.set_xscale("log")
    ax11.set_xlabel("Pe = (v_max / (H/2)) R^2 / D0")
    ax11.set_ylabel("centre / edge volume fraction")
    fig9.save(["phi", "accel", "Pe", "s_over_H", "phi_over_bulk", "se"], rows9,
              fmt=[".4f", "g", ".3f", ".4f", ".4f", ".4f"])
    fig10.save(["phi", "accel", "s", "u_x", "se", "parabola", "n_solvent", "n_solvent_se",
                "u_colloid", "u_colloid_se"], rows10,
               fmt=[".4f", "g", ".4f", ".5f", ".5f", ".5f", ".4f", ".4f", ".5f", ".5f"])
    if stress_rows:
        fig10.table("stress", ["phi", "accel", "s", "S_yx", "S_yx_se", "S_yx_imposed", "N1",
                               "N1_se", "N2", "N2_se"], stress_rows)
    fig11.save(["phi", "accel", "Pe", "centre_edge", "centre_edge_se", "bluntness", "Ma",
                "eta", "eta_se", "stress_balance", "stress_balance_se", "phi_symmetry",
                "phi_symmetry_p", "phi_contrasts_p", "slip", "slip_se"], rows11,
               fmt=[".4f", "g", ".3f", ".4f", ".4f", ".4f", ".4f", ".4f", ".4f", ".4f", ".4f",
                    ".3f", ".3g", ".3g", ".4f", ".4f"])
    return cases


if __name__ == "__main__":
    main(*arguments())
