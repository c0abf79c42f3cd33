"""The ``decomplex-bt`` command line: a thin layer that parses options and calls the library.

Each command lives in its own module here and exposes ``register(subparsers)``,
which adds its sub-parser and sets ``func`` to a handler taking the parsed
arguments and returning the exit code. Errors of the project's own types
become one line on stderr and their exit code; anything else is a bug and
becomes one line too (exit 70). No traceback reaches the user unless
``--debug`` is given.
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys
from collections.abc import Iterator, Sequence
from contextlib import contextmanager

from decomplex_bt.cli.terminal import printable
from decomplex_bt.contract.errors import DecomplexError

#: command modules, in the order ``--help`` lists them
COMMANDS: tuple[str, ...] = (
    "parse",
    "train",
    "evaluate",
    "plan",
    "tree",
    "run",
    "world",
    "worlds",
    "serve",
    "send",
    "inspect",
)


INTERNAL_ERROR_EXIT = 70
"""Exit code of an unexpected internal error (EX_SOFTWARE in sysexits.h)."""


def build_parser() -> argparse.ArgumentParser:
    """The top-level parser with every command module that is present registered."""
    parser = argparse.ArgumentParser(
        prog="decomplex-bt",
        description="Turn a complex English instruction into a behaviour tree and run it on a robot.",
    )
    parser.add_argument("--debug", action="store_true", help="show full tracebacks on errors")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in COMMANDS:
        try:
            module = importlib.import_module(f"decomplex_bt.cli.{name}")
        except ModuleNotFoundError as exc:  # a command whose module is not written yet
            if exc.name == f"decomplex_bt.cli.{name}":
                continue
            raise
        module.register(sub)
    return parser


@contextmanager
def _extensions(args: argparse.Namespace) -> Iterator[None]:
    """Install the extension packs the command works with: those of installed Python packages, and those its
    ``--models`` were trained with (docs/extensions.md), so language, planning and world all know them."""
    from decomplex_bt.app.extensions import entry_point_packs, installed, packs_of_models

    packs = entry_point_packs()
    if hasattr(args, "models"):
        packs += [p for p in packs_of_models(args.models) if p.name not in {q.name for q in packs}]
    with installed(*packs):
        yield


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``decomplex-bt`` console script."""
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        with _extensions(args):
            return int(args.func(args) or 0)
    except DecomplexError as exc:
        if args.debug:
            raise
        print(f"decomplex-bt {args.command}: {printable(exc, keep_newlines=True)}", file=sys.stderr)
        return exc.exit_code
    except KeyboardInterrupt:
        print(f"decomplex-bt {args.command}: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        # the reader of stdout went away (`... | head`): stop quietly; the interpreter's own
        # flush at exit would raise again, so stdout goes to /dev/null (Python's signal docs)
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 141
    except Exception as exc:  # a bug: one line, the traceback only with --debug
        if args.debug:
            raise
        print(
            f"decomplex-bt {args.command}: internal error, {type(exc).__name__}: {printable(exc)} "
            "(a bug in decomplex_bt; rerun with --debug for the traceback and report it)",
            file=sys.stderr,
        )
        return INTERNAL_ERROR_EXIT


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
