"""Compile the corpus: hand files plus generated examples, checked, into ``data/corpus.jsonl``.

``python -m decomplex_bt.corpus.build`` reads every ``hand/*.yaml``, runs the
generator with its fixed seed, computes each gold graph with
:func:`decomplex_bt.graph.build_graph`, validates everything and writes one
``Example.to_dict()`` per line, sorted by id. The output is byte-for-byte the
same for the same inputs. Any problem stops the build with the full list.
"""

from __future__ import annotations

import argparse
import json
import sys
from collections import Counter
from pathlib import Path

from decomplex_bt.contract.errors import CorpusError, DecomplexError
from decomplex_bt.corpus import CORPUS_FILE, HAND_DIR, Example
from decomplex_bt.corpus.composition import same_wording
from decomplex_bt.corpus.generator import generate, generate_hard
from decomplex_bt.corpus.markup import check_files
from decomplex_bt.corpus.validate import validate_corpus
from decomplex_bt.nlu.language import load_language


def hand_files(hand_dir: Path = HAND_DIR) -> list[Path]:
    """The hand-written source files, in name order."""
    return sorted(hand_dir.glob("*.yaml"))


def compile_corpus(hand_dir: Path = HAND_DIR) -> list[Example]:
    """Every hand and generated example with its gold graph, sorted by id (CorpusError listing all problems)."""
    nlp = load_language()
    examples, problems = check_files(hand_files(hand_dir), nlp)
    if problems:
        raise CorpusError(f"{len(problems)} problems in the hand files:\n" + "\n".join(problems))
    written = {same_wording(e.text) for e in examples}
    # Dropped, not regenerated (generated ids come from the text: the others keep theirs).
    for generated in (generate(nlp), generate_hard(nlp)):
        kept = [g for g in generated if same_wording(g.text) not in written]
        written |= {same_wording(g.text) for g in kept}
        examples += kept
    problems = validate_corpus(examples, nlp)
    if problems:
        raise CorpusError(f"{len(problems)} problems in the corpus:\n" + "\n".join(problems))
    return sorted(examples, key=lambda e: e.id)


def write_corpus(examples: list[Example], path: Path = CORPUS_FILE) -> None:
    """One JSON object per line, keys in a fixed order, UTF-8, newline-terminated."""
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        with path.open("w", encoding="utf-8", newline="\n") as fh:
            for ex in examples:
                fh.write(json.dumps(ex.to_dict(), ensure_ascii=False) + "\n")
    except OSError as exc:
        raise CorpusError(f"cannot write the corpus to {path}: {exc.strerror or exc}") from exc


def main(argv: list[str] | None = None) -> int:
    """Build and write the corpus; print how many examples came from where."""
    parser = argparse.ArgumentParser(prog="python -m decomplex_bt.corpus.build", description=__doc__.splitlines()[0])
    parser.add_argument("--output", type=Path, default=CORPUS_FILE, help="where to write the JSONL (default: %(default)s)")
    args = parser.parse_args(argv)
    try:
        examples = compile_corpus()
        write_corpus(examples, args.output)
    except DecomplexError as exc:
        print(f"build failed: {exc}", file=sys.stderr)
        return 1
    by_source = Counter(e.source for e in examples)
    by_split = Counter(e.split for e in examples)
    print(f"wrote {len(examples)} examples to {args.output}")
    print("  by source: " + ", ".join(f"{k} {v}" for k, v in sorted(by_source.items())))
    print("  by split:  " + ", ".join(f"{k} {by_split[k]}" for k in ("train", "dev", "test")))
    return 0


if __name__ == "__main__":
    sys.exit(main())
