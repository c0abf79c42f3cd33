"""The corpus generator: annotated single and complex instructions, composed freely and checked.

Single-task examples are one clause in any phrasing, sometimes next to a
context sentence; complex ones (2-7 tasks) chain sequences and conditional
blocks (:mod:`decomplex_bt.corpus.blocks`); a few are context only. An
example is kept only if :func:`decomplex_bt.graph.build_graph` gives the graph
it was composed for and the validator finds no problem, so the labels follow
docs/interpretation.md. The seed is fixed: the same call gives the same corpus.

Run ``python -m decomplex_bt.corpus.generator [N]`` to print N samples.
"""

from __future__ import annotations

import hashlib
import random
import sys
from collections.abc import Callable, Sequence

from spacy.language import Language

from decomplex_bt.contract.errors import CorpusError, DecomplexError
from decomplex_bt.corpus import Example
from decomplex_bt.corpus import vocabulary as V
from decomplex_bt.corpus.blocks import BLOCK_JOINS, conditional_block, count_tasks, join_blocks, sequence
from decomplex_bt.corpus.clauses import Composer
from decomplex_bt.corpus.composition import Item, Piece, assemble, finish, render, same_wording
from decomplex_bt.corpus.gold import gold_graph
from decomplex_bt.corpus.hard import hard_case
from decomplex_bt.corpus.parsing import parse
from decomplex_bt.corpus.validate import validate_example
from decomplex_bt.nlu.language import load_language

SEED = 20261213


def single(c: Composer) -> list[Item]:
    """One task, in any phrasing, sometimes after or before a context sentence."""
    items = [*sequence(c, 1).items, "."]
    if c.chance(0.12):
        items = [*_context(c), *items]
    elif c.chance(0.05):
        items = [*items, *_context(c)]
    return items


def _context(c: Composer) -> list[Item]:
    """A context-only sentence, split into items."""
    sentence = c.pick(V.CONTEXT_SENTENCES)
    return [*sentence[:-1].split(" "), sentence[-1]]


def complex_(c: Composer) -> list[Item]:
    """2-7 tasks: sequences and conditional blocks in a varied order."""
    shape = c.weighted(
        (
            (("cond",), 8),
            (("seq",), 3),
            (("seq", "cond"), 4),
            (("cond", "seq"), 4),
            (("cond", "cond"), 2),
            (("seq", "cond", "seq"), 1),
        )
    )
    blocks = []
    joins: list[tuple[Item, ...]] = [c.weighted(BLOCK_JOINS) for _ in shape]
    for k in range(1, len(shape)):
        if c.chance(0.08):
            joins[k] = (".", *_context(c))  # a remark between two requests
    budget = 7
    for k, kind in enumerate(shape):
        c.frames_allowed = k == 0 or joins[k][-1] == "."
        left = len(shape) - k - 1
        if kind == "seq":
            n = c.weighted(((1, 4), (2, 3), (3, 1))) if len(shape) > 1 else c.weighted(((2, 5), (3, 3), (4, 1)))
            n = max(1, min(n, budget - left * 2 - 0))
            blocks.append(sequence(c, n, opening=k == 0))
        else:
            blocks.append(conditional_block(c, max(2, budget - left * 2)))
        budget -= count_tasks(blocks[-1].items)
        if not blocks[-1].lead_ok and joins[k][-1] != ".":
            joins[k] = (".",)
    c.frames_allowed = True
    items = join_blocks(blocks, joins)
    if c.chance(0.1):
        items = [*_context(c), *items]
    return items


def no_task(c: Composer) -> list[Item]:
    """A context-only utterance (one or two sentences, no task)."""
    first = _context(c)
    return first if c.chance(0.6) else [*first, *_context(c)]


def _style(c: Composer, items: list[Item]) -> list[Item]:
    """Sloppy typing variants: all lower case, no final punctuation, no commas."""
    if c.chance(0.1):
        items = [i for i in items if i != ","]
    if c.chance(0.12):
        for k, item in enumerate(items):
            if isinstance(item, Piece):
                item.text = item.text.lower()
            else:
                items[k] = item.lower()
    if c.chance(0.12) and items and items[-1] in (".", "?"):
        items = items[:-1]
    return items


