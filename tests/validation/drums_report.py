"""One report section for drum scenes run on a ladder of meshes.

For every (scene, omega): the cross-section at the end of the finest run, a
figure with angle against time, the mid-chord depth profile, the surface
velocity profile and the mesh convergence (error against the finest mesh vs
wall time), the table of the figures per mesh and the convergence table.
Then the comparison with the experiments (comparisons.py).
  drums_report.py --mode M --out OUTDIR --runs LIST --name NAME --title T
"""
import argparse
import datetime
import math
import os
import shutil

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import comparisons  # noqa: E402
from val_common import FIGURES, evidence, fmt, groups, load_runs  # noqa: E402

LABELS = {"angle_deg": "angle", "surface_velocity_max": "surface speed", "flowing_layer_depth": "layer depth"}


def tag(scene, omega):
    return f"{scene}_w{omega:g}".replace(".", "p")


def late_figures(r):
    return {k: r.late_mean(k) for k in FIGURES}


def convergence_rows(runs):
    ok = [r for r in runs if r.ok]
    if len(ok) < 2:
        return []
    ref = late_figures(ok[-1])
    rows = []
    for r in ok[:-1]:
        f = late_figures(r)
        err = {}
        for k in FIGURES:
            d = abs(f[k] - ref[k])
            err[k] = d if k == "angle_deg" else d / abs(ref[k]) if ref[k] else math.nan
        rows.append((r, f, err))
    return rows


def legend(a):
    if a.get_legend_handles_labels()[0]:
        a.legend(fontsize=7)


def plot_group(runs, png):
    three = any(r.dim == 3 for r in runs)
    fig, ax = plt.subplots(1, 5 if three else 4, figsize=(21 if three else 17, 3.8))
    for r in runs:
        if not r.ok:  # a failed run is in the table, not in the pictures
            continue
        lab = f"{r.cells} cells"
        ax[0].plot(r.series("t"), r.series("angle_deg"), lw=0.8, label=lab)
        d = r.profile("depth")
        g = d["alpha"] >= 0.5 if len(d["coord"]) else []
        if np.any(g):  # the samples in grains (above the surface they sample air)
            ax[1].plot(d["u_total"][g], d["coord"][g], "-", lw=1, label=lab + " lab")
            ax[1].plot(d["u_minus_rigid"][g], d["coord"][g], ":", lw=1, color=ax[1].lines[-1].get_color())
        s = r.profile("surface")
        if len(s["coord"]):
            ax[2].plot(s["coord"], s["u_total"], lw=1, label=lab)
    if three:
        for r in runs:
            z = r.profile("axial") if r.ok else {"coord": []}
            if len(z["coord"]):
                ax[4].plot(z["coord"], z["u_total"], "o-", ms=3, lw=1, label=f"{r.cells} cells")
        ax[4].set(xlabel="z [m] (0: symmetry plane)", ylabel="downhill velocity [m/s]",
                  title="axial profile at mid-chord")
        legend(ax[4])
    ax[0].set(xlabel="t [s]", ylabel="angle [deg]", title="dynamic angle")
    ax[1].invert_yaxis()
    ax[1].axvline(0, color="k", lw=0.5)
    ax[1].set(xlabel="downhill velocity [m/s] (dotted: minus rigid rotation)", ylabel="depth below the surface [m]",
              title="mid-chord depth profile")
    ax[2].set(xlabel="chord coordinate [m]", ylabel="downhill velocity [m/s]", title="surface velocity (1 cell deep)")
    rows = convergence_rows(runs)
    if rows:
        wt = [r.get("wall_time") for r, _, _ in rows]
        for k, m in zip(FIGURES, "osd"):
            e = [max(err[k], 1e-6) for _, _, err in rows]
            unit = " [deg]" if k == "angle_deg" else " [rel]"
            ax[3].semilogy(wt, e, m + "-", label=LABELS[k] + unit)
        for (r, _, _), x in zip(rows, wt):
            ax[3].annotate(str(r.cells), (x, max(rows[0][2]["angle_deg"], 1e-6)), fontsize=7)
        ax[3].set(xlabel="wall time [s]", ylabel="|error| vs finest mesh", title="mesh convergence")
        legend(ax[3])
    else:  # one completed mesh: nothing to compare, say so instead of an empty frame
        ax[3].set(title="mesh convergence", xticks=[], yticks=[])
        ax[3].text(0.5, 0.5, "one completed mesh:\nno convergence to show", ha="center", va="center",
                   transform=ax[3].transAxes)
    for a in ax[:3]:
        legend(a)
    fig.tight_layout()
    fig.savefig(png, dpi=70)
    plt.close(fig)


