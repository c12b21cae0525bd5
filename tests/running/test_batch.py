"""The batch runner: one spawned process per (route, seed); a crash, a hang or
an error in one route is that route's record, the others' records are kept."""

from __future__ import annotations

import dataclasses
import json
import os
import time
from pathlib import Path

import pytest

import batch_test_agents
from fusionassurance.core import numerics
from fusionassurance.core.errors import ConfigError
from fusionassurance.running import batch
from fusionassurance.world.route import parse_route
from fusionassurance.scoring.leaderboard import SCORER_REVISION
from fusionassurance.world.simulation import WORLD_REVISION, world_signature


def _spec(route_id: str, **extra):
    base = parse_route({"id": route_id, "town": "town01", "via_edges": ["sw_s", "s_c"], "depart_pos_m": 120.0,
                        "density": 0.0, "seed": 4, **extra}, f"<{route_id}>")
    return batch_test_agents.WorkerSpec(**{f.name: getattr(base, f.name) for f in dataclasses.fields(base)})


def test_seeds_and_task_plan(tmp_path):
    spec = _spec("a")
    assert batch.seeds_for(spec, 3) == [4, 1004, 2004]
    tasks = batch.plan_tasks([spec, _spec("b")], "expert", 2, 0.5, tmp_path)
    assert [(t.spec.id, t.seed, t.repetition) for t in tasks] == [("a", 4, 0), ("a", 1004, 1), ("b", 4, 0),
                                                                  ("b", 1004, 1)]
    assert tasks[1].record_path == str(tmp_path / "records" / "a__expert__s1004.json")
    assert tasks[1].trace_path == str(tmp_path / "traces" / "a__expert__s1004.parquet")
    assert all(t.density == 0.5 for t in tasks) and all(t.fcd_path is None for t in tasks)
    two = batch.plan_tasks([spec], "expert,oracle-pid,expert", 1, None, tmp_path, fcd=True)
    assert [(t.agent, t.seed) for t in two] == [("expert", 4), ("oracle-pid", 4)]
    assert two[1].fcd_path == str(tmp_path / "fcd" / "a__oracle-pid__s4.fcd.xml.gz")
    assert all(t.trace_path is None for t in batch.plan_tasks([spec], "expert", 1, None, tmp_path, traces=False))
    assert not batch.expected_complete(tasks)


def test_validate_rejects_unknown_agent_and_bad_route():
    with pytest.raises(ConfigError, match="unknown agent 'nope'"):
        batch.validate([_spec("a")], "nope")
    bad = dataclasses.replace(_spec("a"), via_edges=("sw_s", "zz"))
    with pytest.raises(ConfigError) as exc:
        batch.validate([bad], "expert")
    assert exc.value.field == "via_edges[1]"


def test_crash_and_hang_are_recorded_and_other_routes_kept(tmp_path):
    good, crash, hang = _spec("good"), _spec("crash"), _spec("hang")
    tasks = (batch.plan_tasks([good], "expert", 1, None, tmp_path, traces=False)
             + batch.plan_tasks([crash], "test_crasher", 1, None, tmp_path, traces=False)
             + batch.plan_tasks([hang], "test_hanger", 1, None, tmp_path, traces=False))
    lines: list[str] = []
    t0 = time.monotonic()
    # the good route takes ~1 s of wall time on a quiet machine (spawn + import + 25 s of simulation at
    # density 0); the limit leaves room for a loaded one, where it took more than 6 s
    batch.run_local(tasks, workers=3, route_wall_s=20.0, progress=lines.append)
    wall = time.monotonic() - t0
    assert batch.expected_complete(tasks)
    recs = {json.loads(Path(t.record_path).read_text())["route_id"]: json.loads(Path(t.record_path).read_text())
            for t in tasks}
    assert recs["good"]["status"] == "completed" and recs["good"]["route_completion"] == 100.0
    assert recs["good"]["wall_split_s"]["real_time_factor"] > 1.0
    assert recs["crash"]["status"] == "failed"
    assert recs["crash"]["error"] == "worker process died (exit code 7)"
    assert recs["crash"]["agent"] == "test_crasher" and recs["crash"]["route_completion"] == 0.0
    from fusionassurance.scoring.records import source_sha256

    for t in tasks:  # what every record signs, driven (the episode's record) or failed (the batch's)
        r = recs[t.spec.id]
        assert (r["route_sha256"], r["scorer_revision"], r["source_sha256"]) == (t.route_sha256, SCORER_REVISION,
                                                                                 source_sha256())
    assert recs["crash"]["driving_score"] == 0.0
    assert recs["hang"]["status"] == "failed"
    assert recs["hang"]["error"] == "killed after 20 s wall time"
    assert 20.0 <= wall < 90.0
    assert lines[0].startswith("expected: 3 run(s), about ")  # the cost estimate comes first
    assert len(lines) == 4 and any("crash test_crasher seed 4: failed" in l for l in lines)