def _compose(
    c: Composer, nlp: Language, wanted: Sequence[tuple[Callable[[Composer], list[Item]], int, Callable[[int], bool]]], prefix: str
) -> list[Example]:
    """``wanted`` examples from each builder, kept only when the graph rules and the validator agree."""
    examples: list[Example] = []
    seen: set[str] = set()
    for build, n, ok in wanted:
        made = 0
        attempts = 0
        while made < n:
            attempts += 1
            if attempts > 20 * n:
                raise CorpusError(f"generator: only {made} of {n} {build.__name__} examples came out valid; the composition rules and the graph rules disagree")
            items = _style(c, finish(build(c)))
            text, _ = render(items)
            if same_wording(text) in seen:
                continue
            doc = parse(nlp, text)
            example = assemble(items, lambda _: doc)  # noqa: B023  (assemble calls it at once)
            if not ok(len(example.tasks)):
                continue
            if gold_graph(example.tasks, example.text).to_list() != example.graph.to_list():
                continue  # the graph rules read it differently from how it was composed
            if validate_example(example, nlp, doc=doc):
                continue
            seen.add(same_wording(example.text))
            examples.append(example)
            made += 1
    for ex in examples:
        ex.id = content_id(prefix, ex.text)
    return examples


def content_id(prefix: str, text: str) -> str:
    """A generated example's id, from its text alone: ``g-`` plus 8 hex digits of sha1(text).

    The split follows the id (:func:`decomplex_bt.corpus.split_of`), so an
    example keeps its split whatever else the generator makes before or after
    it, and a text that changes gets a new id (and split) instead of taking
    over another text's: a model trained on one build is never tested on its
    own training texts in a later build.
    """
    return f"{prefix}-{hashlib.sha1(text.encode('utf-8')).hexdigest()[:8]}"


def generate(nlp: Language, n_single: int = 250, n_complex: int = 450, n_context: int = 15, seed: int = SEED) -> list[Example]:
    """The generated corpus: deterministic for a seed; every example passes the validator."""
    c = Composer(random.Random(seed))
    wanted = [(single, n_single, lambda k: k == 1), (complex_, n_complex, lambda k: 2 <= k <= 7), (no_task, n_context, lambda k: k == 0)]
    return _compose(c, nlp, wanted, "g")


HARD_SEED = 20261222
"""The hard kinds' own seed: adding them leaves the other generated examples as they were."""


def acts_on_what_was_not_found(example: Example) -> bool:
    """Whether a task of a negative branch handles the thing that a failed search or fetch did not reach.

    ("..., or leave it on the couch if not", "try to leave a cup in the cupboard;
    if not, drop it on the counter": the planner cannot know where the thing is.)
    """
    missing = {
        a.value
        for t in example.tasks
        if t.type in ("searching", "bringing", "taking", "placing") and t.dependency == "conditional"
        for a in t.arguments
        if a.role == "theme"
    }
    return any(
        a.value in missing
        for t in example.tasks
        if t.dependency == "dependent_negative" and t.type in ("bringing", "taking", "placing")
        for a in t.arguments
        if a.role == "theme"
    )


def generate_hard(nlp: Language, n: int = 1100, seed: int = HARD_SEED) -> list[Example]:
    """Examples of the hard kinds (:mod:`decomplex_bt.corpus.hard`, ``gh-*`` ids): deterministic for a seed.

    Examples that handle in a negative branch what was not found are dropped
    afterwards (ids come from the text, so the others keep theirs).
    """
    examples = _compose(Composer(random.Random(seed)), nlp, [(hard_case, n, lambda k: 1 <= k <= 7)], "gh")
    return [e for e in examples if not acts_on_what_was_not_found(e)]


def main(argv: list[str] | None = None) -> int:
    """Print sample generated instructions (for reading, not for the build)."""
    args = list(sys.argv[1:] if argv is None else argv)
    if args and not args[0].isdigit():
        print("usage: python -m decomplex_bt.corpus.generator [N]", file=sys.stderr)
        return 2
    n = int(args[0]) if args else 20
    try:
        examples = generate(load_language(), n_single=n // 3, n_complex=n - n // 3, n_context=1)[:n]
    except DecomplexError as exc:
        print(exc, file=sys.stderr)
        return 1
    for ex in examples:
        print(ex.text)
        for t in ex.tasks:
            args_ = ", ".join(f"{a.role}={a.text}" + (f"->{a.resolved}" if a.resolved else "") for a in t.arguments)
            print(f"    {t.id} {t.type} {t.lexical_unit.text!r} {t.dependency} [{args_}]")
    return 0


if __name__ == "__main__":
    sys.exit(main())
