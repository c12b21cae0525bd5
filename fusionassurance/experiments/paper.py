"""``runner.py paper --seeds N``: the paper's Table I (comparison) and
Table II (ablation) as this testbed measures them, beside the paper's CARLA
numbers. Every row the testbed can field runs through the batch evaluation
on the same routes and traffic seeds (route seed + 1000 k); the rows come
from the agent registry, so a row appears as soon as its agent is
registered, and the rows that cannot run say why."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from ..agents.registry import available, check_agent
from ..core.numerics import signature_of
from ..core.paths import REPO_ROOT
from ..report.figures import bar_chart
from ..report.summary import build_summary, numerics_counts
from ..running import cost
from ..running.batch import adopt, kernels_ok, plan_tasks, run_local, run_ray, seeds_for
from ..scoring.leaderboard import FAILED, SCORER_REVISION
from ..scoring.records import read_records, route_sha256, source_counts, source_line, write_json_atomic
from ..world.simulation import WORLD_REVISION, world_signature


# The paper's numbers (CARLA 0.9.10, 42 routes), Tables I and II, as copied in
# shared/reference/scoring.md. agent: the registry name that fields the row
# here (None: not reimplemented in this testbed).
TABLE_I = (
    {"method": "InterFuser (reproduced)", "agent": "interfuser", "rc": 93.827, "is": 0.865, "ds": 81.084},
    {"method": "Latent TransFuser (pretrained)", "agent": None, "rc": 87.359, "is": 0.756, "ds": 63.570},
    {"method": "TransFuser++ (pretrained)", "agent": None, "rc": 91.989, "is": 0.982, "ds": 90.203},
    {"method": "TCP (pretrained)", "agent": None, "rc": 90.946, "is": 0.912, "ds": 82.991},
    {"method": "FusionAssurance (ours)", "agent": "fusionassurance", "rc": 99.966, "is": 0.907, "ds": 90.683},
)
TABLE_II = (
    {"method": "FusionAssur(histogram) PID", "agent": "histogram-pid", "rc": 93.827, "is": 0.865, "ds": 81.084},
    {"method": "FusionAssur(histogram) MPC+PF", "agent": "histogram-mpc-pf", "rc": 97.177, "is": 0.857, "ds": 83.184},
    {"method": "FusionAssur(pointpillar) PID", "agent": "pointpillars-pid", "rc": 96.970, "is": 0.840, "ds": 81.435},
    {"method": "FusionAssur(pointpillar) MPC", "agent": "pointpillars-mpc", "rc": 97.839, "is": 0.844, "ds": 82.576},
    {"method": "FusionAssur(pointpillar) MPC+PF", "agent": "fusionassurance", "rc": 99.966, "is": 0.907, "ds": 90.683},
)
NOT_REIMPLEMENTED = "not reimplemented: its network is not part of this testbed"
TESTBED_ROWS = ("expert", "oracle-pid", "oracle-interfuser", "oracle-mpc", "oracle-mpc-pf")
"""rows of this testbed beyond the paper's: the privileged expert and each controller on oracle perception"""
OUTCOMES = ("completed", "blocked", "deadlock", "timeout", "deviated", "failed")
COLLISIONS = ("collision_vehicle", "collision_pedestrian", "collision_static")


