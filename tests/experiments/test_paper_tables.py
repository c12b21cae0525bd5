"""runner.py paper: rows from the registry, the paper's layout beside its
CARLA numbers, rows that cannot run named with why."""

from __future__ import annotations

import json
import re

import numpy as np

from fusionassurance.agents.registry import available
from fusionassurance.experiments.paper import NOT_REIMPLEMENTED, TABLE_I, paper_rows, run_paper
from fusionassurance.world.route import parse_route


def test_rows_come_from_the_registry_and_missing_ones_say_why():
    rows = paper_rows(["expert", "oracle-mpc-pf", "interfuser"], check=lambda name: None)
    assert rows["run"] == ["interfuser", "expert", "oracle-mpc-pf"]
    assert rows["missing"]["TCP (pretrained)"] == NOT_REIMPLEMENTED
    assert rows["missing"]["TransFuser++ (pretrained)"] == NOT_REIMPLEMENTED
    assert "not registered" in rows["missing"]["FusionAssurance (ours)"]
    def no_checkpoint(name):
        if name == "interfuser":
            raise FileNotFoundError("planner.pt: checkpoint not found")

    rows = paper_rows(["expert", "interfuser"], check=no_checkpoint)
    assert rows["run"] == ["expert"]
    assert "cannot run: planner.pt: checkpoint not found" in rows["missing"]["InterFuser (reproduced)"]
    full = paper_rows(list(available()))
    assert set(full["run"]) <= set(available())
    for r in TABLE_I:  # every paper row is either run or explained
        assert (r["agent"] in full["run"]) or (r["method"] in full["missing"])


def test_paper_tables_on_one_short_route_two_seeds(tmp_path):
    spec = parse_route({"id": "paper_t", "town": "town01", "via_edges": ["sw_s"], "density": 0.5, "seed": 4,
                        "arrival_margin_m": 150.0}, "paper_t.toml")
    data = run_paper([spec], ["expert", "oracle-mpc-pf"], 2, tmp_path)
    md = (tmp_path / "paper.md").read_text()
    assert "## Table I" in md and "## Table II" in md
    assert "TCP (pretrained) | 90.946 | 0.912 | 82.991 | — (not reimplemented" in md
    testbed = {r[0]: r for r in data["testbed_rows"]}
    assert set(testbed) == {"expert", "oracle-mpc-pf"}
    assert "±" in testbed["expert"][6]
    counts = re.findall(r"(completed|blocked|deadlock|timeout|deviated|failed) (\d+)", testbed["expert"][7])
    assert sum(int(n) for _, n in counts) == 2, testbed["expert"][7]  # the outcome of each of the 2 runs
    recs = sorted((tmp_path / "records").glob("*.json"))
    assert len(recs) == 4  # 2 agents x 2 seeds, the same traffic seeds for both
    seeds = {(json.loads(p.read_text())["agent"], json.loads(p.read_text())["seed"]) for p in recs}
    assert seeds == {(a, s) for a in ("expert", "oracle-mpc-pf") for s in (4, 1004)}
    assert json.loads((tmp_path / "paper.json").read_text())["seeds"] == 2


def test_paper_adopts_identical_records_of_another_batch_and_says_so(tmp_path):
    from fusionassurance.running.batch import adopt, plan_tasks, run_local

    spec = parse_route({"id": "paper_a", "town": "town01", "via_edges": ["sw_s"], "density": 0.5, "seed": 6,
                        "arrival_margin_m": 150.0}, "paper_a.toml")
    src = tmp_path / "network"
    run_local(plan_tasks([spec], "expert", 1, None, src), workers=1, progress=lambda line: None)
    made = json.loads(next((src / "records").glob("*.json")).read_text())
    out = tmp_path / "paper"
    data = run_paper([spec], ["expert"], 1, out, reuse=[src], progress=lambda line: None)
    rec = json.loads(next((out / "records").glob("*.json")).read_text())
    assert rec.pop("adopted_from") == str(src)
    assert rec == made  # the record as it was written, not driven again
    assert (out / "traces" / next((src / "traces").glob("*.parquet")).name).is_file()
    assert data["adopted"] == {str(src): 1}
    assert f"1 from `{src}`" in (out / "paper.md").read_text()

    # a record of another world revision (or agent configuration) is not adopted
    other = tmp_path / "other"
    stale = dict(made, world={"revision": 1})
    (other / "records").mkdir(parents=True)
    (other / "records" / next((src / "records").glob("*.json")).name).write_text(json.dumps(stale))
    assert adopt(plan_tasks([spec], "expert", 1, None, tmp_path / "fresh"), [other]) == {}
    assert not (tmp_path / "fresh" / "records").exists()


