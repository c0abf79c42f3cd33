"""``decomplex-bt plan --world WORLD TEXT``: ground and plan an instruction, print the plan.

The text is interpreted with the trained models, or ``--interpretation
FILE.json`` plans a stored Interpretation (CONTRACT §2 JSON) instead. A plan
prints as an indented tree, or as ExecutionPlan JSON with ``--json``. An
instruction that cannot be grounded or planned prints one line and exits 2.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from decomplex_bt.contract.errors import InputError
from decomplex_bt.contract.interpretation import Interpretation


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "plan",
        help="ground and plan an instruction in a world",
        description="Interpret TEXT (or read --interpretation FILE), ground it in WORLD and plan every task.",
    )
    p.add_argument("text", nargs="?", help='the instruction, e.g. "Bring me the mug if it is on the kitchen table"')
    p.add_argument("--world", default="apartment", help="world file or name in worlds/ (default: apartment)")
    p.add_argument("--interpretation", metavar="FILE", help="plan this Interpretation JSON instead of interpreting TEXT")
    p.add_argument("--json", action="store_true", help="print the ExecutionPlan JSON")
    p.add_argument("--ask", action="store_true", help="ask on the terminal when an argument is missing or ambiguous")
    p.add_argument("--deadline", type=float, default=5.0, metavar="S", help="planning deadline per task in seconds (default: 5)")
    p.add_argument(
        "--confirm-threshold", type=float, default=0.5, metavar="P",
        help="confirm tasks whose type or dependency confidence is below P (default: 0.5)",
    )
    p.set_defaults(func=run)


def _load_interpretation(path: str) -> Interpretation:
    try:
        return Interpretation.from_dict(json.loads(Path(path).read_text(encoding="utf-8")))
    except FileNotFoundError:
        raise InputError(f"interpretation file {path} not found") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(f"cannot read interpretation file {path}: {exc}") from None
    except (json.JSONDecodeError, KeyError, TypeError, ValueError) as exc:
        raise InputError(f"{path} is not an Interpretation JSON (CONTRACT §2): {exc}") from None


def run(args: argparse.Namespace) -> int:
    from decomplex_bt.contract.world import load_world
    from decomplex_bt.planning.display import format_plan
    from decomplex_bt.planning.planner import plan_interpretation
    from decomplex_bt.planning.questions import RefuseAnswerer, TerminalAnswerer

    if (args.text is None) == (args.interpretation is None):
        raise InputError("give either TEXT or --interpretation FILE")
    if args.deadline <= 0:
        raise InputError("--deadline must be positive")
    world = load_world(args.world)
    if args.interpretation:
        interpretation = _load_interpretation(args.interpretation)
    else:
        from decomplex_bt import Interpreter

        interpretation = Interpreter.load().interpret(args.text)
    plan = plan_interpretation(
        interpretation,
        world,
        answerer=TerminalAnswerer() if args.ask else RefuseAnswerer(),
        deadline_s=args.deadline,
        confirm_threshold=args.confirm_threshold,
    )
    print(json.dumps(plan.to_dict(), indent=2) if args.json else format_plan(plan))
    return 0
