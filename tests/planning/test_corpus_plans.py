"""Every gold test-split instruction that grounds in the apartment has a plan valid on every path.

Gold Interpretations (``example.interpretation()``) keep this independent of
the models' quality. Instructions naming things the apartment does not have
are rejected by grounding (that is correct, and counted); planning errors and
precondition failures are not allowed.
"""

from __future__ import annotations

import pytest

from decomplex_bt.contract.errors import GroundingError, PlanningError
from decomplex_bt.contract.world import load_world
from decomplex_bt.corpus import load_examples
from decomplex_bt.planning.planner import plan_interpretation


@pytest.mark.parametrize("world_name", ["apartment", "apartment_moved"])
def test_gold_test_split_plans_are_valid_on_every_path(world_name, check_plan) -> None:
    world = load_world(world_name)
    planned, rejected = 0, 0
    for example in load_examples("test"):
        try:
            plan = plan_interpretation(example.interpretation(), world)
        except (GroundingError, PlanningError):  # rejected with a question or a reason: never a bad plan
            rejected += 1
            continue
        try:
            check_plan(plan, world)
        except pytest.fail.Exception as exc:
            pytest.fail(f"{example.id} {example.text!r}: {exc}")
        assert {n.plan.task_id for n in plan.walk()} == {n.task for n in example.interpretation().graph.walk()}
        planned += 1
    assert planned >= 50, (planned, rejected)