def test_paper_drives_seed_by_seed_and_marks_partial_rows(tmp_path, monkeypatch):
    from fusionassurance.experiments import paper

    specs = [parse_route({"id": f"paper_{k}", "town": "town01", "via_edges": ["sw_s"], "density": 0.5, "seed": k,
                          "arrival_margin_m": 150.0}, f"paper_{k}.toml") for k in (1, 2)]
    order = []
    monkeypatch.setattr(paper, "run_local", lambda tasks, *a, **k: order.extend(
        (t.repetition, t.agent, t.spec.id) for t in tasks))
    paper.run_paper(specs, ["expert", "oracle-mpc-pf"], 2, tmp_path / "order")
    assert [o[0] for o in order] == [0] * 4 + [1] * 4  # every row's first seed before any second one
    assert order[:4] == [(0, "expert", "paper_1"), (0, "expert", "paper_2"), (0, "oracle-mpc-pf", "paper_1"),
                         (0, "oracle-mpc-pf", "paper_2")]
    monkeypatch.undo()

    # drive one row of two: the other is shown with no runs, and the tables say partial
    data = run_paper(specs[:1], ["expert", "oracle-mpc-pf"], 2, tmp_path, drive=["expert"])
    rows = {r[0]: r for r in data["testbed_rows"]}
    assert rows["expert"][-1] == "2/2" and "±" in rows["expert"][6]
    assert rows["oracle-mpc-pf"][-1] == "0/2" and rows["oracle-mpc-pf"][4].startswith("—")
    assert data["partial_rows"] == ["oracle-mpc-pf"] and not data["complete"]
    assert "**Partial.** 2 runs are planned per row; 1 row(s) have fewer" in (tmp_path / "paper.md").read_text()
    # what a resume would drive: the row with no runs (not timed yet); a record of unknown kernels counts as left
    assert data["left_to_drive"] == {"oracle-mpc-pf": {"runs": 2, "wall_s": None}}
    assert "not counting oracle-mpc-pf: no runs yet to time" in (tmp_path / "paper.md").read_text()
    rec_path = sorted((tmp_path / "records").glob("*expert*.json"))[0]
    rec = json.loads(rec_path.read_text())
    rec_path.write_text(json.dumps({**rec, "numerics": None}))
    left = paper.write_paper(tmp_path, ["expert", "oracle-mpc-pf"], specs[:1], 2)["left_to_drive"]
    assert left["expert"]["runs"] == 1 and left["expert"]["wall_s"] > 0
    # one of other known kernels is kept, unless the resume asks for this machine's (--same-kernels)
    rec_path.write_text(json.dumps({**rec, "numerics": {**rec["numerics"], "signature": "elsewhere"}}))
    assert "expert" not in paper.write_paper(tmp_path, ["expert"], specs[:1], 2)["left_to_drive"]
    assert paper.write_paper(tmp_path, ["expert"], specs[:1], 2, same_kernels=True)["left_to_drive"]["expert"]["runs"] == 1
    assert "other kernels than this machine's" in (tmp_path / "paper.md").read_text()
    rec_path.write_text(json.dumps({**rec, "status": "failed"}))  # a failed run is driven again too
    assert paper.write_paper(tmp_path, ["expert"], specs[:1], 2)["left_to_drive"]["expert"]["runs"] == 1
    rec_path.write_text(json.dumps(rec))
    # the tables of one seed take the first seed's records only: no spread, nothing partial for the expert
    one = paper.write_paper(tmp_path, ["expert"], specs[:1], 1)
    (expert,) = one["testbed_rows"]
    assert expert[-1] == "1/1" and "±" not in expert[6] and one["complete"]
    assert one["summary"]["agents"]["expert"]["n"] == 1


