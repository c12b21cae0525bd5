"""The Ray backend of a batch (``runner.py evaluate --backend ray``): each
task in a fresh Ray worker process, its record, trace and FCD file sent
back and written here; the same records as ``batch.run_local``'s."""

from __future__ import annotations

import os
import platform
import tempfile
import time
from dataclasses import replace
from pathlib import Path
from typing import Callable

from ..core import numerics
from .tasks import DEFAULT_ROUTE_WALL_S, Task, begin, error_record, execute, progress_line
from ..scoring.records import write_json_atomic


def _ray_task(task: Task) -> dict:
    """Ray worker body: run with local temporary outputs and ship them back
    (a cluster node need not share the driver's disk)."""
    with tempfile.TemporaryDirectory(prefix="fa_ray_") as tmp:
        local = replace(task, record_path=os.path.join(tmp, "record.json"),
                        trace_path=os.path.join(tmp, "trace.parquet") if task.trace_path else None,
                        fcd_path=os.path.join(tmp, "fcd.xml.gz") if task.fcd_path else None)
        rec = execute(local)
        rec["host"] = platform.node()
        blobs = {}
        for key in ("trace_path", "fcd_path"):
            p = getattr(local, key)
            if p and os.path.isfile(p):
                with open(p, "rb") as fh:
                    blobs[key] = fh.read()
    return {"record": rec, "files": blobs}


def run_ray(tasks: list[Task], workers: int | None = None, address: str | None = None, overwrite: bool = False,
            route_wall_s: float = DEFAULT_ROUTE_WALL_S, progress: Callable[[str], None] | None = None,
            same_kernels: bool = False) -> list[dict]:
    """The same batch on a Ray cluster: ``address`` as for ray.init ('auto',
    'ray://host:10001', or None for a local Ray started here; an already
    initialised Ray is used as it is). Each task runs in a fresh worker
    process (max_calls=1), needing one CPU; at most ``workers`` at once
    (default: the cluster's CPUs). Records, traces and FCD files come back
    to this machine and are written here. The nodes need this package
    installed (same version)."""
    if address is None:  # a Ray started here binds to loopback only (read by ray at import)
        os.environ.setdefault("RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER", "0")
    import ray  # lazy: loads ray

    started_here = not ray.is_initialized()
    if started_here:
        local = {"_node_ip_address": "127.0.0.1"} if address is None else {}
        ray.init(address=address, include_dashboard=False, log_to_driver=False, configure_logging=False, **local)
    limit = workers or max(1, int(ray.cluster_resources().get("CPU", 1)))
    todo, rep = begin(tasks, overwrite, progress, same_kernels, limit)
    # the kernel caps (numerics.pin) reach a worker before it imports numpy: as its process environment
    remote = ray.remote(num_cpus=1, max_calls=1, max_retries=0,
                        runtime_env={"env_vars": {k: os.environ[k] for k in numerics.PINNED_VARS if k in os.environ}})(
        _ray_task)
    queue = list(todo)
    inflight: dict = {}
    out = []
    try:
        while queue or inflight:
            while queue and len(inflight) < limit:
                task = queue.pop(0)
                inflight[remote.remote(task)] = (task, time.monotonic())  # a stale record stays until replaced
                rep.started(task.record_path, task.label)
            ready, _ = ray.wait(list(inflight), num_returns=1, timeout=0.2)
            now = time.monotonic()
            for ref in list(inflight):
                task, t0 = inflight[ref]
                if ref in ready:
                    try:
                        res = ray.get(ref)
                        rec = res["record"]
                        for key, data in res["files"].items():
                            dest = getattr(task, key)
                            if dest:
                                _write_bytes_atomic(Path(dest), data)
                    except ray.exceptions.RayError as exc:
                        rec = error_record(task, _ray_error(exc))
                elif now - t0 > route_wall_s:
                    ray.cancel(ref, force=True)
                    rec = error_record(task, f"killed after {route_wall_s:.0f} s wall time")
                else:
                    continue
                del inflight[ref]
                write_json_atomic(Path(task.record_path), rec)
                out.append(rec)
                rep.finished(task.record_path, progress_line(task, rec, now - t0))
            rep.tick()
    finally:
        for ref in inflight:
            ray.cancel(ref, force=True)
        rep.close()
        if started_here:
            ray.shutdown()
    return out


def _ray_error(exc: Exception) -> str:
    import ray  # lazy: loads ray

    if isinstance(exc, ray.exceptions.WorkerCrashedError):
        return "worker process died (Ray worker crashed)"
    if isinstance(exc, ray.exceptions.RayTaskError):
        return f"{type(exc.cause).__name__ if exc.cause else 'error'}: {str(exc).splitlines()[-1]}"
    return f"{type(exc).__name__}: {str(exc).splitlines()[0] if str(exc) else ''}"


def _write_bytes_atomic(path: Path, data: bytes) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=path.name, suffix=".tmp", dir=path.parent)
    with os.fdopen(fd, "wb") as fh:
        fh.write(data)
    os.replace(tmp, path)