def test_error_record_town_matches_episode_record_town(tmp_path):
    from fusionassurance.world.town import town_for_net

    net = tmp_path / "mynet.net.xml"
    net.write_text("<net/>")
    spec = dataclasses.replace(_spec("u"), town=None, net=str(net))
    task = batch.plan_tasks([spec], "expert", 1, None, tmp_path)[0]
    assert batch.error_record(task, "boom")["town"] == town_for_net(net, 1000.0).name == "mynet"


def test_resume_reruns_failed_missing_and_stale_records_only(tmp_path):
    a, b, c, d = (_spec(x) for x in "abcd")
    tasks = batch.plan_tasks([a, b, c, d], "expert", 1, None, tmp_path, traces=False)
    (expert_hash,) = set(batch.agent_config_hashes(tasks))
    for t, status in zip(tasks[:3], ["completed", "failed", "blocked"]):
        Path(t.record_path).parent.mkdir(parents=True, exist_ok=True)
        Path(t.record_path).write_text(json.dumps({"status": status, "agent": "expert", "seed": 4, "density": 0.0,
                                                   "agent_config_hash": expert_hash,
                                                   "world": world_signature(), "scorer_revision": SCORER_REVISION,
                                                   "route_sha256": t.route_sha256,
                                                   "numerics": numerics.fingerprint(torch=False)}))
    Path(tasks[2].record_path).write_text(Path(tasks[2].record_path).read_text().replace("0.0", "1.0"))  # other density
    assert [batch.finished(t) for t in tasks] == [True, False, False, False]
    assert [t.spec.id for t in batch.to_run(tasks)] == ["b", "c", "d"]
    assert len(batch.to_run(tasks, overwrite=True)) == 4
    # a record of another agent configuration (another checkpoint, other controller settings) runs again
    rec = json.loads(Path(tasks[0].record_path).read_text())
    Path(tasks[0].record_path).write_text(json.dumps({**rec, "agent_config_hash": "0123456789abcdef"}))
    said = []
    assert batch.finished(tasks[0]) and not batch.finished(tasks[0], expert_hash)
    assert [t.spec.id for t in batch.to_run(tasks, progress=said.append)] == ["a", "b", "c", "d"]
    assert said and "another agent configuration" in said[0]
    # ... and so does a record of an older world (another revision or traffic behaviour)
    for world in ({**world_signature(), "revision": WORLD_REVISION - 1}, None):
        Path(tasks[0].record_path).write_text(json.dumps({**rec, "world": world}))
        assert batch.finished(tasks[0]) and not batch.finished(tasks[0], expert_hash)
    # ... and so does a record that does not say which kernels it ran on (made before fingerprints)
    Path(tasks[0].record_path).write_text(json.dumps({**rec, "numerics": None}))
    assert batch.finished(tasks[0]) and not batch.finished(tasks[0], expert_hash)
    assert [t.spec.id for t in batch.to_run(tasks, progress=said.append)] == ["a", "b", "c", "d"]
    assert "unknown numerical kernels" in said[-1]
    # one made under other known kernels (another kind of machine) is kept, unless the batch asks for this machine's
    Path(tasks[0].record_path).write_text(json.dumps({**rec, "numerics": {**rec["numerics"], "signature": "elsewhere"}}))
    assert batch.finished(tasks[0], expert_hash) and not batch.finished(tasks[0], expert_hash, same_kernels=True)
    assert [t.spec.id for t in batch.to_run(tasks)] == ["b", "c", "d"]
    assert [t.spec.id for t in batch.to_run(tasks, same_kernels=True, progress=said.append)] == ["a", "b", "c", "d"]
    assert "other numerical kernels" in said[-1]
    Path(tasks[0].record_path).write_text(json.dumps(rec))
    assert batch.finished(tasks[0], expert_hash)
    Path(tasks[0].record_path).write_text("{ half a reco")  # a torn file (not from our atomic writes) reruns
    assert not batch.finished(tasks[0])


