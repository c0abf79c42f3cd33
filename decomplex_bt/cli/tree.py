"""``decomplex-bt tree TEXT --world WORLD``: the behaviour tree an instruction compiles to, without running it."""

from __future__ import annotations

import argparse
from pathlib import Path

from decomplex_bt.cli.options import add_pipeline_options, answerer_from_args, pipeline_config
from decomplex_bt.contract.errors import ExecutionError


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``tree`` command."""
    p = sub.add_parser(
        "tree", help="show the behaviour tree of an instruction (text, dot, PNG, BehaviorTree.CPP XML)",
        description="Interpret TEXT, plan it in WORLD's initial state and print the compiled behaviour tree. "
        "--xml writes BehaviorTree.CPP v4 XML that Groot2 opens; --png needs Graphviz's dot.")
    p.add_argument("text", help="the instruction")
    p.add_argument("--dot", metavar="FILE", help="also write Graphviz dot text to FILE")
    p.add_argument("--png", metavar="FILE", help="also render a PNG to FILE (needs graphviz installed)")
    p.add_argument("--xml", metavar="FILE", help="also write BehaviorTree.CPP v4 XML to FILE")
    p.add_argument("--unicode", action="store_true", help="unicode symbols instead of plain ASCII")
    add_pipeline_options(p, "compile")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Print (and optionally write out) the tree of one instruction."""
    from decomplex_bt.app.pipeline import Pipeline
    from decomplex_bt.bt.display import stdout_is_utf8, text_tree, write_dot, write_png
    from decomplex_bt.bt.xml import tree_to_xml

    pipeline = Pipeline(pipeline_config(args))
    world = pipeline.load_world(args.world)
    plan = pipeline.plan(pipeline.interpret(args.text, world), world, answerer=answerer_from_args(args))
    tree = pipeline.compile(plan, world)
    print(text_tree(tree.root, unicode=args.unicode and stdout_is_utf8()), end="")
    if args.dot:
        write_dot(tree.root, args.dot)
    if args.png:
        write_png(tree.root, args.png)
    if args.xml:
        try:
            Path(args.xml).write_text(tree_to_xml(tree.root), encoding="utf-8")
        except OSError as exc:
            raise ExecutionError(f"cannot write the XML file {args.xml}: {exc.strerror}") from exc
    return 0