def test_claims_are_paired_on_shared_runs_and_judged_by_their_interval():
    from fusionassurance.experiments.paper import check_claims

    claim = {"claim": "a beats b", "a": "a", "b": "b", "metric": "driving_score", "paper": (90.0, 80.0)}

    def recs(agent, scores, seeds=None):
        return [{"agent": agent, "route_id": f"r{k}", "seed": (seeds or [1] * len(scores))[k], "driving_score": s}
                for k, s in enumerate(scores)]

    better = recs("a", [60, 70, 80, 90]) + recs("b", [50, 61, 69, 82])
    (c,) = check_claims(better, [claim])
    assert c["verdict"] == "holds" and c["runs"] == 4 and (c["wins"], c["losses"], c["ties"]) == (4, 0, 0)
    assert c["diff"] == 9.5 and c["ci95"][0] > 0
    (c,) = check_claims(recs("a", [50, 61, 69, 82]) + recs("b", [60, 70, 80, 90]), [claim])
    assert c["verdict"] == "reversed"
    (c,) = check_claims(recs("a", [60, 50, 80, 70]) + recs("b", [50, 60, 70, 80]), [claim])
    assert c["verdict"] == "not shown" and (c["wins"], c["losses"]) == (2, 2)
    # only the runs both rows have count: b's extra route and a's other seed are left out
    (c,) = check_claims(recs("a", [60, 70]) + recs("a", [0], seeds=[1001]) + recs("b", [50, 60, 10]), [claim])
    assert c["runs"] == 2 and c["mean_a"] == 65 and c["mean_b"] == 55
    (c,) = check_claims(recs("a", [60]), [claim])
    assert c["verdict"] == "not measured"
    # one shared run: a difference but no interval (and so nothing shown), written as such
    (c,) = check_claims(recs("a", [60]) + recs("b", [40]), [claim])
    assert c["diff"] == 20 and c["ci95"] is None and c["verdict"] == "not shown"
    from fusionassurance.experiments.paper import _claims_md

    assert "+20.00 (one run)" in _claims_md([c])[-1] and "**not shown**" in _claims_md([c])[-1]
    assert c["pairs_across_kernels"] == 1 and "(1 of 1 pairs across kernel sets)" in _claims_md([c])[-1]
    # a pair made under one known set of kernels is not marked; one across two sets, or of unknown kernels, is
    same, other = {"signature": "k1"}, {"signature": "k2"}
    pairs = recs("a", [60, 70, 80]) + recs("b", [40, 50, 60])
    for r, n in zip(pairs, [same, same, None, same, other, same]):
        r["numerics"] = n
    (c,) = check_claims(pairs, [claim])
    assert c["pairs_across_kernels"] == 2 and "(2 of 3 pairs across kernel sets)" in _claims_md([c])[-1]
    for r in pairs:
        r["numerics"] = same
    (c,) = check_claims(pairs, [claim])
    assert c["pairs_across_kernels"] == 0 and "across kernel sets" not in _claims_md([c])[-1]


def test_paper_figure_draws_the_fielded_rows_beside_the_papers():
    from fusionassurance.experiments.paper import TABLE_II, paper_bars

    group = {"n": 3, "driving_score": 42.0, "driving_score_std": 4.0, "route_completion": 77.0}
    rows = [[e["method"]] for e in TABLE_II]
    svg = paper_bars(rows, {"fusionassurance": group})
    assert svg.startswith("<svg") and svg.count("<rect") == 4 + 4  # 4 bars for the one fielded row + 4 legend keys
    assert "ours DS FusionAssur(pointpillar) MPC+PF: 42.00" in svg and "paper DS FusionAssur(pointpillar) MPC+PF: 90.68" in svg
    assert "histogram" not in svg  # rows without runs are not drawn


# ------------------------------------------------- claims: route-clustered bootstrap, Holm's correction
def _claim(a, b="base", metric="driving_score"):
    return {"claim": f"{a} beats {b}", "a": a, "b": b, "metric": metric, "paper": (90.0, 80.0)}


def _pairs(agent, diffs_by_route, seeds, base="base"):
    """records of ``agent`` scoring 50 + d and of ``base`` scoring 50, on each route's seeds"""
    out = []
    for route, diffs in diffs_by_route.items():
        for seed, d in zip(seeds, diffs):
            out += [{"agent": agent, "route_id": route, "seed": seed, "driving_score": 50.0 + d},
                    {"agent": base, "route_id": route, "seed": seed, "driving_score": 50.0}]
    return out