def test_resume_reruns_records_of_another_scorer_route_file_or_world_and_counts_other_source(tmp_path):
    from fusionassurance.scoring.records import route_sha256, source_sha256, write_json_atomic
    from fusionassurance.report.summary import write_summary

    specs = [_spec(x) for x in ("same", "source", "scorer", "noscorer", "route", "noroute", "world")]
    tasks = batch.plan_tasks(specs, "expert", 1, None, tmp_path, traces=False)
    (expert_hash,) = set(batch.agent_config_hashes(tasks))
    assert all(t.route_sha256 == route_sha256(t.spec) for t in tasks)
    base = {"status": "completed", "agent": "expert", "seed": 4, "density": 0.0, "agent_config_hash": expert_hash,
            "world": world_signature(), "scorer_revision": SCORER_REVISION, "source_sha256": source_sha256(),
            "numerics": numerics.fingerprint(torch=False), "route_completion": 100.0, "infraction_score": 1.0,
            "driving_score": 100.0, "infractions": [], "events": [], "repetition": 0}
    changes = {"same": {}, "source": {"source_sha256": "0" * 64}, "scorer": {"scorer_revision": SCORER_REVISION - 1},
               "noscorer": {"scorer_revision": None}, "route": {"route_sha256": "f" * 64}, "noroute": {"route_sha256": None},
               "world": {"world": {**world_signature(), "revision": WORLD_REVISION - 1}}}
    for t in tasks:
        rec = {**base, "route_id": t.spec.id, "route_sha256": t.route_sha256, **changes[t.spec.id]}
        write_json_atomic(Path(t.record_path), {k: v for k, v in rec.items() if v is not None})
    states = {t.spec.id: batch.record_state(t, expert_hash) for t in tasks}
    assert states == {"same": "finished", "source": "finished", "scorer": "scorer", "noscorer": "scorer",
                      "route": "route", "noroute": "route", "world": "world"}
    said: list[str] = []
    assert [t.spec.id for t in batch.to_run(tasks, progress=said.append)] == ["scorer", "noscorer", "route", "noroute",
                                                                              "world"]
    assert said == ["5 record(s) are stale, running them again: 2 of another scorer revision (or none), "
                    "2 of another route file (route_sha256, or none), "
                    "1 of another world signature (world revision or traffic behaviour)"]
    # --reuse adopts by the same rule: the records of other source only, none of another scorer, route or world
    fresh = batch.plan_tasks(specs, "expert", 1, None, tmp_path / "fresh", traces=False)
    assert batch.adopt(fresh, [tmp_path]) == {str(tmp_path): 2}
    assert sorted(p.name for p in (tmp_path / "fresh" / "records").glob("*.json")) == [
        "same__expert__s4.json", "source__expert__s4.json"]
    # a route file edited since the record: its hash changes with its bytes, and the record is stale
    toml = tmp_path / "edited.toml"
    toml.write_text('id = "edited"\ntown = "town01"\nvia_edges = ["sw_s", "s_c"]\ndensity = 0.0\nseed = 4\n')
    from fusionassurance.world.route import load_route_file

    (edited,) = batch.plan_tasks([load_route_file(toml)], "expert", 1, None, tmp_path, traces=False)
    write_json_atomic(Path(edited.record_path), {**base, "route_id": "edited", "route_sha256": edited.route_sha256})
    assert batch.finished(edited, expert_hash)
    toml.write_text(toml.read_text() + "# a comment\n")
    (again,) = batch.plan_tasks([load_route_file(toml)], "expert", 1, None, tmp_path, traces=False)
    assert again.route_sha256 != edited.route_sha256 and batch.record_state(again, expert_hash) == "route"
    # the summary says how many records other source drove (a missing fingerprint counts as other source)
    Path(edited.record_path).unlink()
    rec = json.loads(Path(tasks[0].record_path).read_text())
    rec.pop("source_sha256")
    write_json_atomic(Path(tasks[1].record_path.replace("source__", "nosource__")), {**rec, "route_id": "nosource"})
    summary = write_summary(tmp_path)
    assert summary["source"] == {"records": 8, "this_source": 6, "other_source": 2, "unknown_source": 1,
                                 "source_sha256": source_sha256()}
    assert json.loads((tmp_path / "summary.json").read_text())["source"]["other_source"] == 2
    assert ("2 of 8 records were driven by other source (source_sha256 differs from this tree's; 1 of them carry "
            "none: made before records signed their source)") in (tmp_path / "summary.md").read_text()


