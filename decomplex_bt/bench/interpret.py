"""Benchmark of the language pipeline: interpret vs the bare spaCy parse it is built on.

The floor is the parse with the same pipeline the Interpreter uses (no
``ner``); the ratio says what the CRFs, co-reference and the graph add. Texts:
the corpus' dev split (a few built-in instructions if the corpus is missing).
The four are timed in turn, repeat after repeat, so that other load on the
machine shifts a floor and its measurement alike.
"""

from __future__ import annotations

from decomplex_bt.bench import BenchRow
from decomplex_bt.bench.planning import interleaved_medians
from decomplex_bt.contract.errors import CorpusError

_FALLBACK_TEXTS = [
    "Bring me a pen if you can find it on the table; if you cannot, search the drawer.",
    "Go to the kitchen and check whether the oven is on. If it is, turn it off.",
    "Take the red mug from the shelf and put it in the sink, then close the cupboard.",
    "I think the iron might still be on.",
]


def _texts(quick: bool) -> list[str]:
    from decomplex_bt.corpus import load_examples

    try:
        texts = [ex.text for ex in load_examples("dev") if ex.text.strip()]
    except CorpusError:
        texts = []
    texts = texts or _FALLBACK_TEXTS
    return texts[:20] if quick else texts


def measure(quick: bool = False) -> list[BenchRow]:
    """Median ms per instruction: parse and interpret, one by one and batched."""
    from decomplex_bt.nlu.interpreter import Interpreter

    interpreter = Interpreter.load()
    nlp = interpreter.nlp
    texts = _texts(quick)
    n = len(texts)
    repeats = 3 if quick else 21  # the shared machine's load swings a 9-repeat median by ±0.15 in the ratio
    note = f"{n} dev instructions"

    # each floor and what is measured against it timed in turn, so load on the machine hits them alike
    medians = interleaved_medians(
        [
            lambda: [nlp(t) for t in texts],
            lambda: [interpreter.interpret(t) for t in texts],
            lambda: list(nlp.pipe(texts)),
            lambda: interpreter.interpret_batch(texts),
        ],
        repeats,
        warmup=1,
    )
    parse, single, pipe, batch = (m / n * 1000 for m in medians)
    return [
        BenchRow("interpret", "spaCy parse, one by one", parse, "ms", note=note),
        BenchRow("interpret", "interpret, one by one", single, "ms", "spaCy parse", parse, note),
        BenchRow("interpret", "spaCy nlp.pipe, batched", pipe, "ms", note=note),
        BenchRow("interpret", "interpret_batch", batch, "ms", "nlp.pipe", pipe, note),
        BenchRow("interpret", "interpret throughput, one by one", 1000 / single, "instr/s", note=note),
        BenchRow("interpret", "interpret_batch throughput", 1000 / batch, "instr/s", note=note),
    ]