def test_claim_intervals_resample_routes_with_all_their_seeds():
    import math

    from fusionassurance.experiments.paper import BOOTSTRAP_RESAMPLES, check_claims, route_bootstrap

    # one route carries the whole difference, on each of its five seeds; the other eleven differ by nothing on the
    # whole (+1, -1, 0, +1, -1 over their seeds)
    seeds = (1, 1001, 2001, 3001, 4001)
    one_route = {"r00": [30, 31, 29, 30, 30], **{f"r{k:02d}": [1, -1, 0, 1, -1] for k in range(1, 12)}}
    d = [x for v in one_route.values() for x in v]
    n, mean = len(d), sum(d) / len(d)
    half = 1.96 * math.sqrt(sum((x - mean) ** 2 for x in d) / (n - 1)) / math.sqrt(n)
    assert mean - half > 0  # the runs taken as independent (the old normal approximation) would say 'holds'
    (c,) = check_claims(_pairs("a", one_route, seeds), [_claim("a")])
    assert c["runs"] == 60 and c["routes"] == 12 and c["diff"] == 2.5
    # resampling routes: about a third of the resamples (1 - 1/12) ^ 12 lack r00 and differ by exactly 0
    assert c["ci95"][0] == 0.0 and c["ci95"][1] > 5
    assert 0.6 < c["p"] < 0.8 and c["p_holm"] == c["p"] and c["verdict"] == "not shown"
    # the same difference spread over all routes holds
    spread = {f"r{k:02d}": [2.5 + e for e in (1, -1, 0, 1, -1)] for k in range(12)}
    (c,) = check_claims(_pairs("a", spread, seeds), [_claim("a")])
    assert c["verdict"] == "holds" and c["p"] == 2 / (BOOTSTRAP_RESAMPLES + 1) and c["ci95"] == [2.5, 2.5]
    (c,) = check_claims(_pairs("a", {k: [-x for x in v] for k, v in spread.items()}, seeds), [_claim("a")])
    assert c["verdict"] == "reversed" and c["ci95"] == [-2.5, -2.5]
    # a resample keeps a route's pairs together: its mean is over pairs (sum of the drawn routes' / their pairs)
    boot = route_bootstrap([1.0, 1.0, 1.0, 4.0], ["x", "x", "x", "y"], resamples=2000)
    assert set(np.round(boot, 9)) == {1.0, 7 / 4, 4.0}  # {x, x}, {x, y}, {y, y}
    assert route_bootstrap([1.0, 2.0], ["x", "x"]) is None  # one route: nothing to resample
    (c,) = check_claims(_pairs("a", {"r0": [5, 6, 7]}, seeds), [_claim("a")])
    assert c["ci95"] is None and c["p"] is None and c["verdict"] == "not shown"
    from fusionassurance.experiments.paper import _claims_md

    assert "+6.00 (one route)" in _claims_md([c])[-1]


def test_claims_bootstrap_is_deterministic_and_independent_of_record_order():
    from fusionassurance.experiments.paper import check_claims

    rng = np.random.default_rng(3)
    seeds = (1, 1001, 2001)
    diffs = {f"r{k:02d}": list(rng.normal(1.0, 4.0, size=3) + rng.normal(0, 3)) for k in range(30)}
    recs = _pairs("a", diffs, seeds)
    first = check_claims(recs, [_claim("a")])
    assert check_claims(recs, [_claim("a")]) == first
    assert check_claims(list(reversed(recs)), [_claim("a")]) == first
    # the interval rests on the fixed seed: another seed moves it a little, not much
    other = check_claims(recs, [_claim("a")], seed=7)[0]
    assert other["ci95"] != first[0]["ci95"] and abs(other["ci95"][0] - first[0]["ci95"][0]) < 0.3


def test_holm_takes_a_marginal_claim_to_not_shown():
    from fusionassurance.experiments.paper import ALPHA, check_claims, holm

    assert holm([0.01, 0.04, 0.03, None]) == [0.03, 0.06, 0.06, None]
    assert holm([0.5, 0.001]) == [0.5, 0.002]
    seeds = (1, 1001, 2001)
    pattern = [4, -3, 2, -1, 5, -4, 1, 3, -2, 0, 2, -5, 3, -1, 1, -2, 4, -3, 0, 2]
    marginal = _pairs("m", {f"r{k:02d}": [0.75 + e + 0.1 * s for s in (1, 0, 6)] for k, e in enumerate(pattern)}, seeds)
    null = _pairs("n", {f"r{k:02d}": [e - 0.3 for _ in seeds] for k, e in enumerate(pattern)}, seeds)
    strong = _pairs("s", {f"r{k:02d}": [10.0 + e for _ in seeds] for k, e in enumerate(pattern)}, seeds)
    (alone,) = check_claims(marginal, [_claim("m")])
    assert 0.025 < alone["p"] < ALPHA and alone["ci95"][0] > 0 and alone["verdict"] == "holds"
    m, n, s = check_claims(marginal + null + strong, [_claim("m"), _claim("n"), _claim("s")])
    assert m["p"] == alone["p"] and m["ci95"] == alone["ci95"]  # its own test is unchanged ...
    assert m["p_holm"] == 2 * m["p"] > ALPHA and m["verdict"] == "not shown"  # ... but not after Holm (2nd of 3)
    assert n["verdict"] == "not shown" and n["p"] > 0.5
    assert s["verdict"] == "holds" and s["p_holm"] == 3 * s["p"] < ALPHA
    # a claim without shared runs is not in the family
    m2, none = check_claims(marginal, [_claim("m"), _claim("x")])
    assert none["verdict"] == "not measured" and m2["p_holm"] == m2["p"] and m2["verdict"] == "holds"


