"""Bar charts of batch summaries as self-contained SVG: DS (with the
spread over seeds as an error bar) per run x agent, and DS per town."""

from __future__ import annotations

from html import escape

PALETTE = ("#4c72b0", "#dd8452", "#55a868", "#c44e52", "#8172b3", "#937860", "#da8bc3", "#8c8c8c")


def _groups(summaries: dict[str, dict]) -> dict[str, dict]:
    return {(f"{label} / {agent}" if len(s["agents"]) > 1 or len(summaries) > 1 else agent): g
            for label, s in summaries.items() for agent, g in s["agents"].items() if g.get("n")}


def bar_chart(title: str, categories: list[str], series: dict[str, list[float | None]],
              errors: dict[str, list[float]] | None = None, y_max: float = 100.0, y_label: str = "DS") -> str:
    """Grouped bars: one group per category, one bar per series."""
    w_bar, gap, left, top, h = 18, 14, 56, 36, 220
    n_s = max(1, len(series))
    group_w = n_s * w_bar + gap
    width = left + max(1, len(categories)) * group_w + 20 + 150
    height = top + h + 90
    y = lambda v: top + h - h * max(0.0, min(v, y_max)) / y_max  # noqa: E731
    out = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" font-family="sans-serif" '
           f'font-size="11">', f'<text x="{left}" y="20" font-size="14">{escape(title)}</text>']
    for k in range(0, 6):
        v = y_max * k / 5
        out.append(f'<line x1="{left}" x2="{width - 160}" y1="{y(v):.1f}" y2="{y(v):.1f}" stroke="#ddd"/>'
                   f'<text x="{left - 6}" y="{y(v) + 4:.1f}" text-anchor="end">{v:g}</text>')
    out.append(f'<text x="14" y="{top + h / 2}" transform="rotate(-90 14 {top + h / 2})" text-anchor="middle">'
               f'{escape(y_label)}</text>')
    for ci, cat in enumerate(categories):
        x0 = left + gap / 2 + ci * group_w
        for si, (name, vals) in enumerate(series.items()):
            v = vals[ci]
            if v is None:
                continue
            x = x0 + si * w_bar
            out.append(f'<rect x="{x:.1f}" y="{y(v):.1f}" width="{w_bar - 2}" height="{top + h - y(v):.1f}" '
                       f'fill="{PALETTE[si % len(PALETTE)]}"><title>{escape(name)} {escape(cat)}: {v:.2f}</title></rect>')
            e = (errors or {}).get(name, [0.0] * len(vals))[ci]
            if e:
                xc = x + (w_bar - 2) / 2
                out.append(f'<line x1="{xc:.1f}" x2="{xc:.1f}" y1="{y(v + e):.1f}" y2="{y(v - e):.1f}" stroke="#222"/>')
        out.append(f'<text x="{x0 + n_s * w_bar / 2:.1f}" y="{top + h + 14}" text-anchor="end" '
                   f'transform="rotate(-35 {x0 + n_s * w_bar / 2:.1f} {top + h + 14})">{escape(cat)}</text>')
    for si, name in enumerate(series):
        ly = top + 14 * si
        out.append(f'<rect x="{width - 150}" y="{ly}" width="10" height="10" fill="{PALETTE[si % len(PALETTE)]}"/>'
                   f'<text x="{width - 136}" y="{ly + 9}">{escape(name)}</text>')
    out.append("</svg>\n")
    return "\n".join(out)


def ds_bars(summaries: dict[str, dict]) -> str:
    """RC, IS x 100 and DS per run x agent."""
    g = _groups(summaries)
    cats = list(g)
    series = {"RC": [v["route_completion"] for v in g.values()],
              "IS x 100": [100 * v["infraction_score"] for v in g.values()],
              "DS": [v["driving_score"] for v in g.values()]}
    errors = {"RC": [v["route_completion_std"] for v in g.values()],
              "IS x 100": [100 * v["infraction_score_std"] for v in g.values()],
              "DS": [v["driving_score_std"] for v in g.values()]}
    return bar_chart("Driving score (mean over route x seed, bars: spread over seeds)", cats, series, errors,
                     y_label="score")


def town_bars(summaries: dict[str, dict]) -> str:
    g = _groups(summaries)
    towns = sorted({t for v in g.values() for t in v.get("towns", {})})
    series = {name: [v["towns"][t]["driving_score"] if t in v.get("towns", {}) else None for t in towns]
              for name, v in g.items()}
    return bar_chart("Driving score per town", towns, series)
