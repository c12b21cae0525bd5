"""FusionAssurance-SUMO: the one command line. Each sub-command parses its
arguments and calls one function of the package.

The same command three ways: ``fusionassurance ...`` (the console script
``pip install`` makes), ``python -m fusionassurance ...`` and ``runner.py ...``
(a shim calling ``main``).

Each command imports what it needs inside its function, so that
``runner.py --help`` and the light commands start without loading torch,
casadi or libsumo."""

from __future__ import annotations

import argparse
import json
import os
import signal
import sys
from pathlib import Path

from .core.errors import ConfigError
from .cli_data import add_data_commands
from .cli_nets import cmd_check_net, cmd_routes, cmd_traffic, route_specs
from .core.paths import RESULTS_DIR, ROUTES_DIR


def cmd_settings(args) -> int:
    from .running.settings import check_settings_file, settings_text

    if args.part == "switches":  # the mpc_pf preset's additions to the paper (control/switches.py)
        from .control import switches
        from .control.settings import load_preset

        print(switches.markdown_table(load_preset("mpc_pf")), end="")
        return 0
    print(check_settings_file(args.check) if args.check else settings_text(args.part, args.markdown))
    return 0


def cmd_agents(args) -> int:
    from .agents.registry import CONTROLLER_BASES, available

    for name, desc in available().items():
        print(f"{name:<20} {desc}")
    print("plug-ins (docs/plugins.md):")
    print(f"{'FILE.py:Class':<24} a user's Agent subclass in a Python file")
    print(f"{'package.module:Class':<24} a user's Agent subclass in an importable module")
    for name, (*_, desc) in CONTROLLER_BASES.items():
        print(f"{name + ' --controller C':<24} {desc}, with a user's controller C: FILE.toml (a preset), "
              "FILE.py:Class or package.module:Class")
    return 0


def cmd_evaluate(args) -> int:
    from .agents.registry import resolve
    from .running import batch

    reuse = _reuse_dirs(args.reuse)
    specs = route_specs(args)
    agents = batch.agent_list(args.agent)
    # default results/AGENT[_AGENT...], by the names the records carry (a plug-in's 'stem.Class', 'BASE+CONTROLLER')
    labels = [resolve(a, args.checkpoint, args.controller).label for a in agents]
    out = Path(args.out) if args.out else RESULTS_DIR / "_".join(labels)
    tasks = batch.plan_batch(specs, agents, out, args.seeds, args.density if not args.net else None,
                             checkpoint=args.checkpoint, controller=args.controller, traces=not args.no_traces,
                             fcd=args.fcd, settings=args.settings)  # bad input stops here, before any simulation
    if args.gui:
        return _gui(tasks[0])
    summary = batch.run_batch(tasks, out, [args.prog, *args.argv], workers=args.workers, backend=args.backend,
                              address=args.address, resume=args.resume, overwrite=args.overwrite, reuse=reuse,
                              same_kernels=args.same_kernels, route_wall_s=args.route_wall_s)
    print(json.dumps({a: {k: g[k] for k in ("n", "route_completion", "infraction_score", "driving_score",
                                            "success_rate", "outcomes")}
                      for a, g in summary["agents"].items()}, indent=1))
    print(f"table: {out / 'summary.md'}")
    return 0 if batch.expected_complete(tasks) else 1


def _reuse_dirs(value: str | None) -> list[Path]:
    """``--reuse DIR[,DIR...]``: batch folders to adopt finished records from (``batch.adopt``)."""
    dirs = [Path(d) for d in value.split(",") if d] if value else []
    for d in dirs:
        if not (d / "records").is_dir():
            raise ConfigError("--reuse", None, f"{d} is not a batch folder (it has no records/)")
    return dirs


def _gui(task) -> int:
    from .running.episode import run_episode, setup_route

    if not os.environ.get("DISPLAY"):
        raise ConfigError("--gui", None, "no display ($DISPLAY is not set); sumo-gui needs one")
    rec = run_episode(setup_route(task.spec), task.agent, task.seed, task.density, gui=True,
                      agent_kwargs=task.agent_kwargs)
    print(json.dumps({k: rec[k] for k in ("route_id", "status", "route_completion", "infraction_score",
                                          "driving_score", "reason")}, indent=1))
    return 1 if rec["status"] == "failed" else 0


