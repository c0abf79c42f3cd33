"""``decomplex-bt worlds``: the worlds a bare ``--world NAME`` can name, with what is in each.

A bare name is looked up in ``./worlds/`` first, then in the worlds that ship
with decomplex_bt (docs/worlds.md); this command lists both, in that order,
so a user outside a checkout sees which names work and where the files are.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

from decomplex_bt.contract.errors import WorldError


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``worlds`` command."""
    p = sub.add_parser(
        "worlds", help="list the worlds --world NAME can name (shipped ones and ./worlds/)",
        description="List the world files a bare --world NAME finds: those in ./worlds/ first, then the ones "
        "that ship with decomplex_bt, each with its rooms, furniture, objects and people. "
        "The world file format is described in docs/worlds.md.")
    p.add_argument("--json", action="store_true", help="print one JSON object instead of text")
    p.set_defaults(func=run)


def world_entry(path: Path, source: str) -> dict[str, Any]:
    """What ``worlds`` says about one file: its name, path, where it comes from and its counts (or its error)."""
    from decomplex_bt.contract.world import load_world

    entry: dict[str, Any] = {"name": path.stem, "path": str(path), "source": source}
    try:
        world = load_world(path)
    except WorldError as exc:
        entry["error"] = str(exc)
        return entry
    rooms = world.rooms()
    entry.update({
        "world": world.name,
        "rooms": len(rooms),
        "furniture": len(world.places) - len(rooms),
        "objects": len(world.objects),
        "people": len(world.people),
        "robot_at": world.robot_at,
    })
    return entry


def list_worlds() -> list[dict[str, Any]]:
    """One entry per world file a bare name reaches, in lookup order (``./worlds/``, then the shipped ones)."""
    from decomplex_bt.contract.world import shipped_worlds_dir, world_files, world_folders

    shipped = shipped_worlds_dir()
    entries: list[dict[str, Any]] = []
    for folder in world_folders():
        source = "shipped" if shipped is not None and folder.resolve() == shipped.resolve() else "local"
        entries += [world_entry(path, source) for path in world_files(folder)]
    return entries


def summary(entry: dict[str, Any]) -> str:
    """The one-line description of an entry: its counts, or why it does not load."""
    if "error" in entry:
        return f"does not load: {entry['error']}"
    return (f"{entry['rooms']} rooms, {entry['furniture']} pieces of furniture, {entry['objects']} objects, "
            f"{entry['people']} people; the robot starts at {entry['robot_at']}")


def run(args: argparse.Namespace) -> int:
    """Print the worlds, as text or JSON."""
    from decomplex_bt.contract.world import world_folders

    entries = list_worlds()
    if args.json:
        print(json.dumps({"worlds": entries, "folders": [str(f) for f in world_folders()]}, indent=2))
        return 0
    if not entries:
        print("no world files found (looked in " + ", ".join(str(f) for f in world_folders()) + ")")
        return 0
    width = max(len(e["name"]) for e in entries)
    for e in entries:
        print(f"{e['name']:<{width}}  {summary(e)}")
        print(f"{'':<{width}}  {e['path']}" + (" (./worlds/ comes first)" if e["source"] == "local" else ""))
    loadable = [e["name"] for e in entries if "error" not in e]
    example = "apartment" if "apartment" in loadable else (loadable or ["NAME"])[0]
    print(f"\nuse one with --world NAME (e.g. decomplex-bt plan --world {example} \"turn on the tv\"); "
          "a path to any world file works too")
    return 0
