"""``python -m decomplex_bt.bench``: run every benchmark and print one Markdown table.

The table is also written to ``bench/results.md`` (``--output``). ``--quick``
runs fewer repetitions (for a smoke check, not for quoting numbers);
``--only AREA`` runs one area.
"""

from __future__ import annotations

import argparse
import datetime as _dt
import importlib
import platform
import sys
from pathlib import Path

from decomplex_bt.bench import BenchRow

AREAS: tuple[str, ...] = ("interpret", "planning", "bt", "world", "service", "recording", "live")


def format_table(rows: list[BenchRow]) -> str:
    """The rows as one Markdown table."""
    lines = [
        "| area | measured | median | floor | floor median | ratio | note |",
        "|---|---|---:|---|---:|---:|---|",
    ]
    for r in rows:
        floor = f"{r.floor:.3f} {r.unit}" if r.floor is not None else ""
        ratio = f"{r.ratio:.2f}" if r.ratio is not None else ""
        lines.append(f"| {r.area} | {r.what} | {r.median:.3f} {r.unit} | {r.floor_name} | {floor} | {ratio} | {r.note} |")
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m decomplex_bt.bench", description=__doc__)
    parser.add_argument("--quick", action="store_true", help="fewer repetitions (smoke check only)")
    parser.add_argument("--only", choices=AREAS, action="append", help="run only this area (repeatable)")
    parser.add_argument("--output", default="bench/results.md", help="where to write the Markdown table")
    args = parser.parse_args(argv)
    rows: list[BenchRow] = []
    for area in args.only or AREAS:
        try:
            module = importlib.import_module(f"decomplex_bt.bench.{area}")
        except ModuleNotFoundError as exc:
            if exc.name == f"decomplex_bt.bench.{area}":
                print(f"(no benchmark module for {area})", file=sys.stderr)
                continue
            raise
        print(f"measuring {area} ...", file=sys.stderr, flush=True)
        rows.extend(module.measure(quick=args.quick))
    table = format_table(rows)
    header = (
        f"Measured {_dt.datetime.now().strftime('%Y-%m-%d %H:%M')} on {platform.machine()}, "
        f"Python {platform.python_version()}, `python -m decomplex_bt.bench{' --quick' if args.quick else ''}`; "
        "medians over repeated runs in one process.\n\n"
    )
    print(table)
    out = Path(args.output)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(header + table + "\n", encoding="utf-8")
    return 0


if __name__ == "__main__":
    sys.exit(main())