# The paper's claims about its tables (section IV-C and IV-D), each as a
# comparison of two rows on one metric: "a is better than b".
CLAIMS = (
    {"claim": "FusionAssurance (MPC+PF) scores a higher DS than InterFuser's controller on the same network",
     "a": "fusionassurance", "b": "interfuser", "metric": "driving_score", "paper": (90.683, 81.084)},
    {"claim": "FusionAssurance completes more of its routes than InterFuser", "a": "fusionassurance",
     "b": "interfuser", "metric": "route_completion", "paper": (99.966, 93.827)},
    {"claim": "FusionAssurance has fewer infractions than InterFuser (higher IS)", "a": "fusionassurance",
     "b": "interfuser", "metric": "infraction_score", "paper": (0.907, 0.865)},
    {"claim": "PointPillars beats the lidar histogram (PID)", "a": "pointpillars-pid", "b": "histogram-pid",
     "metric": "driving_score", "paper": (81.435, 81.084)},
    {"claim": "PointPillars beats the lidar histogram (MPC+PF)", "a": "fusionassurance", "b": "histogram-mpc-pf",
     "metric": "driving_score", "paper": (90.683, 83.184)},
    {"claim": "MPC beats PID in DS (PointPillars)", "a": "pointpillars-mpc", "b": "pointpillars-pid",
     "metric": "driving_score", "paper": (82.576, 81.435)},
    {"claim": "MPC beats PID in route completion (PointPillars)", "a": "pointpillars-mpc", "b": "pointpillars-pid",
     "metric": "route_completion", "paper": (97.839, 96.970)},
    {"claim": "MPC+PF beats PID (histogram)", "a": "histogram-mpc-pf", "b": "histogram-pid",
     "metric": "driving_score", "paper": (83.184, 81.084)},
    {"claim": "MPC+PF beats PID (PointPillars)", "a": "fusionassurance", "b": "pointpillars-pid",
     "metric": "driving_score", "paper": (90.683, 81.435)},
    {"claim": "MPC+PF beats MPC (PointPillars)", "a": "fusionassurance", "b": "pointpillars-mpc",
     "metric": "driving_score", "paper": (90.683, 82.576)},
)

# The controller claims once more on oracle perception (the ground truth as the
# planner's output), where the network's errors do not mask the controllers.
ORACLE_CLAIMS = tuple(
    {"claim": f"on oracle perception: {what}", "a": a, "b": b, "metric": "driving_score", "paper": paper}
    for what, a, b, paper in (
        ("MPC+PF beats InterFuser's controller", "oracle-mpc-pf", "oracle-interfuser", (90.683, 81.084)),
        ("MPC beats PID", "oracle-mpc", "oracle-pid", (82.576, 81.435)),
        ("MPC+PF beats PID", "oracle-mpc-pf", "oracle-pid", (90.683, 81.435)),
        ("MPC+PF beats MPC", "oracle-mpc-pf", "oracle-mpc", (90.683, 82.576))))


BOOTSTRAP_RESAMPLES = 10_000
"""resamples of the route-clustered bootstrap behind each claim's interval and p-value"""
BOOTSTRAP_SEED = 26
"""the bootstrap's fixed random seed: the same records give the same intervals, p-values and verdicts"""
ALPHA = 0.05
"""the family-wise error rate of the claims' verdicts (Holm's step-down method over the claims checked at once)"""


