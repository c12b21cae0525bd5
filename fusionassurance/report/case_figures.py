"""Figures of the corner cases (``runner.py case N``), from the case's
traces and actor logs:

- ``trajectories.png``: every controller's ego path over the lanes, the case
  actors' paths, the ego and actor boxes at the moment of closest approach
  (the paper's Fig. 4, 5 and 7 in one layout);
- case 2 ``potential_control.png``: the obstacle potential at the ego and the
  control outputs over time for the MPC+PF (the paper's Fig. 6);
- case 3 ``lateral.png``: each controller's lateral offset from the lane
  centre through the corner and its distance to the oncoming car (Fig. 7)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ..core.vehicle import VehicleParams
from ..world.network import RoadNetwork
from ..world.route import parse_route
from .draw import COLOURS, draw_box, draw_lanes, plt, save, setup_bev


EGO_LENGTH_M, EGO_WIDTH_M = 4.9, 2.0


def _load(out: Path, entry: dict):
    import pandas as pd  # lazy: loads pandas

    trace = pd.read_parquet(out / entry["trace"]) if entry.get("trace") and (out / entry["trace"]).is_file() else None
    actors = pd.read_csv(out / entry["actors"]) if (out / entry["actors"]).is_file() else None
    return trace, actors


def _closest(trace, actors):
    """(t, ego row, actor row) at the smallest centre distance, or None."""
    if trace is None or actors is None or actors.empty:
        return None
    best = None
    for aid, g in actors.groupby("id"):
        ts = g["t"].to_numpy()
        idx = np.clip(np.searchsorted(trace["t"].to_numpy(), ts), 0, len(trace) - 1)
        ex, ey = trace["x"].to_numpy()[idx], trace["y"].to_numpy()[idx]
        d = np.hypot(g["x"].to_numpy() - ex, g["y"].to_numpy() - ey)
        k = int(np.argmin(d))
        if best is None or d[k] < best[0]:
            best = (d[k], trace.iloc[idx[k]], g.iloc[k])
    return best


def _ego_centre(row) -> tuple[float, float]:
    # trace x, y are the centre of mass; the box centre lies 0.203 m behind it (VehicleParams)

    back = VehicleParams().cog_to_centre_m
    return row["x"] + back * math.cos(row["yaw"]), row["y"] + back * math.sin(row["yaw"])


def _bbox(traces, actor_logs, pad=12.0, focus=None):
    xs, ys = [], []
    for tr in traces:
        if tr is not None:
            xs.append(tr["x"].to_numpy())
            ys.append(tr["y"].to_numpy())
    if focus is not None:
        cx, cy, r = focus
        return cx - r, cy - r, cx + r, cy + r
    xs = np.concatenate(xs) if xs else np.zeros(1)
    ys = np.concatenate(ys) if ys else np.zeros(1)
    return xs.min() - pad, ys.min() - pad, xs.max() + pad, ys.max() + pad


def trajectories_figure(case, result: dict, out: Path, route, network, path: Path, focus_r: float = 28.0) -> str:
    entries = result["controllers"]
    loaded = [_load(out, e) for e in entries]
    # the region of interest: around the closest approach of the first controller with one
    centre = None
    for tr, ac in loaded:
        c = _closest(tr, ac)
        if c is not None:
            centre = (c[1]["x"], c[1]["y"], focus_r)
            break
    bbox = _bbox([tr for tr, _ in loaded], [ac for _, ac in loaded], focus=centre)
    n = len(entries)
    fig, axes = plt.subplots(1, n, figsize=(4.2 * n, 4.6), squeeze=False)
    for k, (entry, (tr, ac)) in enumerate(zip(entries, loaded)):
        ax = axes[0, k]
        setup_bev(ax, bbox)
        draw_lanes(ax, network, bbox)
        ax.plot(route.points[:, 0], route.points[:, 1], color="#999", lw=0.8, ls=":", zorder=1, label="route")
        colour = COLOURS[k % len(COLOURS)]
        if ac is not None and not ac.empty:
            for aid, g in ac.groupby("id"):
                ax.plot(g["x"], g["y"], color="#444", lw=1.0, ls="--", zorder=2, label=f"{aid} path")
        if tr is not None:
            ax.plot(tr["x"], tr["y"], color=colour, lw=1.8, zorder=4, label="ego path")
            for i in range(0, len(tr), 10):  # a box every second, faint
                cx, cy = _ego_centre(tr.iloc[i])
                draw_box(ax, cx, cy, tr["yaw"].iloc[i], EGO_LENGTH_M, EGO_WIDTH_M, colour, alpha=0.06, zorder=2)
        c = _closest(tr, ac)
        if c is not None:
            _, er, arow = c
            cx, cy = _ego_centre(er)
            draw_box(ax, cx, cy, er["yaw"], EGO_LENGTH_M, EGO_WIDTH_M, colour, alpha=0.6, zorder=5)
            draw_box(ax, arow["x"], arow["y"], arow["yaw"], arow["length"], arow["width"], "#333", alpha=0.5, zorder=5)
            ax.annotate(f"t={er['t']:.1f}s", (cx, cy), xytext=(6, 6), textcoords="offset points", fontsize=7)
        for inf in entry["infractions"]:
            if inf["type"].startswith("collision") and tr is not None:
                row = tr.iloc[int(np.argmin(np.abs(tr["t"].to_numpy() - float(inf["t"]))))]
                ax.plot(row["x"], row["y"], marker="X", color="red", ms=10, zorder=6)
        md = entry["min_distance_m"]
        ax.set_title(f"{entry['controller']}: {entry['status']}\nmin distance "
                     f"{'-' if md is None else f'{md:.2f} m'}"
                     f"{', ' + str(sum(i['type'].startswith('collision') for i in entry['infractions'])) + ' collision(s)' if any(i['type'].startswith('collision') for i in entry['infractions']) else ''}",
                     fontsize=9)
        if k == 0:
            ax.legend(fontsize=7, loc="lower left")
    fig.suptitle(f"Case {case.number}: {case.title}", fontsize=11)
    return save(fig, path)


def potential_control_figure(case, result: dict, out: Path, label: str, path: Path) -> str | None:
    """The paper's Fig. 6: obstacle potential at the ego, and the control
    outputs (acceleration, steering), over time."""
    entry = next((e for e in result["controllers"] if e["controller"] == label), None)
    if entry is None:
        return None
    tr, ac = _load(out, entry)
    if tr is None or "dbg_ctrl_potential" not in tr:
        return None
    fig, axes = plt.subplots(3, 1, figsize=(7.5, 6.2), sharex=True)
    axes[0].plot(tr["t"], tr["dbg_ctrl_potential"], color="#d62728")
    axes[0].set_ylabel("obstacle\npotential F_O")
    axes[1].plot(tr["t"], tr["cmd_accel"], label="commanded")
    axes[1].plot(tr["t"], tr["accel"], label="applied", alpha=0.7)
    axes[1].set_ylabel("accel [m/s²]")
    axes[1].legend(fontsize=7)
    axes[2].plot(tr["t"], np.degrees(tr["cmd_steer"]), label="commanded")
    axes[2].plot(tr["t"], np.degrees(tr["steer"]), label="applied", alpha=0.7)
    axes[2].set_ylabel("steer [deg]")
    axes[2].set_xlabel("t [s]")
    ax2 = axes[0].twinx()
    ax2.plot(tr["t"], np.hypot(tr["vx"], tr["vy"]), color="#555", lw=0.8, ls="--")
    ax2.set_ylabel("speed [m/s]", color="#555")
    active = tr[tr["dbg_ctrl_potential"] > 1e-3]
    if len(active):
        t0, t1 = float(active["t"].iloc[0]), float(active["t"].iloc[-1])
        for ax in axes:
            ax.axvspan(t0, t1, color="#fdd", alpha=0.5, lw=0)
        axes[0].set_title(f"Case {case.number}, {label}: the potential rises at t={t0:.1f} s and is gone at "
                          f"t={t1:.1f} s", fontsize=10)
    for ax in axes:
        ax.grid(alpha=0.3)
    return save(fig, path)


def lateral_figure(case, result: dict, out: Path, route, path: Path) -> str | None:
    """Case 3 (Fig. 7): lateral offset from the lane centre along the route
    (left +, the opposite lane begins at +1.75 m) and the distance to the
    oncoming car over time, per controller."""
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    any_line = False
    tmins = []
    for k, entry in enumerate(result["controllers"]):
        tr, ac = _load(out, entry)
        if tr is None:
            continue
        colour = COLOURS[k % len(COLOURS)]
        md = entry["min_distance_m"]
        axes[0].plot(tr["route_s"], tr["lateral_m"], color=colour, label=f"{entry['controller']}")
        if ac is not None and not ac.empty:
            g = ac[ac["id"] == ac["id"].iloc[0]]
            idx = np.clip(np.searchsorted(tr["t"].to_numpy(), g["t"].to_numpy()), 0, len(tr) - 1)
            d = np.hypot(g["x"].to_numpy() - tr["x"].to_numpy()[idx], g["y"].to_numpy() - tr["y"].to_numpy()[idx])
            tmins.append(float(g["t"].to_numpy()[int(np.argmin(d))]))
            axes[1].plot(g["t"], d, color=colour, label=f"{entry['controller']} (min gap {md:.2f} m)"
                         if md is not None else entry["controller"])
        any_line = True
    if not any_line:
        plt.close(fig)
        return None
    axes[0].axhline(1.75, color="#444", ls="--", lw=0.8)
    axes[0].text(axes[0].get_xlim()[0], 1.8, "centre line", fontsize=7)
    axes[0].set_xlabel("route s [m]")
    axes[0].set_ylabel("lateral offset, left + [m]")
    axes[0].set_title("offset from the lane centre")
    axes[1].set_xlabel("t [s]")
    axes[1].set_ylabel("centre distance to the oncoming car [m]")
    axes[1].set_ylim(0, 30)
    if tmins:
        axes[1].set_xlim(min(tmins) - 6.0, max(tmins) + 6.0)
    axes[1].set_title("distance to the oncoming car (legend: min box gap)")
    for ax in axes:
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle(f"Case {case.number}: {case.title}", fontsize=11)
    return save(fig, path)


def case_figures(case, result: dict, out: Path, route) -> list[str]:
    """Write the case's figures into out; returns their paths relative to out."""
    out = Path(out)
    net = RoadNetwork(parse_route(case.route, case.source).net_path)
    paths = [trajectories_figure(case, result, out, route, net, out / "trajectories.png")]
    label = case.figures.get("potential_controller")
    if label:
        paths.append(potential_control_figure(case, result, out, label, out / "potential_control.png"))
    if case.number == 3 or case.figures.get("lateral"):
        paths.append(lateral_figure(case, result, out, route, out / "lateral.png"))
    return [str(Path(p).relative_to(out)) for p in paths if p]
