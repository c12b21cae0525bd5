"""Per-ability success, as Bench2Drive reports it (merging, overtaking,
emergency brake, give way, traffic signs). The world logs each scripted
event ({"id", "type", "ability", "trigger_m", "triggered_t", "actors"});
an event is passed when it was triggered, no infraction happened from its
trigger to EVENT_WINDOW_S later (or the route's end), and the route did not
end because of it."""

from __future__ import annotations

from typing import Iterable, Mapping

from .leaderboard import COMPLETED

ABILITIES = ("merging", "overtaking", "emergency_brake", "give_way", "traffic_signs")
EVENT_WINDOW_S = 15.0
"""an event is judged from its trigger to this much later [s]"""


def score_events(events: Iterable[Mapping], infractions: Iterable[Mapping], status: str | None,
                 end_t: float | None, standing_since_t: float | None = None,
                 window_s: float = EVENT_WINDOW_S) -> list[dict]:
    """Verdict per event: the event's fields plus success (bool) and why."""
    infs = list(infractions)
    out = []
    for ev in events:
        row = {k: ev.get(k) for k in ("id", "type", "ability", "trigger_m", "triggered_t")}
        row["actors"] = list(ev.get("actors") or [])
        t0 = ev.get("triggered_t")
        if t0 is None:
            row.update(success=False, why="never triggered")
            out.append(row)
            continue
        t1 = t0 + window_s
        hit = [i for i in infs if t0 <= float(i["t"]) <= t1]
        ended = status not in (None, COMPLETED) and end_t is not None and (
            t0 <= end_t <= t1 or (standing_since_t is not None and t0 <= standing_since_t <= t1))
        if hit:
            row.update(success=False, why="infraction: " + ", ".join(sorted({i["type"] for i in hit})))
        elif ended:
            row.update(success=False, why=f"route ended: {status}")
        else:
            row.update(success=True, why="")
        out.append(row)
    return out


def success_table(records: Iterable[Mapping], key: str = "ability") -> dict[str, dict]:
    """key ('ability' or 'type') -> {events, triggered, passed, success_rate}."""
    table: dict[str, dict] = {}
    for rec in records:
        for ev in rec.get("events") or []:
            row = table.setdefault(str(ev.get(key) or "?"), {"events": 0, "triggered": 0, "passed": 0})
            row["events"] += 1
            row["triggered"] += ev.get("triggered_t") is not None
            row["passed"] += bool(ev.get("success"))
    for row in table.values():
        row["success_rate"] = round(row["passed"] / row["events"], 4) if row["events"] else 0.0
    return dict(sorted(table.items()))