def route_bootstrap(diffs, routes, resamples: int = BOOTSTRAP_RESAMPLES, seed: int = BOOTSTRAP_SEED):
    """The paired mean difference of ``resamples`` bootstrap samples
    clustered by route: each sample draws as many routes as there are, with
    replacement, and keeps all of a drawn route's pairs (its seeds) together,
    so that runs of one route, which share its map, its events and its traffic
    pattern, count as one draw, not as independent runs. The mean of a sample
    is over its pairs (sum of the drawn routes' differences / their pairs).
    Deterministic: a generator of ``seed`` of its own, routes in sorted order.
    None with fewer than two routes (one route gives no spread to resample)."""
    ids = sorted(set(routes))
    if len(ids) < 2:
        return None
    where = {r: i for i, r in enumerate(ids)}
    idx = np.fromiter((where[r] for r in routes), dtype=np.intp, count=len(routes))
    sums = np.bincount(idx, weights=np.asarray(diffs, dtype=np.float64), minlength=len(ids))
    pairs = np.bincount(idx, minlength=len(ids)).astype(np.float64)
    rng = np.random.default_rng(seed)
    out = np.empty(resamples)
    chunk = max(1, 4_000_000 // len(ids))  # bounded memory for many routes; the same stream for any chunking
    for lo in range(0, resamples, chunk):
        pick = rng.integers(0, len(ids), size=(min(chunk, resamples - lo), len(ids)))
        out[lo:lo + len(pick)] = sums[pick].sum(axis=1) / pairs[pick].sum(axis=1)
    return out


def bootstrap_p(boot) -> float:
    """Two-sided bootstrap p-value of 'the mean difference is 0': twice the
    smaller share of resamples on either side of 0 (a resample at 0 counts on
    both), with the +1 of an exact test, at most 1."""
    below, above = int(np.sum(boot <= 0)), int(np.sum(boot >= 0))
    return min(1.0, 2.0 * (min(below, above) + 1) / (len(boot) + 1))


def holm(pvalues: list) -> list:
    """Holm's step-down adjusted p-values (None stays None and is not counted
    in the family): the k-th smallest of m p-values times (m - k + 1), made
    non-decreasing, at most 1. A claim is significant at family-wise level
    ALPHA when its adjusted p-value is below ALPHA."""
    order = sorted((i for i, p in enumerate(pvalues) if p is not None), key=lambda i: (pvalues[i], i))
    out: list = [None] * len(pvalues)
    running = 0.0
    for k, i in enumerate(order):
        running = max(running, min(1.0, (len(order) - k) * pvalues[i]))
        out[i] = running
    return out


def check_claims(records: list[dict], claims=CLAIMS, resamples: int = BOOTSTRAP_RESAMPLES,
                 seed: int = BOOTSTRAP_SEED) -> list[dict]:
    """Each claim on the runs both of its rows have (the same route and
    traffic seed): the paired mean difference a - b, its 95 % bootstrap
    interval (percentile interval of ``route_bootstrap``: routes resampled,
    each with all of its seeds), the two-sided bootstrap p-value and the
    p-value adjusted by Holm's step-down method over the claims given here
    (those with a p-value: the family), and how many runs a wins, loses and
    ties. The verdict: 'holds' when the Holm-adjusted p-value is below ALPHA
    and the resamples lie above 0, 'reversed' when it is below ALPHA and they
    lie below 0, 'not shown' otherwise (also with one route: no interval),
    'not measured' without shared runs. So a claim whose own 95 % interval
    excludes 0 is still 'not shown' when the correction for the number of
    claims takes its significance away."""
    by = {}
    for r in records:
        by[(r.get("agent"), r.get("route_id"), r.get("seed"))] = r
    out, boots = [], []
    for c in claims:
        keys = sorted(k[1:] for k in by if k[0] == c["a"] and (c["b"], *k[1:]) in by)
        a = [float(by[(c["a"], *k)][c["metric"]]) for k in keys]
        b = [float(by[(c["b"], *k)][c["metric"]]) for k in keys]
        d = [x - y for x, y in zip(a, b)]
        row = {**{k: c[k] for k in ("claim", "a", "b", "metric")}, "paper_a": c["paper"][0], "paper_b": c["paper"][1],
               "runs": len(d), "routes": len({k[0] for k in keys}),
               # pairs whose two runs were not made under one known set of kernels (numerics fingerprint)
               "pairs_across_kernels": sum(signature_of(by[(c["a"], *k)]) is None
                                           or signature_of(by[(c["a"], *k)]) != signature_of(by[(c["b"], *k)])
                                           for k in keys)}
        if not d:
            out.append({**row, "verdict": "not measured"})
            boots.append(None)
            continue
        n = len(d)
        boot = route_bootstrap(d, [k[0] for k in keys], resamples, seed)
        boots.append(boot)
        out.append({**row, "mean_a": sum(a) / n, "mean_b": sum(b) / n, "diff": sum(d) / n,
                    # no interval from one route (nor from one run)
                    "ci95": None if boot is None else [float(v) for v in np.percentile(boot, [2.5, 97.5])],
                    "p": None if boot is None else bootstrap_p(boot),
                    "wins": sum(x > 0 for x in d), "losses": sum(x < 0 for x in d), "ties": sum(x == 0 for x in d)})
    adjusted = holm([c.get("p") for c in out])
    for c, p_holm, boot in zip(out, adjusted, boots):
        if c.get("verdict") == "not measured":
            continue
        c["p_holm"] = p_holm
        if p_holm is not None and p_holm < ALPHA:
            c["verdict"] = "holds" if np.sum(boot <= 0) < np.sum(boot >= 0) else "reversed"
        else:
            c["verdict"] = "not shown"
    return out


def claims_method(claims: list[dict], resamples: int = BOOTSTRAP_RESAMPLES, seed: int = BOOTSTRAP_SEED) -> dict:
    """How ``check_claims`` judged (for paper.json)."""
    return {"interval": "95 % percentile interval of a bootstrap clustered by route (routes resampled with "
                        "replacement, each with all of its seed pairs)",
            "resamples": resamples, "seed": seed, "p_value": "two-sided bootstrap p-value",
            "correction": "Holm's step-down method on the bootstrap p-values", "alpha": ALPHA,
            "family": sum(c.get("p") is not None for c in claims)}


def _p(p) -> str:
    return "—" if p is None else f"{p:.4f}" if p >= 0.0001 else "<0.0001"


def _claims_md(claims: list[dict]) -> list[str]:
    head = ["claim", "rows (a vs b)", "paper a / b", "ours a / b", "a - b (95 % route-bootstrap interval)",
            "p / Holm p", "runs: a better / worse / tie", "verdict"]
    lines = ["| " + " | ".join(head) + " |", "|" + " --- |" * len(head)]
    for c in claims:
        digits = 3 if c["metric"] == "infraction_score" else 2
        paper = f"{c['paper_a']:.{digits}f} / {c['paper_b']:.{digits}f}"
        if c["verdict"] == "not measured":
            cells = [paper, "—", "—", "—", "—"]
        else:
            none = "(one run)" if c["runs"] == 1 else "(one route)"
            ci = f"{c['diff']:+.{digits}f} " + (none if c["ci95"] is None else
                                                 "({:+.{d}f} to {:+.{d}f})".format(*c["ci95"], d=digits))
            cells = [paper, f"{c['mean_a']:.{digits}f} / {c['mean_b']:.{digits}f}", ci,
                     f"{_p(c.get('p'))} / {_p(c.get('p_holm'))}",
                     f"{c['wins']} / {c['losses']} / {c['ties']} of {c['runs']}"]
        across = c.get("pairs_across_kernels") or 0
        verdict = f"**{c['verdict']}**" + (f" ({across} of {c['runs']} pairs across kernel sets)" if across else "")
        lines.append("| " + " | ".join([c["claim"], f"`{c['a']}` vs `{c['b']}` ({c['metric']})", *cells,
                                        verdict]) + " |")
    return lines


def _check(name: str) -> None:
    check_agent(name)


def paper_rows(registered: list[str], check=_check) -> dict:
    """Which agents to run: the paper's rows that are registered and can run
    (``check(name)`` raises when not, e.g. a network agent without its
    checkpoint), the extra registered network rows (ablations not in the
    paper's tables) and the testbed rows; and the rows that cannot run, with why."""
    wanted = [r["agent"] for r in TABLE_I + TABLE_II if r["agent"]]
    extra_net = [a for a in registered if a not in wanted and a not in TESTBED_ROWS
                 and (a.startswith("histogram-") or a.startswith("pointpillars-"))]
    run, cannot = [], {}
    for a in wanted + extra_net + [a for a in TESTBED_ROWS]:
        if a not in registered or a in run or a in cannot:
            continue
        try:
            check(a)
        except Exception as exc:  # noqa: BLE001 - any reason it cannot run is reported, not raised
            why = (str(exc).splitlines()[0] if str(exc) else type(exc).__name__).replace(f"{REPO_ROOT}/", "")
            cannot[a] = f"agent '{a}' is registered but cannot run: {why}"
            continue
        run.append(a)
    missing = {}
    for r in TABLE_I + TABLE_II:
        if r["agent"] is None:
            missing[r["method"]] = NOT_REIMPLEMENTED
        elif r["agent"] in cannot:
            missing[r["method"]] = cannot[r["agent"]]
        elif r["agent"] not in registered:
            missing[r["method"]] = f"agent '{r['agent']}' is not registered yet"
    for a, why in cannot.items():
        if a not in wanted:
            missing[a] = why
    return {"run": run, "missing": missing}


def run_paper(specs: list, agents: list[str], seeds: int, out: Path, workers: int = 1, resume: bool = True,
              progress=None, reuse: list | tuple = (), drive: list[str] | None = None, tables_only: bool = False,
              backend: str = "local", address: str | None = None, same_kernels: bool = False) -> dict:
    """``reuse``: other batch folders whose records of exactly these tasks
    (same agent configuration, seed and world revision) are adopted instead of
    driven again (``batch.adopt``); paper.md says how many came from where.
    ``drive``: the rows to drive in this call (default: all of ``agents``);
    the tables always show every row of ``agents`` with the runs it has.
    Tasks run seed by seed (every row's first seed before any second one), so
    a run stopped half way leaves whole seeds to tabulate; within a seed the
    cheapest rows (by ``cost.estimates``) run first. The batch prints its
    expected cost (runs, worker-hours, wall time) before it starts. ``tables_only``:
    adopt (with ``reuse``) but drive nothing, then write the tables.
    ``backend``: 'local' (``workers`` processes here) or 'ray' (a Ray cluster
    at ``address``, as ``batch.run_ray``; ``workers`` caps the tasks at once,
    0 for the cluster's CPUs). ``same_kernels``: records of other known
    kernels than this machine's are driven again, not kept (``batch.finished``)."""
    out = Path(out)
    tasks = plan_tasks(specs, agents if drive is None else drive, seeds, None, out, traces=True)
    # seed by seed; within a seed the cheapest rows first (their expected wall time, ``cost``), so that a run
    # stopped half way leaves whole seeds of whole rows, and the most rows early; route order within a row

    row_cost: dict[str, float] = {}
    for t, c in zip(tasks, cost.estimates(tasks, cost.cached_table())):
        row_cost[t.agent] = row_cost.get(t.agent, 0.0) + c
    tasks.sort(key=lambda t: (t.repetition, row_cost[t.agent]))
    if resume and reuse:
        adopt(tasks, reuse, progress=progress or print, same_kernels=same_kernels)
    if not tables_only and backend == "ray":
        run_ray(tasks, workers or None, address=address, overwrite=not resume, progress=progress,
                same_kernels=same_kernels)
    elif not tables_only:
        run_local(tasks, workers, overwrite=not resume, progress=progress, same_kernels=same_kernels)
    return write_paper(out, agents, specs, seeds, same_kernels)


def _measured(groups: dict, agent: str | None) -> dict | None:
    g = groups.get(agent) if agent else None
    return g if g and g.get("n") else None


def _pm(mean, std, digits) -> str:
    return f"{mean:.{digits}f} ± {std:.{digits}f}"


def _row(entry: dict, g: dict | None, missing: dict, expected: int) -> list[str]:
    paper = [f"{entry['rc']:.3f}", f"{entry['is']:.3f}", f"{entry['ds']:.3f}"]
    if g is None:
        why = missing.get(entry["method"])
        return [entry["method"], *paper, f"— ({why or 'not run in this batch'})", "", "", "", "",
                "" if why else f"0/{expected}"]
    outcomes = ", ".join(f"{k} {g['outcomes'].get(k, 0)}" for k in OUTCOMES if g["outcomes"].get(k, 0))
    coll = ", ".join(f"{k.split('_')[1]} {g['infractions'].get(k, 0)}" for k in COLLISIONS if g["infractions"].get(k, 0))
    if g.get("repetitions", 1) >= 2:
        scores = [_pm(g["route_completion"], g["route_completion_std"], 2),
                  _pm(g["infraction_score"], g["infraction_score_std"], 3),
                  _pm(g["driving_score"], g["driving_score_std"], 2)]
    else:  # no spread over seeds to show with one seed
        scores = [f"{g['route_completion']:.2f}", f"{g['infraction_score']:.3f}", f"{g['driving_score']:.2f}"]
    runs = f"{g['n']}/{expected}" + ("" if g["n"] >= expected else " (partial)")
    return [entry["method"], *paper, *scores, outcomes, coll or "none", runs]


HEADER = ["method", "paper RC", "paper IS", "paper DS", "RC (ours)", "IS (ours)", "DS (ours)", "outcomes", "collisions",
          "runs"]


def _md_table(rows: list[list[str]]) -> str:
    out = ["| " + " | ".join(HEADER) + " |", "|" + " --- |" * len(HEADER)]
    out += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(out)


def paper_bars(rows: list[list[str]], groups: dict) -> str:
    """SVG: the paper's DS and RC beside ours for each row of Tables I and II
    that this testbed fields (each method once)."""
    by_method = {e["method"]: e for e in TABLE_I + TABLE_II}
    cats, series = [], {"paper DS": [], "ours DS": [], "paper RC": [], "ours RC": []}
    for r in rows:
        e = by_method[r[0]]
        g = _measured(groups, e["agent"])
        if g is None or r[0] in cats:
            continue
        cats.append(r[0])
        series["paper DS"].append(e["ds"])
        series["ours DS"].append(g["driving_score"])
        series["paper RC"].append(e["rc"])
        series["ours RC"].append(g["route_completion"])
    errors = {"ours DS": [(_measured(groups, by_method[c]["agent"]) or {}).get("driving_score_std", 0.0) for c in cats]}
    return bar_chart("The paper's tables: CARLA (paper) and this testbed (ours)", cats, series, errors)


def left_to_drive(records: list[dict], agents: list[str], planned: set, same_kernels: bool = False,
                  route_hashes: dict | None = None) -> dict:
    """What a resume would still drive on this machine, per row: the planned
    runs with no record or with a failed one, one of another world signature
    or scorer revision, of another route file (with ``route_hashes``, route id
    -> ``records.route_sha256``) or of unknown numerical kernels (with
    ``same_kernels``: of other kernels than this machine's) (a resume reruns
    those; a changed agent configuration is not looked at here), and an
    estimate of the time from the row's own records (``wall_s``: their mean
    wall time per run times the runs left; ``None`` for a row with none)."""
    world = world_signature()
    out = {}
    for a in agents:
        recs = [r for r in records if r.get("agent") == a]
        done = {(r.get("route_id"), r.get("seed")) for r in recs
                if kernels_ok(r, same_kernels) and r.get("world") == world and r.get("status") not in (None, FAILED)
                and r.get("scorer_revision") == SCORER_REVISION
                and (route_hashes is None or r.get("route_sha256") == route_hashes.get(r.get("route_id")))}
        walls = [float(r["wall_time_s"]) for r in recs if isinstance(r.get("wall_time_s"), (int, float))]
        runs = len(planned - done)
        if runs:
            out[a] = {"runs": runs, "wall_s": round(runs * sum(walls) / len(walls), 1) if walls else None}
    return out


def _left_md(left: dict, same_kernels: bool = False) -> list[str]:
    if not left:
        return []
    kernels = "other kernels than this machine's" if same_kernels else "unknown kernels"
    timed = [v["wall_s"] / 3600 for v in left.values() if v["wall_s"] is not None]
    untimed = [a for a, v in left.items() if v["wall_s"] is None]
    return [f"**Left to drive on this machine** (runs without a record, or with a failed one or one of another world, "
            f"scorer revision or route file or of {kernels}, which a resume drives again): " + ", ".join(f"{a} {v['runs']}" + (f" (~{v['wall_s'] / 3600:.1f} h)" if v["wall_s"] is not None
                                                               else "") for a, v in left.items())
            + f"; about {sum(timed):.1f} hours of one worker in all, estimated from each row's mean wall time per "
            "run so far" + (f" (not counting {', '.join(untimed)}: no runs yet to time)" if untimed else "")
            + "; divide by the workers.", ""]


def stale_counts(records: list[dict]) -> dict:
    """How many records are of another world or scorer revision than this
    code's: {'world': {revision: n}, 'scorer': {revision: n}} (revision None:
    the record names none), and 'records' (of either kind)."""
    world, scorer = world_signature(), {}
    worlds: dict = {}
    stale = 0
    for r in records:
        w = r.get("world")
        other_world = w != world
        if other_world:
            rev = w.get("revision") if isinstance(w, dict) else None
            key = f"{rev}" + ("" if rev != WORLD_REVISION else " (other traffic settings)")
            worlds[key] = worlds.get(key, 0) + 1
        other_scorer = r.get("scorer_revision") != SCORER_REVISION
        if other_scorer:
            key = str(r.get("scorer_revision"))
            scorer[key] = scorer.get(key, 0) + 1
        stale += other_world or other_scorer
    return {"records": stale, "world": worlds, "scorer": scorer}


def _stale_md(stale: dict, n_runs: int) -> list[str]:
    if not stale["records"]:
        return []

    def revs(counts: dict, what: str) -> str:
        return ", ".join(f"{n} of {what} {'none (made before it was recorded)' if k == 'None' else k}"
                         for k, n in sorted(counts.items()))

    parts = []
    if stale["world"]:
        parts.append(f"{sum(stale['world'].values())} were made in another world than this code's (world revision "
                     f"{WORLD_REVISION}): " + revs(stale["world"], "world revision"))
    if stale["scorer"]:
        parts.append(f"{sum(stale['scorer'].values())} were scored by another scorer than this code's (scorer "
                     f"revision {SCORER_REVISION}): " + revs(stale["scorer"], "scorer revision"))
    return [f"> **Warning: these tables are not of the current code.** {stale['records']} of these {n_runs} records "
            f"are of another world or scorer revision: " + "; ".join(parts) + ". Their numbers, and the claims "
            "checked on them, describe the code that drove them, not this one, until the paper run is driven again "
            "(the same `runner.py paper` command without `--tables-only` resumes it: it drives every such record "
            "again).", ""]


def write_paper(out: Path, agents: list[str], specs: list, seeds: int, same_kernels: bool = False) -> dict:
    """paper.md / paper.json from the records in ``out`` of the planned runs
    (``agents`` x ``specs`` x ``seeds``), however many of them exist: each row
    says how many of its runs it has (``runs``), and a row with fewer is
    marked partial."""
    out = Path(out)
    route_ids = [s.id for s in specs]
    planned = {(s.id, seed) for s in specs for seed in seeds_for(s, seeds)}
    expected = len(planned)
    records = [r for r in read_records(out)
               if r.get("agent") in agents and (r.get("route_id"), r.get("seed")) in planned]
    summary = build_summary(records)
    groups = summary["agents"]
    rows = paper_rows(list(available()), check=lambda name: None if name in agents else _check(name))
    t1 = [_row(e, _measured(groups, e["agent"]), rows["missing"], expected) for e in TABLE_I]
    t2 = [_row(e, _measured(groups, e["agent"]), rows["missing"], expected) for e in TABLE_II]
    extra_agents = [a for a in agents if a not in {e["agent"] for e in TABLE_I + TABLE_II}]
    t3 = [_row({"method": a, "rc": float("nan"), "is": float("nan"), "ds": float("nan")}, _measured(groups, a), {},
               expected) for a in extra_agents]
    for r in t3:
        r[1:4] = ["", "", ""]
    n_routes, n_runs = len(route_ids), len(records)
    sources: dict[str, int] = {}
    for r in records:
        if r.get("adopted_from"):
            sources[r["adopted_from"]] = sources.get(r["adopted_from"], 0) + 1
    worlds = sorted({json.dumps(r.get("world"), sort_keys=True) for r in records})
    kernels = set(numerics_counts(records))
    partial = [a for a in agents if (groups.get(a) or {}).get("n", 0) < expected]  # rows run here, short of runs
    left = left_to_drive(records, agents, planned, same_kernels, {s.id: route_sha256(s) for s in specs})
    stale = stale_counts(records)
    sources_of = source_counts(records)
    md = [f"# The paper's tables in this testbed", "", *_stale_md(stale, n_runs),
          f"{n_routes} route(s) x {seeds} seed(s) (seed + 1000 k), the same traffic seeds for every row; "
          f"{n_runs} route runs. Ours: plain means over route x seed, ± the spread over seeds (std of the per-seed "
          "means; a row with one seed shows no spread). The paper's numbers are CARLA 0.9.10 on its 42 routes (shared/reference/scoring.md); ours are "
          "SUMO on this testbed's 42 routes (or the subset named here), so they compare in kind, not digit for digit.",
          "", f"Routes: {', '.join(route_ids)}", "",
          "World: " + "; ".join(worlds) + (" (**mixed revisions**)" if len(worlds) > 1 else ""), "",
          *([f"Source: {source_line(sources_of)}", ""] if records else []),
          "Numerics (the kernels the records were made under, `numerics.fingerprint`): "
          + "; ".join(f"{a}: " + ", ".join(f"{k} ({n})" for k, n in numerics_counts(
              [r for r in records if r.get("agent") == a]).items()) for a in agents
                      if any(r.get("agent") == a for r in records))
          + (" (**mixed: the same seed need not give the same drive across them**)" if len(kernels) > 1 else ""), "",
          *([f"Driven for this folder: {n_runs - sum(sources.values())} route runs; adopted unchanged from other batch "
             "folders (same agent configuration hash, seed, world signature, scorer revision and route file, as "
             "`--resume` accepts them): "
             + ", ".join(f"{n} from `{src}`" for src, n in sources.items()), ""] if sources else []),
          *([f"**Partial.** {expected} runs are planned per row; {len(partial)} row(s) have fewer so far "
             f"({', '.join(partial)}): their means are over the runs they have (column `runs`); the same command "
             "resumes the rest, seed by seed.", ""] if partial else []),
          *_left_md(left, same_kernels),
          "## Table I: comparison with the state of the art", "", _md_table(t1), "",
          "## Table II: ablation of the network structure and the safety controller", "", _md_table(t2), "",
          "## Rows of this testbed beyond the paper's", "",
          "The privileged expert and each controller on oracle perception (ground truth turned into the planner's "
          "output), and any registered network ablation not in the paper's tables.", "", _md_table(t3), ""]
    # one family: the paper's claims and their oracle versions are corrected together
    every = check_claims(records, CLAIMS + ORACLE_CLAIMS)
    claims, oracle_claims = every[:len(CLAIMS)], every[len(CLAIMS):]
    method = claims_method(every)
    md += ["## The paper's claims, checked", "",
           "Each claim compares two rows on the runs both have (same route, same traffic seed): the paired mean "
           f"difference a - b. Its 95 % interval and its p-value come from a bootstrap clustered by route: "
           f"{BOOTSTRAP_RESAMPLES:,} resamples (random seed {BOOTSTRAP_SEED}, so the same records give the same "
           "numbers), each drawing as many routes as there are with replacement and keeping all of a drawn route's "
           "seed pairs together, so that a route's seeds, which share its map, events and traffic pattern, are not "
           "taken for independent runs; the interval is the 2.5 to 97.5 percentile of the resampled mean "
           "differences, the p-value (two-sided) twice the smaller share of resamples on either side of 0 "
           f"(with the +1 of an exact test: {_p(2 / (BOOTSTRAP_RESAMPLES + 1))} is the smallest it can be). The "
           f"verdicts are corrected for the number of claims: Holm's step-down method on the bootstrap p-values, "
           f"over the {method['family']} claims of both tables below at once (the family-wise error rate "
           f"{ALPHA:g}). **holds**: the Holm-adjusted p-value (`Holm p`) is below {ALPHA:g} and the resampled "
           "differences lie above 0; **reversed**: below 0; **not shown**: the adjusted p-value is not below "
           f"{ALPHA:g} (so a claim whose own 95 % interval excludes 0 can still be not shown), or the rows share "
           "one route only; **not measured**: a row has no runs yet.",
           "", *_claims_md(claims), "",
           "The controller claims again with oracle perception in place of the network (the paper's numbers are "
           "those of the corresponding network rows):", "", *_claims_md(oracle_claims), ""]
    if rows["missing"]:
        md += ["## Rows not fielded", ""] + [f"- {k}: {v}" for k, v in rows["missing"].items()] + [""]
    data = {"routes": route_ids, "seeds": seeds, "agents": agents, "missing": rows["missing"], "adopted": sources,
            "runs_per_row": expected, "partial_rows": partial, "complete": not partial, "left_to_drive": left,
            "claims": claims,
            "oracle_claims": oracle_claims, "claims_method": method, "stale_records": stale, "source": sources_of,
            "table_i": t1, "table_ii": t2, "testbed_rows": t3, "header": HEADER, "summary": summary}
    out.mkdir(parents=True, exist_ok=True)
    (out / "paper.svg").write_text(paper_bars(t1 + t2, groups))
    md[md.index("## Table I: comparison with the state of the art"):
       md.index("## Table I: comparison with the state of the art")] = [
        "![DS and RC of each row, the paper's and ours](paper.svg)", ""]
    write_json_atomic(out / "paper.json", json.loads(json.dumps(data, default=str)))
    (out / "paper.md").write_text("\n".join(md))
    return data
