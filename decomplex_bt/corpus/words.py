"""Build the robot's spelling word list from the corpus: ``python -m decomplex_bt.corpus.words``.

The running robot must not read the corpus, so the words of its training
split (with the lexicon's) are written once, at build time, into the package
data file :data:`decomplex_bt.nlu.spelling.WORDS_FILE` that
:class:`decomplex_bt.nlu.spelling.SpellingRepair` reads. Only the train split
is used: the dev and test splits measure how the repair copes with words it
was not given, and the blind sets are never read. Run it after
``python -m decomplex_bt.corpus.build``; a test checks the shipped file is up
to date.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from decomplex_bt.corpus import load_examples
from decomplex_bt.nlu.spelling import WORDS_FILE, write_word_list

WORDS_SPLIT = "train"
"""The corpus split whose words the robot knows."""


def build_word_list(path: str | Path = WORDS_FILE, corpus: str | Path | None = None) -> Path:
    """Write the word list of the corpus' train split (and the lexicon) to ``path``."""
    return write_word_list((ex.text for ex in load_examples(WORDS_SPLIT, path=corpus)), path)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m decomplex_bt.corpus.words", description=__doc__.splitlines()[0])
    p.add_argument("--output", default=str(WORDS_FILE), help="where to write the word list (default: the package's)")
    args = p.parse_args(argv)
    out = build_word_list(args.output)
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
