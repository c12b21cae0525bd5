"""Fixtures for the planner network tests: a tiny model config (CPU-cheap),
synthetic frames, and one tiny collected dataset shared by the module tests.

libsumo hosts one simulation per process: the collection drives its routes
one after the other and closes each world."""

from __future__ import annotations

import numpy as np
import pytest
import torch

TINY_MODEL = {
    "d_model": 32, "heads": 2, "camera_channels": [8, 16, 32], "lidar_cnn_channels": [8, 16, 32],
    "pointnet_channels": 8, "ff_dim": 64, "gru_hidden": 16, "encoder_layers": 1, "decoder_layers": 1,
    "max_points": 4000,
}


@pytest.fixture(autouse=True)
def _one_thread():
    torch.set_num_threads(1)
    torch.manual_seed(0)


@pytest.fixture(scope="session")
def tiny_model_dict():
    return dict(TINY_MODEL)


@pytest.fixture
def tiny_cfg():
    from fusionassurance.model.settings import model_config

    return model_config(TINY_MODEL)


def synthetic_sample(rng: np.random.Generator, objects: int = 2) -> dict:
    """A frame with the dataset's keys: random images and points, straight
    waypoints at a random speed, a few BEV objects."""
    from fusionassurance.core.planner_output import Obstacle, encode_obstacles

    speed = float(rng.uniform(0.0, 8.0))
    t = 0.5 * (np.arange(10) + 1)
    wp = np.stack([speed * t, 0.1 * rng.normal() * t**2], 1).astype(np.float32)
    obs = [Obstacle(float(rng.uniform(0, 17)), float(rng.uniform(-9, 9)), float(rng.uniform(-3, 3)), 4.5, 1.9,
                    float(rng.uniform(0, 5))) for _ in range(objects)]
    pts = np.concatenate([rng.uniform([-2, -15, -0.5, 0], [30, 15, 3, 1], (3000, 4))]).astype(np.float32)
    return {"cameras": rng.integers(0, 255, (3, 120, 160, 3), dtype=np.uint8), "lidar": pts, "speed_mps": speed,
            "target_point_m": np.array([20.0, rng.uniform(-5, 5)], np.float32), "waypoints_m": wp,
            "bev_objects": encode_obstacles(obs), "red_light": float(rng.random() < 0.5),
            "stop_sign": float(rng.random() < 0.5), "junction": float(rng.random() < 0.5), "light_state": 0}


@pytest.fixture
def synthetic_batch():
    def make(n: int = 4, seed: int = 0):
        from fusionassurance.model.train import Collate

        rng = np.random.default_rng(seed)
        return Collate(4000)([synthetic_sample(rng) for _ in range(n)])
    return make


@pytest.fixture(scope="session")
def tiny_routes():
    """Two short training routes (a training town and a random route on town01)."""
    from fusionassurance.running.collect import training_routes

    specs = training_routes(1, seed=0, towns=("train01", "town01"))
    return specs[:2]


@pytest.fixture(scope="session")
def tiny_dataset(tmp_path_factory, tiny_routes):
    """A collected dataset: two routes, four frames each."""
    from fusionassurance.running.collect import collect

    out = tmp_path_factory.mktemp("planner_data")
    collect(out, routes=tiny_routes, frames_per_route=4, seed=0, progress=False)
    return out


class _WarmCache:
    """A cache folder for ``FUSIONASSURANCE_CACHE`` in which ``warm(encoder)`` exports that encoder's
    shipped checkpoint once per session (the ONNX graph and its sidecars, ``model.runtime``):
    an export takes minutes on a loaded CPU, so the tests that need one share it."""

    def __init__(self, root):
        self.root = root
        self._done: set[str] = set()

    def warm(self, encoder: str = "pointpillars"):
        import os

        if encoder not in self._done:
            from fusionassurance.agents.network import _sha256, default_checkpoint, load_planner
            from fusionassurance.model import runtime

            saved = os.environ.get("FUSIONASSURANCE_CACHE")
            os.environ["FUSIONASSURANCE_CACHE"] = str(self.root)
            try:
                ck = default_checkpoint(encoder)
                model, meta = load_planner(ck, encoder)
                runtime.exported(model, _sha256(ck), meta)
            finally:
                if saved is None:
                    os.environ.pop("FUSIONASSURANCE_CACHE")
                else:
                    os.environ["FUSIONASSURANCE_CACHE"] = saved
            self._done.add(encoder)
        return self.root


@pytest.fixture(scope="session")
def onnx_cache(tmp_path_factory):
    return _WarmCache(tmp_path_factory.mktemp("fusionassurance_cache"))
