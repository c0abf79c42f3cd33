"""What the world tests share: a fresh simulation of the apartment (the shared ``apartment`` fixture)."""

from __future__ import annotations

from collections.abc import Iterator

import pytest

from decomplex_bt.contract.world import WorldModel
from decomplex_bt.world.simulation import WorldSimulation


@pytest.fixture
def sim(apartment: WorldModel) -> Iterator[WorldSimulation]:
    """A headless PyBullet simulation of the apartment, closed after the test."""
    with WorldSimulation(apartment) as simulation:
        yield simulation
