"""``decomplex-bt skills``: every skill the robot has, with its arguments, preconditions and effects (docs/skills.md)."""

from __future__ import annotations

import argparse
import json
from typing import Any

#: the version of the ``skills --json`` shape (raised only when a key changes meaning; new keys may appear)
CATALOGUE_VERSION = 1


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``skills`` command."""
    p = sub.add_parser(
        "skills", help="list the robot's skills with their arguments, preconditions and effects",
        description="List every skill of the skill table (decomplex_bt/contract/skills.py): its arguments and "
        "their types, the preconditions and effects of its PDDL operator (planning/domain.pddl) and, for a "
        "condition skill, its outcomes. A robot served with the skill server SDK answers these skills "
        "(docs/skill-server.md).")
    p.add_argument("--json", action="store_true", help="print one JSON object instead of text")
    p.set_defaults(func=run)


def _text(entry: dict[str, Any]) -> list[str]:
    args = ", ".join(f"{a['name']}: {a['type']}" for a in entry["arguments"])
    lines = [f"{entry['name']}({args})", f"    {entry['summary']}"]
    pddl = entry["pddl"]
    if pddl is None:
        lines.append("    preconditions: none (answered at once; not a PDDL operator)")
    else:
        lines.append(f"    preconditions: {' '.join(pddl['preconditions']) or 'none'}")
        effects = [*pddl["adds"], *(f"(not {d})" for d in pddl["deletes"])]
        lines.append(f"    effects: {' '.join(effects) or 'none'}")
    if entry["condition"]:
        lines.append(f"    outcome: {' / '.join(entry['outcomes'])} (a condition: the reply's outcome chooses the branch)")
    return lines


def run(args: argparse.Namespace) -> int:
    """Print the catalogue, as text or JSON."""
    from decomplex_bt.planning.catalogue import skill_catalogue

    catalogue = skill_catalogue()
    if args.json:
        print(json.dumps({"version": CATALOGUE_VERSION, "skills": catalogue}, indent=2))
        return 0
    print("\n\n".join("\n".join(_text(entry)) for entry in catalogue))
    print(f"\n{len(catalogue)} skills; `decomplex-bt skills --json` gives them as JSON (docs/skills.md)")
    return 0