def figures_table(runs):
    out = ["| cells | open | regime | evidence | angle [deg] | std | S | layer [mm] | surf [m/s] | airborne | "
           "coverage | steady | mass drift | wall [s] | mean dt [ms] | steps |",
           "|" + "---|" * 16]
    for r in runs:
        if not r.summary:
            out.append(f"| {r.cells} | - | no output (see {r.path}/run.log) |" + " |" * 13)
            continue
        s = r.summary
        regime = s.get("regime") if r.ok else f"{s.get('status', '?')[:40]}; so far {s.get('regime_so_far', '?')}"
        out.append("| " + " | ".join([
            str(r.cells), fmt(s.get("open_cells"), "d"), regime, evidence(r), fmt(s.get("angle_deg"), ".2f"),
            fmt(s.get("angle_std_deg"), ".2f"), fmt(s.get("s_shape"), ".3f"),
            fmt(1e3 * r.late_mean("flowing_layer_depth"), ".1f"), fmt(r.late_mean("surface_velocity_max"), ".3f"),
            fmt(s.get("airborne_fraction"), ".2g"), fmt(s.get("wall_coverage"), ".2f"), fmt(s.get("steady")),
            fmt(s.get("mass_drift"), ".1e"), fmt(s.get("wall_time"), ".0f"),
            fmt(1e3 * s.get("dt", {}).get("mean", math.nan), ".2f"), fmt(s.get("steps"), "d")]) + " |")
    return out


def convergence_table(runs):
    rows = convergence_rows(runs)
    if not rows:
        return ["(fewer than two completed meshes: no convergence table)"]
    ref = [r for r in runs if r.ok][-1]
    f = late_figures(ref)
    out = [f"Reference: the finest mesh, {ref.cells} cells ({fmt(ref.get('wall_time'), '.0f')} s wall): angle "
           f"{fmt(f['angle_deg'], '.2f')} deg, surface speed {fmt(f['surface_velocity_max'], '.3f')} m/s, layer depth "
           f"{fmt(1e3 * f['flowing_layer_depth'], '.1f')} mm (means over the last half of each run; - where no "
           "surface was found).", "",
           "| cells | wall [s] | angle [deg] | err [deg] | surface [m/s] | rel err | depth [mm] | rel err |",
           "|---|---|---|---|---|---|---|---|"]
    for r, v, e in rows:
        out.append(f"| {r.cells} | {fmt(r.get('wall_time'), '.0f')} | {fmt(v['angle_deg'], '.2f')} | "
                   f"{fmt(e['angle_deg'], '.2f')} | {fmt(v['surface_velocity_max'], '.3f')} | "
                   f"{fmt(e['surface_velocity_max'], '.2f')} | {fmt(1e3 * v['flowing_layer_depth'], '.1f')} | "
                   f"{fmt(e['flowing_layer_depth'], '.2f')} |")
    return out


def main():
    ap = argparse.ArgumentParser()
    for k in ("--mode", "--out", "--runs", "--name", "--title"):
        ap.add_argument(k, required=True)
    a = ap.parse_args()
    runs = load_runs(a.runs)
    rep = os.path.join(a.out, "report")
    os.makedirs(rep, exist_ok=True)
    now = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    total = sum(r.get("wall_time", 0) for r in runs if r.summary)
    md = [f"## {a.title}", "",
          f"Mode `{a.mode}`, assembled {now}: {len(runs)} runs, {sum(r.ok for r in runs)} completed, "
          f"{total:.0f} s of drum_kokkos wall time in all (1 rank each; the machine was shared, so wall times "
          "carry the load of other jobs). Figures: angle, S-shape (`S`), airborne fraction, wall coverage and "
          "regime from summary.json at the end; layer depth and surface speed are means over the last half of "
          "timeseries.csv. Evidence: wall coverage, airborne fraction, avalanche count, S-shape "
          "(docs/diagnostics.md).", ""]
    g = groups(runs)
    md += comparisons.write(g, a.name)
    for (scene, omega), rs in g.items():
        t = f"{a.name}_{tag(scene, omega)}"
        fr = next((r.froude() for r in rs if r.summary), math.nan)
        md += [f"### {scene}, Omega = {omega:g} rad/s (Fr = {fmt(fr, '.3g')}, {rs[0].dim}D)", ""]
        finest = [r for r in rs if r.summary]
        pic = finest[-1].last_section_png() if finest else None
        if pic:
            shutil.copy(pic, os.path.join(rep, t + "_section.png"))
            md += [f"![section]({'report/' + t + '_section.png'})", ""]
        plot_group(rs, os.path.join(rep, t + ".png"))
        md += [f"![angle, profiles, convergence]({'report/' + t + '.png'})", ""]
        md += figures_table(rs) + [""] + convergence_table(rs) + [""]
    with open(os.path.join(a.out, a.name + ".md"), "w") as f:
        f.write("\n".join(md) + "\n")


if __name__ == "__main__":
    main()
