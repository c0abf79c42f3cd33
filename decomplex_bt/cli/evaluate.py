"""``decomplex-bt eval [--split test|dev|train|all] [--blind NAME] [--hrc DIR] [--json]``: the evaluation tables."""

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
    p.add_argument("--split", choices=("train", "dev", "test", "all"), default="test",
                   help="corpus split (default: test; 'all' for every example of --corpus)")
    p.add_argument("--blind", metavar="NAME", default=None,
                   help="evaluate on a blind set shipped with the corpus (e.g. 'stranger'), all of it")
    p.add_argument("--hrc", metavar="DIR", default=None, help="evaluate on the HuRIC files in DIR instead")
    p.add_argument("--corpus", metavar="FILE", default=None, help="JSONL corpus file (default: the compiled corpus)")
    p.add_argument("--models", metavar="DIR", default=None, help="directory of trained models (default: shipped)")
    p.add_argument("--spacy-model", default=None, help=f"spaCy pipeline name (default: {SPACY_MODEL})")
    p.add_argument("--json", action="store_true", help="print the results as one JSON object")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from decomplex_bt.corpus import load_blind_set, load_examples
    from decomplex_bt.nlu.evaluation import evaluate, render

    if args.hrc:
        from decomplex_bt.corpus.huric import read_hrc_dir

        examples, where = read_hrc_dir(args.hrc), f"HuRIC {args.hrc}"
    elif args.blind:
        examples, where = load_blind_set(args.blind), f"blind set {args.blind}"
    else:
        split = None if args.split == "all" else args.split
        examples, where = load_examples(split, path=args.corpus), f"{args.split} split"
    results = evaluate(examples, models_dir=args.models, spacy_model=args.spacy_model)
    results["data"] = where
    if args.json:
        print(json.dumps(results, indent=2))
    else:
        render(results, title=f"({where})")
    return 0
