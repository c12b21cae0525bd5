"""The CLI's commands about the planner network's data and training: `collect` (the expert's frames),
`dagger` (on-policy frames: the network drives, the expert labels, running.dagger) and `train`."""

from __future__ import annotations

import json


def cmd_collect(args) -> int:
    from .model.dataset import merge
    from .running.collect import collect, until_done

    if args.merge:
        index = merge(args.out, [p for p in args.merge.split(",") if p])
        print(json.dumps({k: v for k, v in index.items() if not isinstance(v, (list, dict))}, indent=1))
        return 0
    index = until_done(collect, args.out, routes=args.routes_per_town, frames=args.frames, seed=args.seed,
                       resume=not args.overwrite, frames_per_route=args.frames_per_route)
    print(json.dumps({k: v for k, v in index.items() if not isinstance(v, (list, dict))}, indent=1))
    return 0


def cmd_dagger(args) -> int:
    import dataclasses

    from .agents.network import check_checkpoint
    from .running.collect import until_done
    from .running.dagger import DaggerConfig, dagger, score_round

    if args.checkpoint:
        check_checkpoint(args.checkpoint)  # one clear error before any simulation
    if args.score:
        summary = score_round(args.checkpoint, args.out, per_town=args.score, workers=args.workers)
        for name, g in summary.get("agents", {}).items():
            print(json.dumps({"out": args.out, "agent": name, "checkpoint": args.checkpoint,
                              **{k: g.get(k) for k in ("routes", "driving_score", "route_completion", "infraction_score",
                                                       "outcomes")}}, indent=1, default=str))
        return 0
    cfg = DaggerConfig(beta=args.beta, controller=args.controller)
    if args.frames_per_route:
        cfg = dataclasses.replace(cfg, frames_per_route=args.frames_per_route)
    index = until_done(dagger, args.out, args.checkpoint, routes=args.routes_per_town, seed=args.seed, cfg=cfg,
                       frames=args.frames, resume=not args.overwrite)
    print(json.dumps({"out": args.out, "frames": index["frames"], **index["dagger"]["summary"]}, indent=1))
    return 0


def cmd_train(args) -> int:
    from .model.train import train

    overrides = {"train": {"epochs": args.epochs}} if args.epochs else None
    summary = train(args.config, args.data, args.out, overrides=overrides, init=args.init)
    print(json.dumps(summary, indent=1, default=str))
    return 0


def add_data_commands(sub) -> None:
    """`collect`, `dagger` and `train` on the CLI's subparsers."""
    sp = sub.add_parser("collect", help="record expert driving with sensors and labels for training")
    sp.add_argument("--out", default="data/planner", help="dataset folder (shards + index.json)")
    sp.add_argument("--routes-per-town", type=int, default=25, help="random training routes per town")
    sp.add_argument("--frames", type=int, default=None, help="stop after this many frames in all")
    sp.add_argument("--frames-per-route", type=int, default=None)
    sp.add_argument("--seed", type=int, default=0)
    sp.add_argument("--overwrite", action="store_true", help="redo finished shards (default: resume)")
    sp.add_argument("--merge", default=None, metavar="DIR[,DIR...]",
                    help="instead of collecting: make --out one dataset of these folders (collected in parallel)")
    sp.set_defaults(func=cmd_collect)

    sp = sub.add_parser("dagger", help="on-policy training data: the network drives training routes, the expert "
                                       "labels every frame for the state the network reached (DAgger)")
    sp.add_argument("--checkpoint", default=None, help="the network that drives (default: the shipped one)")
    sp.add_argument("--out", required=True, help="dataset folder (merge it with the expert's: collect --merge)")
    sp.add_argument("--routes-per-town", type=int, default=4, help="random training routes per town")
    sp.add_argument("--seed", type=int, default=100, help="the routes' seed (use one the other rounds did not)")
    sp.add_argument("--frames", type=int, default=None, help="stop after this many frames in all")
    sp.add_argument("--frames-per-route", type=int, default=None)
    sp.add_argument("--beta", type=float, default=0.0, help="share of 5 s windows the expert drives (DAgger's beta)")
    sp.add_argument("--controller", default="mpc_pf", help="the controller behind the network")
    sp.add_argument("--overwrite", action="store_true", help="redo finished shards (default: resume)")
    sp.add_argument("--score", type=int, default=0, metavar="N",
                    help="instead of collecting: drive the checkpoint on N held-out routes per training town "
                         "(running.dagger.validation_routes) into the batch folder --out, the round's closed-loop score")
    sp.add_argument("--workers", type=int, default=None, help="--score: worker processes")
    sp.set_defaults(func=cmd_dagger)

    sp = sub.add_parser("train", help="train the planner network on a collected dataset")
    sp.add_argument("--data", default="data/planner")
    sp.add_argument("--out", default="runs/planner")
    sp.add_argument("--config", default=None, help="model/training TOML (default: fusionassurance/model/configs/default.toml)")
    sp.add_argument("--epochs", type=int, default=None)
    sp.add_argument("--init", default=None, help="start from this checkpoint's weights (a DAgger round fine-tunes the last)")
    sp.set_defaults(func=cmd_train)
