"""The comparison with the experiments of CASES.md, from the runs' figures.

Mellmann's regime map (Fr = Omega^2 R / g) for the santos speeds, the
slumping oscillation of the balmforth drum, the ding drum's layer and surface
speed, the pohlman end-wall effect (3D). Numbers come from the finest
completed mesh of each (scene, omega); the fixed text (discussion_NAME.md,
written from these runs) follows the tables.
"""
import math
import os

from val_common import fmt

HERE = os.path.dirname(os.path.abspath(__file__))


def finest(runs):
    ok = [r for r in runs if r.ok]
    return ok[-1] if ok else None


def regime_table(g, scenes):
    out = ["| scene | Omega [rad/s] | Fr | Mellmann (Fr ranges) | ours, per mesh (coarse -> fine) | agrees (finest) | "
           "finest: coverage, airborne, avalanches, S | angle [deg] |", "|---|---|---|---|---|---|---|---|"]
    for (scene, omega), runs in g.items():
        if scene not in scenes:
            continue
        r = finest(runs)
        if r is None:
            out.append(f"| {scene} | {omega:g} | - | - | no completed run | - | - | - |")
            continue
        e = r.summary.get("regime_evidence", {})
        v = lambda k: e.get(k, {}).get("value")  # noqa: E731
        verdicts = ", ".join(f"{x.cells}: {x.summary.get('regime') if x.ok else 'failed'}" for x in runs if x.summary)
        out.append(f"| {scene} | {omega:g} | {r.froude():.3g} | {', '.join(e.get('mellmann_expected', []))} | "
                   f"{verdicts} | {fmt(e.get('agrees_with_mellmann'))} | {fmt(v('centrifuging'), '.2f')}, "
                   f"{fmt(v('cataracting'), '.2g')}, {fmt(v('slumping'), 'g')}, {fmt(v('cascading'), '.3f')} | "
                   f"{fmt(r.get('angle_deg'), '.1f')} |")
    return out


def slumping_table(g):
    out = ["| Omega [rad/s] | Fr | cells | regime | theta_start [deg] | theta_stop [deg] | swing [deg] | "
           "period [s] | angle std [deg] | steady |", "|---|---|---|---|---|---|---|---|---|---|"]
    for (scene, omega), runs in g.items():
        if scene != "balmforth":
            continue
        for r in runs:
            if not r.ok:
                continue
            a, b = r.get("theta_start_deg"), r.get("theta_stop_deg")
            out.append(f"| {omega:g} | {r.froude():.2g} | {r.cells} | {r.summary.get('regime')} | {fmt(a, '.2f')} | "
                       f"{fmt(b, '.2f')} | {fmt(a - b, '.2f')} | {fmt(r.get('period'), '.3f')} | "
                       f"{fmt(r.get('angle_std_deg'), '.2f')} | {fmt(r.get('steady'))} |")
    return out


def ding_table(g):
    out = ["| cells | angle [deg] | S | layer depth [mm] | layer / bed depth at mid-chord | surface speed [m/s] | "
           "surface speed / (Omega R) | layer / d_p |", "|---|---|---|---|---|---|---|---|"]
    for (scene, omega), runs in g.items():
        if scene != "ding":
            continue
        for r in runs:
            if not r.ok:
                continue
            d = r.profile("depth")
            # bed depth along the mid-chord normal: the deepest sample that is still in the open drum
            bed = float(max(d["coord"])) if len(d["coord"]) else math.nan
            depth = r.late_mean("flowing_layer_depth")
            us = r.late_mean("surface_velocity_max")
            radius = r.get("radius")
            out.append(f"| {r.cells} | {fmt(r.get('angle_deg'), '.1f')} | {fmt(r.get('s_shape'), '.3f')} | "
                       f"{1e3 * depth:.1f} | {fmt(depth / bed, '.2f')} | {us:.3f} | {us / (omega * radius):.2f} | "
                       f"{depth / 1.5e-3:.1f} |")
    return out


def endwall_table(g):
    out = ["| scene | Omega [rad/s] | cells | angle, symmetry plane [deg] | angle, end wall [deg] | difference [deg] | "
           "end-wall velocity ratio | regime |", "|---|---|---|---|---|---|---|---|"]
    for (scene, omega), runs in g.items():
        for r in runs:
            if r.ok and r.dim == 3:
                a, b = r.get("angle_deg"), r.get("angle_endwall_deg")
                out.append(f"| {scene} | {omega:g} | {r.cells} | {fmt(a, '.2f')} | {fmt(b, '.2f')} | {fmt(b - a, '.2f')} | "
                           f"{fmt(r.get('endwall_velocity_ratio'), '.3f')} | {r.summary.get('regime')} |")
    return out


def discussion(name):
    p = os.path.join(HERE, f"discussion_{name}.md")
    if not os.path.isfile(p):
        return []
    with open(p) as f:
        return [f.read().rstrip(), ""]


def write(g, name):
    scenes = {s for s, _ in g}
    md = ["### Comparison with the experiments", ""]
    if scenes & {"santos", "santos-low"}:
        md += ["Mellmann's regimes against Froude number (verdicts of `classify_regime` at the end of each run):", ""]
        md += regime_table(g, {"santos", "santos-low"}) + [""]
    if "balmforth" in scenes:
        md += ["Balmforth & McElwaine drum, the slumping oscillation (AngleTracker over the last half of the run):", ""]
        md += slumping_table(g) + [""]
    if "ding" in scenes:
        md += ["Ding et al. drum (f = 0.1, Omega = 0.18 rad/s): flowing layer and surface speed:", ""]
        md += ding_table(g) + [""]
    if any(r.dim == 3 for runs in g.values() for r in runs):
        md += ["End walls (3D half drums: the first cell layer is the symmetry plane, the last the end wall):", ""]
        md += endwall_table(g) + [""]
    return md + discussion(name)