def test_records_sign_their_route_scorer_and_source(tmp_path):
    import hashlib

    from fusionassurance.scoring.records import route_sha256, source_sha256, tree_sha256
    from fusionassurance.scoring.leaderboard import SCORER_REVISION as rev
    from fusionassurance.world.route import load_route_file, parse_route

    toml = tmp_path / "r1.toml"
    toml.write_text('id = "r1"\ntown = "town01"\nvia_edges = ["sw_s"]\n')
    assert route_sha256(load_route_file(toml)) == hashlib.sha256(toml.read_bytes()).hexdigest()
    # a route not from a file (generated): its canonical content, whatever its source label says
    gen = parse_route({"id": "g", "town": "town01", "via_edges": ["sw_s"], "density": 0.5}, "<generated>")
    assert route_sha256(gen) == route_sha256(dataclasses.replace(gen, source="<other label>"))
    assert route_sha256(gen) != route_sha256(dataclasses.replace(gen, density=0.6))
    # the source fingerprint: paths and bytes of the *.py files only
    pkg = tmp_path / "pkg"
    (pkg / "sub").mkdir(parents=True)
    (pkg / "a.py").write_text("x = 1\n")
    (pkg / "sub" / "b.py").write_text("y = 2\n")
    first = tree_sha256(pkg)
    (pkg / "notes.txt").write_text("not source")
    assert tree_sha256(pkg) == first
    (pkg / "sub" / "b.py").write_text("y = 3\n")
    assert tree_sha256(pkg) != first
    (pkg / "sub" / "b.py").write_text("y = 2\n")
    (pkg / "sub" / "b.py").rename(pkg / "sub" / "c.py")
    assert tree_sha256(pkg) != first
    assert source_sha256() == source_sha256() and len(source_sha256()) == 64
    # the failed record a batch writes signs them too
    (task,) = batch.plan_tasks([_spec("sig")], "expert", 1, None, tmp_path)
    rec = batch.error_record(task, "boom")
    assert (rec["route_sha256"], rec["scorer_revision"], rec["source_sha256"]) == (task.route_sha256, rev,
                                                                                    source_sha256())


def test_a_stale_record_stays_until_replaced_and_a_dead_worker_still_gets_its_error_record(tmp_path):
    (task,) = batch.plan_tasks([_spec("crash")], "test_crasher", 1, None, tmp_path, traces=False)
    stale = {"status": "completed", "agent": "test_crasher", "seed": 4, "density": 0.0, "driving_score": 100.0,
             "agent_config_hash": "0123456789abcdef", "world": world_signature()}
    Path(task.record_path).parent.mkdir(parents=True)
    Path(task.record_path).write_text(json.dumps(stale))
    (rec,) = batch.run_local([task], workers=1, progress=lambda _: None)
    # the worker died before writing: its error record replaces the stale one (which is not read back as the result)
    assert rec["status"] == "failed" and "died" in rec["error"]
    assert json.loads(Path(task.record_path).read_text())["status"] == "failed"
    # while a worker drives a stale record's task again, the stale record is still there (a batch stopped
    # now would keep it: a resume reruns it), until the new record replaces it
    import threading

    (hang,) = batch.plan_tasks([_spec("hang")], "test_hanger", 1, None, tmp_path, traces=False)
    Path(hang.record_path).write_text(json.dumps({**stale, "agent": "test_hanger"}))
    done: list = []
    runner = threading.Thread(target=lambda: done.extend(batch.run_local([hang], 1, route_wall_s=4.0,
                                                                         progress=lambda _: None)))
    runner.start()
    time.sleep(2.0)
    assert runner.is_alive() and json.loads(Path(hang.record_path).read_text())["driving_score"] == 100.0
    runner.join(timeout=60)
    assert done[0]["status"] == "failed" and "killed" in done[0]["error"]
    assert json.loads(Path(hang.record_path).read_text())["status"] == "failed"


def test_error_record_has_the_full_schema():
    spec = _spec("ev", events=[{"type": "cut_in", "at_m": 50.0}])
    task = batch.plan_tasks([spec], "expert", 1, None, Path("/nonexistent"))[0]
    rec = batch.error_record(task, "boom")
    assert rec["status"] == "failed" and rec["reason"] == rec["error"] == "boom"
    assert (rec["route_completion"], rec["infraction_score"], rec["driving_score"]) == (0.0, 1.0, 0.0)
    assert rec["events"] == [{"id": "cut_in_0", "type": "cut_in", "ability": "merging", "trigger_m": 50.0,
                              "triggered_t": None, "actors": [], "success": False, "why": "route failed"}]


