"""``decomplex-bt parse [--json] TEXT`` / ``parse --json --batch FILE``: the Interpretation of instructions.

With ``--json`` one Interpretation JSON object (docs/interpretation.md) per
instruction; ``--batch FILE`` reads one instruction per line and prints JSON
Lines in the same order (an empty line gives an empty interpretation).
Without ``--json``: the tokens with their task and role tags, then the control
flow graph as an indented tree.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from decomplex_bt.cli.options import add_pipeline_options, pipeline_config
from decomplex_bt.cli.terminal import quote
from decomplex_bt.contract.errors import InputError
from decomplex_bt.contract.interpretation import GraphNode, Interpretation, Task


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "parse", help="find the tasks, arguments, dependencies and control flow graph of instructions",
        description="Interpret TEXT (or every line of --batch FILE) with the trained models.")
    p.add_argument("text", nargs="?", help="the instruction, e.g. \"Bring me some coffee if it is hot\"")
    p.add_argument("--batch", metavar="FILE", help="one instruction per line (parsed together with nlp.pipe)")
    p.add_argument("--json", action="store_true", help="print the Interpretation JSON (JSON Lines with --batch)")
    add_pipeline_options(p, "interpret")
    p.set_defaults(func=run)


def _read_batch(path: str) -> list[str]:
    try:
        return Path(path).read_text(encoding="utf-8").splitlines()
    except FileNotFoundError:
        raise InputError(f"batch file {path} not found") from None
    except UnicodeDecodeError:
        raise InputError(f"batch file {path} is not UTF-8 text") from None
    except OSError as exc:
        raise InputError(f"cannot read batch file {path}: {exc.strerror}") from None


def run(args: argparse.Namespace) -> int:
    from decomplex_bt.app.pipeline import Pipeline

    if (args.text is None) == (args.batch is None):
        raise InputError("give either TEXT or --batch FILE")
    if args.text is not None and not args.text.strip():
        raise InputError("the instruction is empty: say what the robot should do, e.g. parse \"go to the kitchen\"")
    texts = _read_batch(args.batch) if args.batch else [args.text]
    pipeline = Pipeline(pipeline_config(args))
    results = pipeline.interpret_batch(texts)
    interpreter = pipeline.interpreter
    for k, interp in enumerate(results):
        if args.json:
            print(json.dumps(interp.to_dict(), ensure_ascii=False))
        else:
            if k:
                print()
            print(readable(interp, [(t.text, t.idx) for t in interpreter.nlp.make_doc(interp.instruction)]))
    return 0


def _tags(interp: Interpretation, tokens: list[tuple[str, int]]) -> list[str]:
    """One tag string per token: ``t0:bringing`` at lexical units, ``t0:B-theme`` inside arguments."""
    tags: list[list[str]] = [[] for _ in tokens]
    for task in interp.tasks:
        for i, (text, start) in enumerate(tokens):
            end = start + len(text)
            if start == task.lexical_unit.start:
                tags[i].append(f"{task.id}:{task.type}")
            for arg in task.arguments:
                if arg.start <= start and end <= arg.end:
                    tags[i].append(f"{task.id}:{'B' if start == arg.start else 'I'}-{arg.role}")
    return [" ".join(t) or "O" for t in tags]


def _call(task: Task) -> str:
    args = ", ".join(
        f"{a.text}={a.resolved}" if a.resolved else a.text for a in task.arguments
    )
    return f"{task.lexical_unit.text.lower()}({args})"


def _tree(nodes: list[GraphNode], interp: Interpretation, indent: int) -> list[str]:
    pad = "  " * indent
    lines = []
    for node in nodes:
        task = interp.task(node.task)
        if not node.is_conditional:
            lines.append(f"{pad}{_call(task)}")
            continue
        merged = f"   (merged: {', '.join(node.merged)})" if node.merged else ""
        lines.append(f"{pad}if {_call(task)}:{merged}")
        for branch, children in (("then", node.then or []), ("else", node.else_ or [])):
            if children:
                lines.append(f"{pad}  {branch}")
                lines.extend(_tree(children, interp, indent + 2))
    return lines


def readable(interp: Interpretation, tokens: list[tuple[str, int]]) -> str:
    """The human view: tagged tokens, the tasks with confidences, then the graph as a tree."""
    fixed = [f"spelling: {c.original!r} -> {c.corrected!r} (p={c.confidence:.2f})" for c in interp.corrections]
    if not interp.tasks:
        return "\n".join([*fixed, f"{quote(interp.instruction)}: no task"])
    width = max(len(text) for text, _ in tokens)
    lines = [*fixed, *[f"{text:<{width}}  {tag}" for (text, _), tag in zip(tokens, _tags(interp, tokens))]]
    lines.append("")
    for t in interp.tasks:
        lines.append(
            f"{t.id} {t.type:<11} {t.dependency:<18} type p={t.confidence['type']:.2f} "
            f"dependency p={t.confidence['dependency']:.2f}  {_call(t)}"
        )
    lines.append("")
    lines.append("graph:")
    lines.extend(_tree(interp.graph.nodes, interp, 1))
    return "\n".join(lines)
