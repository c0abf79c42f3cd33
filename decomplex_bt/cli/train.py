"""``decomplex-bt train [--hrc DIR] [--extra DIR]... [--output DIR]``: train every language model from the corpus."""

from __future__ import annotations

import argparse

from decomplex_bt.contract.errors import InputError
from decomplex_bt.nlu.language import SPACY_MODEL


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "train", help="train the task, argument and dependency CRFs",
        description="Train all six CRFs (task; arguments none/naive/max_joint; dependency full/-TF) on the "
        "corpus' train split and the blind sets' train-split parts (and HuRIC data with --hrc) and write them "
        "with a manifest.json.")
    p.add_argument("--output", metavar="DIR", default=None,
                   help="where to write the models (default: the package's decomplex_bt/models)")
    p.add_argument("--hrc", metavar="DIR", default=None, help="also train on the HuRIC files in DIR")
    p.add_argument("--hrc-only", action="store_true", help="train on the --hrc data alone, not the corpus")
    p.add_argument("--corpus", metavar="FILE", default=None, help="JSONL corpus file (default: the compiled corpus)")
    p.add_argument("--split", choices=("train", "dev", "test", "all"), default="train",
                   help="corpus split to train on (default: train; of the shipped corpus, with the blind sets' "
                        "train-split parts)")
    p.add_argument("--spacy-model", default=None, help=f"spaCy pipeline name (default: {SPACY_MODEL})")
    p.add_argument("--extra", metavar="DIR", action="append", default=[],
                   help="also train on the examples of the extension pack in DIR (repeatable; needs --output): "
                        "the models then understand its task types, and every command given --models with them "
                        "installs the pack (docs/extensions.md)")
    p.add_argument("--augment-share", type=float, default=None, metavar="SHARE",
                   help="share of the examples that also train in one reworded copy, 0-1 (default: the "
                        "cross-validated share of decomplex_bt.nlu.training.AUGMENT_SHARE; 0: none)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from decomplex_bt.app.extensions import load_pack, train_with_packs
    from decomplex_bt.corpus import load_examples, load_training_examples

    if args.hrc_only and not args.hrc:
        raise InputError("--hrc-only needs --hrc DIR")
    examples = []
    if not args.hrc_only:
        if args.split == "train" and args.corpus is None:
            examples = load_training_examples()
        else:
            examples = load_examples(None if args.split == "all" else args.split, path=args.corpus)
    if args.hrc:
        from decomplex_bt.corpus.huric import read_hrc_dir

        examples += read_hrc_dir(args.hrc)
    if args.augment_share is not None and not 0.0 <= args.augment_share <= 1.0:
        raise InputError(f"--augment-share must be between 0 and 1, not {args.augment_share:g}")
    packs = [load_pack(d) for d in args.extra]
    manifest = train_with_packs(examples, packs, output_dir=args.output, spacy_model=args.spacy_model,
                                augment_share=args.augment_share)
    with_packs = f", {manifest['extension_examples']} of them from {', '.join(p.name for p in packs)}" if packs else ""
    print(
        f"trained {len(manifest['models'])} models on {manifest['examples']} examples{with_packs} "
        f"({manifest['total_bytes'] / 1024:.0f} KiB) in {manifest['seconds']:.1f} s"
    )
    return 0