@pytest.fixture(scope="module")
def local_ray():
    """A small Ray on this machine; its workers find the test agents module."""
    # keep the test's Ray on loopback (read by ray at import): nothing but 127.0.0.1
    os.environ["RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER"] = "0"
    ray = pytest.importorskip("ray")
    here = str(Path(__file__).resolve().parent)
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False, configure_logging=False,
             _node_ip_address="127.0.0.1", runtime_env={"env_vars": {"PYTHONPATH": os.pathsep.join([here, os.environ.get("PYTHONPATH", "")])}})
    assert all(n["NodeManagerAddress"] == "127.0.0.1" for n in ray.nodes())
    yield ray
    ray.shutdown()


def test_ray_backend_runs_the_batch_with_crash_isolation(local_ray, tmp_path):
    good, crash = _spec("good"), _spec("crash")
    tasks = (batch.plan_tasks([good], "expert", 1, None, tmp_path)
             + batch.plan_tasks([crash], "test_crasher", 1, None, tmp_path, traces=False))
    lines: list[str] = []
    batch.run_ray(tasks, workers=2, route_wall_s=600.0, progress=lines.append)  # no task hangs: a loaded machine must not kill the good one
    assert batch.expected_complete(tasks)
    recs = {t.spec.id: json.loads(Path(t.record_path).read_text()) for t in tasks}
    assert recs["good"]["status"] == "completed" and recs["good"]["driving_score"] == 100.0
    assert recs["good"]["host"]
    assert Path(tasks[0].trace_path).stat().st_size > 1000  # the trace came back from the worker
    assert recs["crash"]["status"] == "failed" and "died" in recs["crash"]["error"]
    # the same record as the local backend gives (the run is deterministic)
    local = batch.execute(dataclasses.replace(tasks[0], trace_path=None))
    skip = {"wall_time_s", "wall_split_s", "host"}
    assert {k: v for k, v in local.items() if k not in skip} == {k: v for k, v in recs["good"].items() if k not in skip}
    # resume on Ray: the finished record stays, the failed one reruns
    before = Path(tasks[0].record_path).read_text()
    again: list[str] = []
    assert [r["route_id"] for r in batch.run_ray(tasks, workers=2, progress=again.append)] == ["crash"]
    assert again[0] == "1 record(s) finished already; running 1"
    assert Path(tasks[0].record_path).read_text() == before


def test_paper_drives_its_rows_on_ray(local_ray, tmp_path):
    from fusionassurance.experiments.paper import run_paper

    lines: list[str] = []
    run_paper([_spec("good")], ["expert"], 1, tmp_path, workers=2, backend="ray", progress=lines.append)
    rec = json.loads((tmp_path / "records" / "good__expert__s4.json").read_text())
    assert rec["status"] == "completed" and rec["host"]  # driven by a Ray worker, record shipped back
    assert numerics.same_kernels(rec)  # the worker ran under the same kernel caps
    assert "| expert |  |  |  | 100.00 | 1.000 | 100.00 | completed 1 |" in (tmp_path / "paper.md").read_text()


def test_resume_key_ignores_where_the_checkpoint_lies_but_not_what_it_holds():
    from fusionassurance.running.episode import config_hash, resume_key

    cfg = {"class": "x.NetworkAgent", "kwargs": {"checkpoint": "/a/clone/planner.pt"},
           "config": {"checkpoint": "/a/clone/planner.pt", "checkpoint_sha256": "5322d9c4a9359881", "w": 1.0}}
    moved = json.loads(json.dumps(cfg).replace("/a/clone/", "/elsewhere/"))
    assert config_hash(cfg) != config_hash(moved) and resume_key(cfg) == resume_key(moved)
    other = json.loads(json.dumps(cfg).replace("5322d9c4a9359881", "0000000000000000"))
    assert resume_key(other) != resume_key(cfg)  # other weights
    assert resume_key({**cfg, "config": {**cfg["config"], "w": 2.0}}) != resume_key(cfg)  # other settings
    assert resume_key({"class": "x.Expert", "kwargs": {}, "config": {}}) == config_hash(
        {"class": "x.Expert", "kwargs": {}, "config": {}})