def cmd_build_nets(args) -> int:
    from .world.netbuild import build_town, check_town, town_names

    names = args.towns or town_names()
    bad = 0
    for name in names:
        if args.check:
            ok = check_town(name)
            bad += not ok
            print(f"{name}: {'matches its sources' if ok else 'DIFFERS from its sources (run build-nets)'}")
        else:
            print(f"{name}: built {build_town(name)}")
    return 1 if bad else 0


def cmd_bench(args) -> int:
    if args.what == "controller":
        from .control.solve_bench import run_benchmark

        result = run_benchmark(n_steps=args.steps, seed=args.seed)
    elif args.what == "sim":
        from .running.sim_bench import bench_sim

        result = bench_sim(args.route, args.agent or "expert", args.density, args.sim_s, scenarios=args.scenarios,
                           agent_kwargs={"runtime": args.runtime} if args.runtime else None)
    elif args.what == "batch":
        from .running.scaling_bench import DEFAULT_CONFIGS, DEFAULT_ROUTES, bench_batch  # lazy: the batch machinery

        result = bench_batch(args.routes or DEFAULT_ROUTES, args.agent or "fusionassurance",
                             args.configs or DEFAULT_CONFIGS, scenarios=args.scenarios,
                             progress=lambda line: print(line, file=sys.stderr, flush=True))
    elif args.what == "mpc":
        from .control.solve_bench import run_mpc_benchmark

        result = run_mpc_benchmark(seed=args.seed)
    elif args.what == "model":
        from .model.inference_bench import bench_inference

        result = bench_inference(checkpoint=args.checkpoint, config=args.config, frames=args.frames)
    elif args.what == "sensors":
        from .running.sensor_bench import run_benchmark as run_sensor_benchmark

        result = run_sensor_benchmark(route_id=args.route, frames=args.frames)
    print(json.dumps(result, indent=None if args.json else 1))
    return 0


def cmd_render(args) -> int:
    from .running.drive import render_route

    for path in render_route(args.route, args.t, Path(args.out), seed=args.seed, weather=args.weather,
                             daylight=args.daylight, density=args.density):
        print(path)
    return 0


def cmd_reproduce(args) -> int:
    import tempfile

    from .running.reproduce import reproduce

    out = Path(args.out) if args.out else Path(tempfile.mkdtemp(prefix="reproduce-"))
    names = [n for n in (args.records or "").split(",") if n] or None
    agents = [a for a in (args.agents or "").split(",") if a] or None
    res = reproduce(Path(args.dir), out, names, args.per_agent, agents, args.workers, scenarios=Path(args.scenarios))
    for r in res["records"]:
        verdict = ("reproduces" if r["reproduces"] else "STALE: today's code drives otherwise" if r["comparable"]
                   else "differs (made under another " + ", ".join(k for k, v in r["same"].items() if not v) + ")")
        print(f"{r['record']:<48} {verdict}  recorded {r['recorded']['status']} DS {r['recorded']['driving_score']}"
              f" / rerun {r['rerun']['status']} DS {r['rerun']['driving_score']}")
    print(json.dumps({k: res[k] for k in ("checked", "reproduced", "stale", "not_comparable")}, indent=1))
    print(f"details: {out / 'reproduce.json'}")
    return 0 if res["reproduced"] == res["checked"] else 1


def cmd_summarize(args) -> int:
    from .report.summary import write_summary

    summary = write_summary(Path(args.dir))
    print(json.dumps({"n": summary["n"], "agents": {a: {k: g[k] for k in ("n", "route_completion", "infraction_score",
                                                                           "driving_score", "success_rate")}
                                                    for a, g in summary["agents"].items()}}, indent=1))
    return 0


def cmd_report(args) -> int:
    from .report.tables import report

    dirs = [Path(d) for d in args.dirs]
    if args.html:
        from .report.html import write_html

        for d in dirs:
            if not d.is_dir():
                raise ConfigError(d, None, "no such directory")
            cases = [Path(c) for c in args.cases.split(",")] if args.cases else None
            page = write_html(d, cases=cases, replays=not args.no_replays, max_frames=args.replay_frames)
            print(f"html: {page}")
        if not all((d / "records").is_dir() and not (d / "case.json").is_file() for d in dirs):
            return 0
    md, _ = report(dirs, Path(args.out) if args.out else None, rewrite=not args.keep_summaries)
    print(md)
    return 0


