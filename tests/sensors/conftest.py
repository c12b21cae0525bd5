"""Fixtures for the sensor tests (``town01_net`` comes from tests/conftest.py)."""

from __future__ import annotations

import pytest


@pytest.fixture(scope="session")
def suite():
    from fusionassurance.sensors import SensorSuite

    return SensorSuite(seed=0)
