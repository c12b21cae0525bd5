"""runner.py paper: rows from the registry, the paper's layout beside its
CARLA numbers, rows that cannot run named with why."""

from __future__ import annotations

import json
import re

from fusionassurance.agents.registry import available
from fusionassurance.evaluation.paper import NOT_REIMPLEMENTED, TABLE_I, paper_rows, run_paper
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
    from fusionassurance.evaluation.batch import adopt, plan_tasks, run_local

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
    from fusionassurance.evaluation import paper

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
    from fusionassurance.evaluation.paper import check_claims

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
    from fusionassurance.evaluation.paper import _claims_md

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
    from fusionassurance.evaluation.paper import TABLE_II, paper_bars

    group = {"n": 3, "driving_score": 42.0, "driving_score_std": 4.0, "route_completion": 77.0}
    rows = [[e["method"]] for e in TABLE_II]
    svg = paper_bars(rows, {"fusionassurance": group})
    assert svg.startswith("<svg") and svg.count("<rect") == 4 + 4  # 4 bars for the one fielded row + 4 legend keys
    assert "ours DS FusionAssur(pointpillar) MPC+PF: 42.00" in svg and "paper DS FusionAssur(pointpillar) MPC+PF: 90.68" in svg
    assert "histogram" not in svg  # rows without runs are not drawn