def cmd_case(args) -> int:
    from .experiments.cases import run_case

    out = Path(args.out) if args.out else RESULTS_DIR / "cases" / f"case{args.number}"
    result = run_case(args.number, out, controllers=args.controllers.split(",") if args.controllers else None,
                      traces=True, figures=not args.no_figures)
    for e in result["controllers"]:
        kinds = ",".join(sorted({i["type"] for i in e["infractions"]})) or "-"
        md = "-" if e["min_distance_m"] is None else f"{e['min_distance_m']:.2f} m"
        print(f"{e['controller']:<22} {e['status']:<10} min distance {md:<9} infractions {kinds}")
    print(f"case: {out / 'case.json'}")
    return 0


def cmd_stress(args) -> int:
    from .running import batch
    from .experiments.stress import run_stress

    specs = route_specs(args)
    agents = batch.agent_list(args.agent)
    batch.validate(specs, agents)
    try:
        densities = [float(x) for x in args.densities.split(",") if x.strip()]
    except ValueError:
        raise ConfigError("--densities", None, f"expected numbers separated by commas, got {args.densities!r}")
    if not densities or any(not 0.0 <= d <= 10.0 for d in densities):
        raise ConfigError("--densities", None, "each density must be in [0, 10]")
    out = Path(args.out) if args.out else RESULTS_DIR / "stress"
    print(f"stress: {len(specs)} route(s) x {len(densities)} densities x {', '.join(agents)} -> {out}", flush=True)
    data = run_stress(specs, agents, densities, out, seeds=args.seeds, workers=args.workers,
                      resume=not args.overwrite, sensor_frames=args.sensor_frames)
    print((out / "stress.md").read_text())
    return 0 if all(r.get("n") for r in data["rows"]) else 1


def cmd_paper(args) -> int:
    from .agents.registry import available
    from .running import batch
    from .experiments.paper import paper_rows, run_paper

    reuse = _reuse_dirs(args.reuse)
    specs = route_specs(args)
    rows = paper_rows(list(available()))
    drive = batch.agent_list(args.rows) if args.rows else rows["run"]
    agents = rows["run"] + [a for a in drive if a not in rows["run"]]
    for method, why in rows["missing"].items():
        print(f"row missing: {method}: {why}")
    out = Path(args.out) if args.out else RESULTS_DIR / "paper"
    if args.estimate:  # what the whole run costs, per row, from the records' wall times; nothing is driven
        from .running import cost

        tasks = batch.plan_tasks(specs, drive, args.seeds, None, out)
        print(cost.format_row_costs(cost.row_costs(tasks), args.workers))
        return 0
    if not args.tables_only:
        batch.validate(specs, drive)
        print(f"paper: {len(specs)} route(s) x {args.seeds} seed(s) x {len(drive)} rows ({', '.join(drive)}) -> {out}",
              flush=True)
    out.mkdir(parents=True, exist_ok=True)
    with batch.audit(out, [args.prog, *args.argv], args.backend, args.workers):
        run_paper(specs, agents, args.seeds, out, workers=args.workers, resume=not args.overwrite, reuse=reuse,
                  drive=drive, tables_only=args.tables_only, backend=args.backend, address=args.address,
                  same_kernels=args.same_kernels)
    print((out / "paper.md").read_text())
    return 0


def cmd_audit_fcd(args) -> int:
    from .scoring.fcd_audit import audit_fcd, format_audit

    results = [audit_fcd(f) for f in args.files]
    if args.json:
        print(json.dumps(results, indent=1))
    else:
        for r in results:
            print(format_audit(r))
    return 0 if all(r["complete"] for r in results) else 1


def cmd_analyse(args) -> int:
    from .report.analyse import run

    data, md = run(args.analysis, args.dirs, agent=args.agent, seed=args.seed, old=args.old,
                   include_completed=args.all, base=args.base)
    print(json.dumps(data, indent=1) if args.json else md)
    return 0


