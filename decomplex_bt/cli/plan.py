"""``decomplex-bt plan --world WORLD TEXT``: ground and plan an instruction, print the plan.

The text is interpreted with the trained models, or ``--interpretation
FILE.json`` plans a stored Interpretation (docs/interpretation.md) instead. A
plan prints as an indented tree, or as ExecutionPlan JSON with ``--json``. An
instruction that cannot be grounded or planned prints one line and exits 2.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from decomplex_bt.cli.options import add_pipeline_options, answerer_from_args, pipeline_config
from decomplex_bt.contract.errors import InputError
from decomplex_bt.contract.interpretation import Interpretation


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``plan`` command."""
    p = sub.add_parser(
        "plan",
        help="ground and plan an instruction in a world",
        description="Interpret TEXT (or read --interpretation FILE), ground it in WORLD and plan every task.",
    )
    p.add_argument("text", nargs="?", help='the instruction, e.g. "Bring me the mug if it is on the kitchen table"')
    p.add_argument("--interpretation", metavar="FILE", help="plan this Interpretation JSON instead of interpreting TEXT")
    p.add_argument("--json", action="store_true", help="print the ExecutionPlan JSON")
    add_pipeline_options(p, "plan", world_default="apartment")
    p.set_defaults(func=run)


def _load_interpretation(path: str) -> Interpretation:
    try:
        return Interpretation.from_dict(json.loads(Path(path).read_text(encoding="utf-8")))
    except FileNotFoundError:
        raise InputError(f"interpretation file {path} not found") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"cannot read interpretation file {path}: {exc}") from None
    except (json.JSONDecodeError, KeyError, TypeError, ValueError) as exc:
        raise InputError(f"{path} is not an Interpretation JSON (docs/interpretation.md): {exc}") from None


def run(args: argparse.Namespace) -> int:
    """Print the plan of one instruction (or stored Interpretation)."""
    from decomplex_bt.app.pipeline import Pipeline
    from decomplex_bt.planning.display import format_plan

    if (args.text is None) == (args.interpretation is None):
        raise InputError("give either TEXT or --interpretation FILE")
    pipeline = Pipeline(pipeline_config(args))
    world = pipeline.load_world(args.world)
    interpretation = _load_interpretation(args.interpretation) if args.interpretation else pipeline.interpret(args.text, world)
    plan = pipeline.plan(interpretation, world, answerer=answerer_from_args(args))
    print(json.dumps(plan.to_dict(), indent=2) if args.json else format_plan(plan))
    return 0
