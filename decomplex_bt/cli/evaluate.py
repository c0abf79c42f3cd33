"""``decomplex-bt eval [--split test|dev|train|heldout|all] [--blind NAME] [--hrc DIR] [--json]``: the evaluation tables."""

from __future__ import annotations

import argparse
import json

from decomplex_bt.nlu.language import SPACY_MODEL


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "eval", help="evaluate the trained models (the seed paper's tables)",
        description="Task P/R/F1, argument exact match and F1 per association variant, dependency F1 for the "
        "baseline, -TF and full models, control flow graph exact match and ordering error rate, and the graph "
        "figures and dependency F1 per phenomenon (negative branches, implicit and out-of-order dependents, "
        "merges, ...) beside the rule baseline.")
    p.add_argument("--split", choices=("train", "dev", "test", "heldout", "all"), default=None,
                   help="corpus split (default: test; 'all' for every example of --corpus); with --blind, the "
                        "part of the blind set in that split (default: all of it; 'heldout': its dev and test "
                        "parts, never trained on)")
    p.add_argument("--blind", metavar="NAME", default=None,
                   help="evaluate on a blind set shipped with the corpus (e.g. 'stranger')")
    p.add_argument("--hrc", metavar="DIR", default=None, help="evaluate on the HuRIC files in DIR instead")
    p.add_argument("--corpus", metavar="FILE", default=None, help="JSONL corpus file (default: the compiled corpus)")
    p.add_argument("--models", metavar="DIR", default=None, help="directory of trained models (default: shipped)")
    p.add_argument("--spacy-model", default=None, help=f"spaCy pipeline name (default: {SPACY_MODEL})")
    p.add_argument("--json", action="store_true", help="print the results as one JSON object")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from decomplex_bt.contract.errors import InputError
    from decomplex_bt.corpus import load_blind_part, load_examples
    from decomplex_bt.nlu.evaluation import evaluate, render

    if args.hrc:
        from decomplex_bt.corpus.huric import read_hrc_dir

        examples, where = read_hrc_dir(args.hrc), f"HuRIC {args.hrc}"
    elif args.blind:
        part = None if args.split in (None, "all") else args.split
        examples = load_blind_part(args.blind, part)
        where = f"blind set {args.blind}" + (f", {part} part" if part else "")
    else:
        if args.split == "heldout":
            raise InputError("--split heldout is for a blind set (--blind NAME); the corpus has dev and test")
        split_name = args.split or "test"
        split = None if split_name == "all" else split_name
        examples, where = load_examples(split, path=args.corpus), f"{split_name} split"
    results = evaluate(examples, models_dir=args.models, spacy_model=args.spacy_model)
    results["data"] = where
    if args.json:
        print(json.dumps(results, indent=2))
    else:
        render(results, title=f"({where})")
    return 0