def parser(prog: str = "fusionassurance") -> argparse.ArgumentParser:
    """The command line's parser (``prog`` names it in usage and help)."""
    p = argparse.ArgumentParser(prog=prog, description=__doc__.split("\n\n")[0])
    sub = p.add_subparsers(dest="command", required=True)

    def route_args(sp, with_select=True):
        sp.add_argument("--scenarios", default=str(ROUTES_DIR), help="folder of route files (TOML)")
        if with_select:
            sp.add_argument("--routes", default="all", help="'all', or comma-separated route ids / town names")
        sp.add_argument("--net", help="any SUMO .net.xml: evaluate on random routes generated on it")
        sp.add_argument("--random-routes", type=int, default=0, help="with --net: how many routes")
        sp.add_argument("--route-seed", type=int, default=0, help="with --net: seed of the route generator")
        sp.add_argument("--route-length-m", default="400,2000", metavar="MIN,MAX",
                        help="with --net: the routes' length bounds [m] (default 400,2000)")

    sp = sub.add_parser("routes", help="list the routes")
    route_args(sp)
    sp.add_argument("--json", action="store_true")
    sp.add_argument("--density", type=float, default=None)
    sp.set_defaults(func=cmd_routes)

    sp = sub.add_parser("check-net", help="what the testbed needs from a SUMO network: drivable edges, connected "
                        "parts, sidewalks and crossings, signal programs, junction connections, dead ends "
                        "(exit 1 on an error)")
    sp.add_argument("nets", nargs="+", help="SUMO .net.xml file(s)")
    sp.add_argument("--json", action="store_true")
    sp.set_defaults(func=cmd_check_net)

    sp = sub.add_parser("traffic", help="how SUMO's background traffic flows on a network at each density, the "
                        "ego parked: mean speed against the limit, share standing, gridlock removals")
    sp.add_argument("nets", nargs="+", help="SUMO .net.xml file(s)")
    sp.add_argument("--density", default="1", help="comma-separated densities (default 1)")
    sp.add_argument("--sim-s", type=float, default=400.0)
    sp.add_argument("--warmup-s", type=float, default=100.0, help="sampling starts here [s]")
    sp.add_argument("--seed", type=int, default=1)
    sp.add_argument("--json", action="store_true", help="a JSON object per line")
    sp.set_defaults(func=cmd_traffic)

    sp = sub.add_parser("agents", help="list the agents")
    sp.set_defaults(func=cmd_agents)

    sp = sub.add_parser("settings", help="print each part's settings (defaults, bounds, units) as TOML, "
                                         "or check a settings file")
    sp.add_argument("part", nargs="?", default=None,
                    choices=["all", "world", "scoring", "pid", "interfuser", "mpc", "switches"],
                    help="one part (default: all); 'switches': what the mpc_pf preset adds to the paper, one switch "
                         "each (a preset named mpc_pf-no-SWITCH turns one off; mpc_pf_paper has all of ours off)")
    sp.add_argument("--markdown", action="store_true", help="a table per part instead of TOML")
    sp.add_argument("--check", default=None, metavar="FILE.toml",
                    help="check a settings file for runner.py evaluate --settings ([world], [scoring]), or a "
                         "controller preset (--controller)")
    sp.set_defaults(func=cmd_settings)

    sp = sub.add_parser("evaluate", help="drive routes and write one record per route, agent and seed")
    sp.add_argument("--agent", default="fusionassurance",
                    help="agent name, or several: NAME,NAME,... (default: fusionassurance, the paper's agent); "
                         "a plug-in: FILE.py:Class or package.module:Class (docs/plugins.md)")
    sp.add_argument("--checkpoint", default=None,
                    help="planner checkpoint for the network agents (default: the shipped one of their lidar encoder)")
    sp.add_argument("--controller", default=None, metavar="FILE.toml|FILE.py:Class|package.module:Class",
                    help="a user's controller behind the agent(s): oracle, network or any oracle / network agent "
                         "(records name the agent BASE+CONTROLLER; docs/plugins.md)")
    route_args(sp)
    sp.add_argument("--seeds", type=int, default=1, help="repetitions per route (seed + 1000 k)")
    sp.add_argument("--density", type=float, default=None, help="traffic density multiplier (overrides the route's)")
    sp.add_argument("--out", default=None, help="batch directory (default results/AGENT[_AGENT...])")
    sp.add_argument("--workers", type=int, default=None,
                    help="simulations at once (default: the CPU count; with --backend ray: the cluster's CPUs)")
    sp.add_argument("--reuse", default=None,
                    help="DIR[,DIR...]: adopt the finished records of other batch folders made by the same agent "
                         "configuration (checkpoint content, settings), seed, density and world instead of driving them")
    sp.add_argument("--resume", action="store_true",
                    help="continue a batch in DIR: finished records are kept, failed or missing ones rerun")
    sp.add_argument("--overwrite", action="store_true", help="rerun every route, replacing existing records")
    sp.add_argument("--same-kernels", action="store_true",
                    help="when resuming (and with --reuse): keep only records made under this machine's numerical kernels "
                         "(numerics fingerprint); by default a record of any known kernels is kept, one of unknown "
                         "kernels (before fingerprints) is driven again")
    sp.add_argument("--backend", choices=["local", "ray"], default="local",
                    help="local processes (default), or a Ray cluster")
    sp.add_argument("--address", default=None, help="with --backend ray: the cluster (ray.init address, e.g. auto); "
                                                    "default: start a local Ray")
    sp.add_argument("--fcd", action="store_true", help="also write SUMO's FCD output per route (DIR/fcd/*.xml.gz)")
    sp.add_argument("--settings", default=None, metavar="FILE.toml",
                    help="the world's and the scorer's settings: [world] and [scoring] tables (runner.py settings "
                         "prints the defaults); records sign what differs from the defaults")
    sp.add_argument("--no-traces", action="store_true")
    sp.add_argument("--route-wall-s", type=float, default=3600.0, help="kill a route after this wall time")
    sp.add_argument("--gui", action="store_true", help="watch the first route in sumo-gui (needs a display)")
    sp.set_defaults(func=cmd_evaluate)

    sp = sub.add_parser("build-nets", help="compile sumo_nets/*/ with netconvert (or --check them)")
    sp.add_argument("towns", nargs="*")
    sp.add_argument("--check", action="store_true")
    sp.set_defaults(func=cmd_build_nets)

    sp = sub.add_parser("bench", help="benchmarks that print JSON")
    sp.add_argument("what", choices=["batch", "controller", "mpc", "model", "sensors", "sim"])
    sp.add_argument("--checkpoint", default=None, help="model: a checkpoint (default: an untrained default model)")
    sp.add_argument("--config", default=None, help="model: a model TOML, timed untrained (when no --checkpoint)")
    sp.add_argument("--json", action="store_true", help="one line of JSON")
    sp.add_argument("--steps", type=int, default=200)
    sp.add_argument("--seed", type=int, default=0)
    sp.add_argument("--route", default="town01_01", help="sim, sensors: the route")
    sp.add_argument("--frames", type=int, default=50, help="sensors: frames per density")
    sp.add_argument("--agent", default=None, help="sim: the agent (default expert); batch: (default fusionassurance)")
    sp.add_argument("--routes", default=None, help="batch: the routes (default: four of the network agent's cheapest)")
    sp.add_argument("--configs", default=None, metavar="BACKEND:WORKERS,...",
                    help="batch: what drives them, in turn (default local:1,local:2,ray:2)")
    sp.add_argument("--density", type=float, default=1.0, help="sim: traffic density")
    sp.add_argument("--sim-s", type=float, default=60.0, help="sim: simulated seconds")
    sp.add_argument("--runtime", choices=("onnx", "torch"), default=None,
                    help="sim, a network agent: run the network on ONNX Runtime (its default) or torch")
    sp.add_argument("--scenarios", default=str(ROUTES_DIR), help="sim: folder of route files")
    sp.set_defaults(func=cmd_bench)

    add_data_commands(sub)

    sp = sub.add_parser("render", help="write what the sensors see at time T of a route (PNGs)")
    sp.add_argument("--route", required=True)
    sp.add_argument("--t", type=float, required=True, help="simulation time [s]")
    sp.add_argument("--out", required=True)
    sp.add_argument("--seed", type=int, default=None)
    sp.add_argument("--weather", default=None, help="override the route's weather preset")
    sp.add_argument("--daylight", default=None, help="override the route's daylight preset")
    sp.add_argument("--density", type=float, default=None)
    sp.set_defaults(func=cmd_render)

    sp = sub.add_parser("case", help="drive the paper's corner case N (scenarios/cases/caseN.toml) with each controller")
    sp.add_argument("number", help="1, 2 or 3 (or a case file)")
    sp.add_argument("--out", default=None, help="folder for case.json, records, traces, figures (default results/cases/caseN)")
    sp.add_argument("--controllers", default=None, help="only these controller labels or agent names (comma-separated)")
    sp.add_argument("--no-figures", action="store_true")
    sp.set_defaults(func=cmd_case)

    sp = sub.add_parser("stress", help="sweep traffic density: DS, RC, deadlock/collision rates and compute per step")
    sp.add_argument("--agent", default="expert", help="agent name, or several: NAME,NAME,...")
    route_args(sp)
    sp.add_argument("--densities", default="0.5,1,2,3", help="traffic density multipliers, comma-separated")
    sp.add_argument("--seeds", type=int, default=1)
    sp.add_argument("--workers", type=int, default=1, help="simulations at once (default 1)")
    sp.add_argument("--out", default=None, help="folder (default results/stress): d<density>/ batches, stress.md/json/png")
    sp.add_argument("--overwrite", action="store_true", help="rerun finished routes (default: resume)")
    sp.add_argument("--sensor-frames", type=int, default=0,
                    help="also time the sensor suite at each density on the first route (frames; 0 = off)")
    sp.set_defaults(func=cmd_stress)

    sp = sub.add_parser("paper", help="the paper's Tables I and II: every row the testbed fields, on the same seeds")
    route_args(sp)
    sp.add_argument("--seeds", type=int, default=3, help="repetitions per route (seed + 1000 k)")
    sp.add_argument("--rows", default=None, help="drive only these agents now (default: every registered row of the "
                                                 "tables, the network ablations, the oracle agents and the expert); "
                                                 "the tables show every row with the runs it has")
    sp.add_argument("--same-kernels", action="store_true",
                    help="when resuming (and with --reuse): keep only records made under this machine's numerical kernels "
                         "(numerics fingerprint); by default a record of any known kernels is kept, one of unknown "
                         "kernels (before fingerprints) is driven again")
    sp.add_argument("--estimate", action="store_true",
                    help="print what the run costs per row (runs, expected worker-hours, from the records' wall times) "
                         "and drive nothing")
    sp.add_argument("--tables-only", action="store_true",
                    help="drive nothing: adopt (with --reuse), then write paper.md/json from the records the folder has "
                         "(rows short of runs marked partial)")
    sp.add_argument("--workers", type=int, default=1,
                    help="simulations at once (with --backend ray: at most this many tasks, 0 for the cluster's CPUs)")
    sp.add_argument("--backend", choices=["local", "ray"], default="local",
                    help="local processes, or a Ray cluster (the nodes need this package installed)")
    sp.add_argument("--address", default=None, help="with --backend ray: the cluster (ray.init address, e.g. auto); "
                                                    "default: a Ray started on this machine")
    sp.add_argument("--out", default=None, help="folder (default results/paper): records, traces, paper.md/json")
    sp.add_argument("--reuse", default=None,
                    help="DIR[,DIR...]: batch folders (e.g. results/network,results/expert) whose records of the same "
                         "agent configuration, seed and world revision are adopted instead of driven again")
    sp.add_argument("--overwrite", action="store_true", help="rerun finished routes (default: resume)")
    sp.set_defaults(func=cmd_paper)

    sp = sub.add_parser("reproduce", help="drive chosen records of a batch folder again and compare trace hashes")
    sp.add_argument("dir")
    sp.add_argument("--records", default=None, help="record names (comma-separated; default: --per-agent)")
    sp.add_argument("--per-agent", type=int, default=1, help="without --records: the N quickest records per agent")
    sp.add_argument("--agents", default=None, help="without --records: only these agents (comma-separated)")
    sp.add_argument("--out", default=None, help="folder for the reruns and reproduce.json (default: a temporary one)")
    sp.add_argument("--scenarios", default=str(ROUTES_DIR), help="folder of the route files the records were driven on")
    sp.add_argument("--workers", type=int, default=1)
    sp.set_defaults(func=cmd_reproduce)

    sp = sub.add_parser("summarize", help="rewrite the summary tables of a batch directory")
    sp.add_argument("dir")
    sp.set_defaults(func=cmd_summarize)

    sp = sub.add_parser("report", help="rebuild summaries from records and compare batch directories")
    sp.add_argument("dirs", nargs="+", metavar="DIR")
    sp.add_argument("--out", default=None, help="folder for report.md/.json and figures (default: DIR if only one)")
    sp.add_argument("--html", action="store_true",
                    help="also write DIR/report.html per directory: tables, outcome bars, case figures, GIF replays")
    sp.add_argument("--cases", default=None, help="with --html: corner-case folders to show too (comma-separated)")
    sp.add_argument("--no-replays", action="store_true", help="with --html: no GIF replays")
    sp.add_argument("--replay-frames", type=int, default=40, help="with --html: frames per replay")
    sp.add_argument("--keep-summaries", action="store_true",
                    help="compare from the records without writing each folder's summary files again")
    sp.set_defaults(func=cmd_report)

    sp = sub.add_parser("analyse", help="analyses of a batch folder: speed, standstill, lateral, failures, kernels, "
                                        "ablation",
                        description="speed: wall s per simulated s per agent and CPU; standstill: time standing while "
                        "the planner sees no reason to (needs traces); lateral: distance from the route's centre while "
                        "moving (needs traces; several folders); failures: per route, why it did not complete and its "
                        "first infraction (the last 30 s of planner state from traces where kept); kernels: outcome "
                        "changes when only the numerical kernels changed (records at --old against today's); ablation: "
                        "every row against --base on the (route, seed) pairs both drove, naming the switches a row "
                        "BASE+mpc_pf-no-SWITCH turned off; nets: per network of random routes (--net), completed "
                        "routes and the agent's pace against SUMO's cars on the same edges (several folders)")
    sp.add_argument("analysis", choices=("speed", "standstill", "lateral", "failures", "kernels", "ablation", "nets"))
    sp.add_argument("dirs", nargs="+", metavar="DIR", help="batch folder(s) (records/, traces/)")
    sp.add_argument("--agent", help="only this agent's records")
    sp.add_argument("--seed", type=int, help="only the runs of paper seed K (traffic seeds route index + 1000 (K - 1))")
    sp.add_argument("--old", default="1c82a3f", help="kernels: the commit holding the records without a fingerprint")
    sp.add_argument("--all", action="store_true", help="failures: list completed routes too (their first infraction)")
    sp.add_argument("--base", default="oracle-mpc-pf", help="ablation: the row the others are compared with")
    sp.add_argument("--json", action="store_true", help="print the data as JSON instead of Markdown")
    sp.set_defaults(func=cmd_analyse)

    sp = sub.add_parser("audit-fcd", help="contacts and pass-throughs of the ego, from SUMO's FCD output (--fcd)")
    sp.add_argument("files", nargs="+", metavar="FILE", help="FCD files (.xml or .xml.gz)")
    sp.add_argument("--json", action="store_true", help="print the audits as JSON")
    sp.set_defaults(func=cmd_audit_fcd)
    return p


def main(argv: list[str] | None = None, prog: str = "fusionassurance") -> int:
    """Run one command (``argv``, default ``sys.argv[1:]``); returns the exit status: 0, 1 (a batch
    short of records, a check that failed), 2 (bad input: one line naming the file and the field),
    128 + signal (stopped). ``prog`` is the name a batch's audit trail records the command under."""
    argv = list(sys.argv[1:] if argv is None else argv)
    args = parser(prog).parse_args(argv)
    args.prog, args.argv = prog, argv
    try:
        return args.func(args)
    except ConfigError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt as exc:  # SIGTERM (batch.Stopped) or Ctrl-C: the workers are ended already
        name = getattr(exc, "signame", "SIGINT")
        print(f"stopped: {exc or 'stopped by SIGINT'}; finished records are kept and the routes that were running "
              f"have none: the same command resumes (evaluate: with --resume)", file=sys.stderr)
        return 128 + signal.Signals[name].value
    except Exception as exc:  # a bad checkpoint: one line naming the file
        if type(exc).__name__ != "CheckpointError":
            raise
        print(f"error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