def _record(agent, route, seed, ds, **extra):
    from fusionassurance.core import numerics
    from fusionassurance.scoring.leaderboard import SCORER_REVISION
    from fusionassurance.world.simulation import world_signature

    return {"agent": agent, "route_id": route, "seed": seed, "repetition": seed // 1000, "town": "Town01",
            "density": 0.5, "status": "completed", "route_completion": 100.0, "infraction_score": ds / 100.0,
            "driving_score": ds, "route_length_m": 100.0, "infractions": [], "events": [], "metrics": {},
            "world": world_signature(), "scorer_revision": SCORER_REVISION,
            "numerics": numerics.fingerprint(torch=False), **extra}


def test_paper_md_warns_of_records_of_another_world_or_scorer_and_explains_its_intervals(tmp_path):
    from fusionassurance.experiments import paper
    from fusionassurance.scoring.records import route_sha256, source_sha256, write_json_atomic
    from fusionassurance.world.simulation import WORLD_REVISION, world_signature

    specs = [parse_route({"id": f"pw_{k}", "town": "town01", "via_edges": ["sw_s"], "seed": k}, f"<pw_{k}>")
             for k in (1, 2)]
    recs = [_record(a, s.id, seed, 40.0 + 10 * i + seed / 1000, route_sha256=route_sha256(s),
                    source_sha256=source_sha256())
            for i, a in enumerate(("expert", "oracle-mpc-pf")) for s in specs for seed in (s.seed, s.seed + 1000)]
    for r in recs:
        write_json_atomic(tmp_path / "records" / f"{r['route_id']}__{r['agent']}__s{r['seed']}.json", r)
    data = paper.write_paper(tmp_path, ["expert", "oracle-mpc-pf"], specs, 2)
    md = (tmp_path / "paper.md").read_text()
    assert "Warning" not in md and data["stale_records"] == {"records": 0, "world": {}, "scorer": {}}
    assert data["left_to_drive"] == {}
    assert "0 of 8 records were driven by other source" in md
    assert "10,000 resamples" in md and "clustered by route" in md and "Holm's step-down method on the bootstrap " \
                                                                      "p-values" in md
    assert data["claims_method"]["family"] == 0  # no claim's rows here (expert is in none)
    # three records of an older world, two of them (and one more) scored by an older scorer (or by none)
    old = {0: {"world": {**world_signature(), "revision": WORLD_REVISION - 1}, "scorer_revision": None},
           1: {"world": {**world_signature(), "revision": WORLD_REVISION - 1}, "scorer_revision": 1},
           2: {"world": {**world_signature(), "revision": WORLD_REVISION - 1}},
           3: {"scorer_revision": 1}, 4: {"route_sha256": "another"}, 5: {"source_sha256": "other"}}
    for k, change in old.items():
        r = {**recs[k], **change}
        write_json_atomic(tmp_path / "records" / f"{r['route_id']}__{r['agent']}__s{r['seed']}.json", r)
    data = paper.write_paper(tmp_path, ["expert", "oracle-mpc-pf"], specs, 2)
    md = (tmp_path / "paper.md").read_text()
    assert md.splitlines()[2].startswith("> **Warning: these tables are not of the current code.** 4 of these 8 "
                                         "records are of another world or scorer revision")
    assert f"3 were made in another world than this code's (world revision {WORLD_REVISION}): 3 of world revision " \
           f"{WORLD_REVISION - 1}" in md
    assert "3 were scored by another scorer than this code's" in md
    assert "1 of scorer revision 1" not in md and "2 of scorer revision 1" in md
    assert "1 of scorer revision none (made before it was recorded)" in md
    # a resume drives those four again and the one of another route file, not the one of other source only
    assert data["left_to_drive"]["expert"]["runs"] == 4 and data["left_to_drive"]["oracle-mpc-pf"]["runs"] == 1
    assert "1 of 8 records were driven by other source" in md and data["source"]["other_source"] == 1
