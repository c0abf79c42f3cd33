"""The project's annotated corpus of instructions, and its loaders.

Sources are written by hand in ``hand/*.yaml`` (a compact markup, see
:mod:`decomplex_bt.corpus.markup`) or produced by
:mod:`decomplex_bt.corpus.generator`; ``python -m decomplex_bt.corpus.build``
compiles both into ``data/corpus.jsonl``, one :class:`Example` per line, with
character offsets, sentence indices, co-reference and the gold control flow
graph. The split of an example is fixed by its id (:func:`split_of`).
"""

from __future__ import annotations

import hashlib
import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from decomplex_bt.contract.errors import CorpusError
from decomplex_bt.contract.interpretation import ControlFlowGraph, Interpretation, Task

DATA_DIR = Path(__file__).parent / "data"
HAND_DIR = Path(__file__).parent / "hand"
BLIND_DIR = Path(__file__).parent / "blind"
"""Blind sets: instructions by people who never saw the project, measured before any training on them."""
CORPUS_FILE = DATA_DIR / "corpus.jsonl"
SPLITS: tuple[str, ...] = ("train", "dev", "test")


def split_of(example_id: str) -> str:
    """The fixed split of an example: sha1(id) mod 10 → 0-6 train, 7 dev, 8-9 test."""
    bucket = int(hashlib.sha1(example_id.encode("utf-8")).hexdigest(), 16) % 10
    return "train" if bucket < 7 else ("dev" if bucket == 7 else "test")


@dataclass
class Example:
    """One annotated instruction: the gold Interpretation plus where it came from."""

    id: str
    text: str
    tasks: list[Task] = field(default_factory=list)
    graph: ControlFlowGraph = field(default_factory=ControlFlowGraph)
    source: str = "hand"  # "hand", "generated" or "hrc"
    note: str = ""

    @property
    def split(self) -> str:
        return split_of(self.id)

    def interpretation(self) -> Interpretation:
        """The gold annotation as an Interpretation (what a perfect interpreter returns)."""
        return Interpretation(instruction=self.text, tasks=self.tasks, graph=self.graph)

    def to_dict(self) -> dict[str, Any]:
        d = {"id": self.id, "source": self.source, "split": self.split}
        d.update(self.interpretation().to_dict())
        if self.note:
            d["note"] = self.note
        return d

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> Example:
        interp = Interpretation.from_dict(d)
        return cls(
            id=d["id"],
            text=interp.instruction,
            tasks=interp.tasks,
            graph=interp.graph,
            source=d.get("source", "hand"),
            note=d.get("note", ""),
        )


def load_examples(split: str | None = None, path: str | Path | None = None) -> list[Example]:
    """The compiled corpus (or a JSONL file of examples), optionally one split only."""
    if split is not None and split not in SPLITS:
        raise CorpusError(f"unknown split {split!r}; choose one of {', '.join(SPLITS)}")
    path = Path(path) if path is not None else CORPUS_FILE
    if not path.is_file():
        raise CorpusError(f"corpus file {path} not found; run `python -m decomplex_bt.corpus.build`")
    examples = []
    with path.open(encoding="utf-8") as fh:
        for lineno, line in enumerate(fh, 1):
            if not line.strip():
                continue
            try:
                examples.append(Example.from_dict(json.loads(line)))
            except (KeyError, ValueError, TypeError) as exc:
                raise CorpusError(f"{path}:{lineno}: malformed example ({exc})") from exc
    if split is not None:
        examples = [e for e in examples if e.split == split]
    return examples


def blind_sets() -> list[str]:
    """The names of the blind sets shipped with the corpus (``stranger``, ...)."""
    return sorted(p.stem for p in BLIND_DIR.glob("*.jsonl"))


def load_blind_set(name: str) -> list[Example]:
    """Every example of one blind set (all of it: a blind set has no splits of its own)."""
    if name not in blind_sets():
        raise CorpusError(f"no blind set named {name!r}; the blind sets are: {', '.join(blind_sets()) or 'none'}")
    return load_examples(path=BLIND_DIR / f"{name}.jsonl")


def load_blind_part(name: str, split: str | None) -> list[Example]:
    """The examples of one blind set in ``split`` (by the id, as :func:`split_of`; None: all of it).

    A blind set is measured whole before any training on it; afterwards only
    its train-split part is trained on and its dev and test parts stay never
    trained on (``"heldout"``: both of them).
    """
    examples = load_blind_set(name)
    if split is None:
        return examples
    if split not in (*SPLITS, "heldout"):
        raise CorpusError(f"unknown split {split!r}; choose one of {', '.join(SPLITS)} or heldout")
    wanted = ("dev", "test") if split == "heldout" else (split,)
    return [e for e in examples if e.split in wanted]


def load_training_examples() -> list[Example]:
    """What the shipped models train on: the corpus' train split and every blind set's train-split part.

    An example of a blind set that the corpus already holds (same id) is taken once.
    """
    examples = load_examples("train")
    seen = {e.id for e in examples}
    for name in blind_sets():
        examples += [e for e in load_blind_part(name, "train") if e.id not in seen]
    return examples
