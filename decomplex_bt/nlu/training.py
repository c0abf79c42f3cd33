"""Training every model of the language pipeline from annotated examples.

One spaCy parse per example feeds all six CRFs: the task CRF, the argument
CRFs of the three association variants (none / naive / max_joint) and the
dependency CRFs (full and -TF). Training is deterministic (L-BFGS from zero,
fixed parameters); the models and a ``manifest.json`` (corpus hash, sizes,
parameters, seconds) are written into one directory.
"""

from __future__ import annotations

import hashlib
import json
import random
import re
import time
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from decomplex_bt.contract.errors import CorpusError, ModelError
from decomplex_bt.contract.interpretation import Argument, ControlFlowGraph, Span, Task
from decomplex_bt.nlu.annotation import AnnotatedInstruction
from decomplex_bt.nlu.argument_features import association_items, base_items
from decomplex_bt.nlu.argument_tagger import (
    argument_token_spans,
    bio_labels,
    naive_splits,
    regions_from_splits,
)
from decomplex_bt.nlu.crf import train_crf
from decomplex_bt.nlu.dependency_features import dependency_items
from decomplex_bt.nlu.features import doc_features
from decomplex_bt.nlu.language import load_language
from decomplex_bt.nlu.model_files import (
    DEFAULT_MODELS_DIR,
    MANIFEST_FILE,
    TASK_MODEL_FILE,
    argument_model_file,
    dependency_model_file,
    model_files,
)
from decomplex_bt.nlu.tagging import TaggingInput, tasks_on_tokens
from decomplex_bt.nlu.task_features import task_items, without_word_identity
from decomplex_bt.nlu.task_tagger import task_labels
from decomplex_bt.nlu.variants import DEPENDENCY_MODELS

CRF_PARAMS: dict[str, Any] = {
    "c1": 0.05,
    "c2": 0.05,
    "max_iterations": 150,
    "feature.minfreq": 2,
    "feature.possible_transitions": True,
}
"""CRFsuite L-BFGS parameters used for every model (c1/c2 chosen on the dev split), but for :data:`MODEL_PARAMS`."""

DEPENDENCY_PARAMS: dict[str, Any] = {"c1": 0.3, "c2": 0.01, "max_iterations": 300}
"""What the dependency CRFs (full and -TF) train with instead: sparser weights (more L1, less L2), to convergence.

Chosen by 3-fold cross-validation on the training data (the full dependency
CRF alone on gold tasks, mean dependency F1 of the folds): c1/c2 0.05/0.05
(:data:`CRF_PARAMS`) 0.9540, 0.2/0.01 0.9560, 0.3/0.01 0.9566, 0.5/0.01
0.9568, 0.3/0.001 0.9571; 0.3/0.01 with 300 iterations 0.9584.
"""

MODEL_PARAMS: dict[str, dict[str, Any]] = {dependency_model_file(v): DEPENDENCY_PARAMS for v in DEPENDENCY_MODELS}
"""Per model file, what it trains with instead of :data:`CRF_PARAMS`."""


AUGMENT_SEED = 20261222
"""The seed of the training-data augmentation (the same corpus gives the same copies)."""

AUGMENT_SHARE = 0.5
"""The share of training examples that get one augmented copy by default (:func:`augment`).

Chosen by 3-fold cross-validation on the train split alone
(``python -m decomplex_bt.nlu.cross_validation``, 2376 examples; mean of task
F1, argument span F1, dependency F1 and graph exact match): no copies 0.9282,
a quarter 0.9297, half 0.9318, all 0.9301. Checked afterwards (never tuned
on it) on the stranger blind set against the models shipped before: half
does not lose there, all would have lost task F1 (0.898 -> 0.893).
"""

SYNONYMS: dict[str, tuple[tuple[str, tuple[str, ...]], ...]] = {
    # verb class -> (verb, particle after it) pairs that take the same arguments in the same places
    "go": (("go", ()), ("head", ()), ("head", ("over",)), ("walk", ()), ("move", ()), ("step", ()), ("hurry", ()),
           ("pop", ("over",)), ("wander", ()), ("proceed", ()), ("make", ("your", "way"))),
    "bring": (("bring", ()), ("fetch", ()), ("get", ()), ("carry", ()), ("haul", ()), ("lug", ()), ("retrieve", ())),
    "give": (("give", ()), ("hand", ()), ("pass", ())),
    "take": (("take", ()), ("grab", ()), ("pick", ("up",)), ("collect", ()), ("snatch", ()), ("lift", ()), ("grasp", ())),
    "put": (("put", ()), ("place", ()), ("set", ("down",)), ("set", ()), ("lay", ()), ("stow", ()), ("drop", ("off",)),
            ("leave", ()), ("rest", ())),
    "find": (("find", ()), ("locate", ()), ("spot", ()), ("track", ("down",))),
    "look": (("look", ()), ("search", ()), ("hunt", ())),
    "switch": (("switch", ()), ("turn", ()), ("flip", ()), ("power", ())),
    "close": (("close", ()), ("shut", ())),
}
"""Task verbs that may stand for each other in a training copy, with the particle a phrasal one needs."""

_VERB_CLASS: dict[tuple[str, str], str] = {
    (verb, task_type): cls
    for task_type, classes in {
        "motion": ("go",), "bringing": ("bring", "give"), "taking": ("take",), "placing": ("put",),
        "searching": ("find", "look"), "switching": ("switch",), "closing": ("close",),
    }.items()
    for cls in classes
    for verb, particle in SYNONYMS[cls]
    if not particle
}
"""(lexical unit, task type) -> its synonym class (only verbs without a particle are replaced)."""

_PARTICLES = frozenset({"up", "down", "off", "over", "out", "away", "back", "in", "on"})
VOCATIVES: tuple[tuple[str, ...], ...] = (
    ("robot",), ("hey", "robot"), ("um",), ("uh",), ("so",), ("okay", "so"), ("hey", "buddy"), ("so", "i", "was", "thinking"),
    ("robot", "please"), ("hey",), ("um", "robot"), ("right", "so"), ("listen",), ("erm",),
)
"""Openings of spoken requests (vocatives and fillers) a training copy may start with."""
FILLERS: tuple[str, ...] = ("um", "uh", "like", "erm", "you know")
_TOKEN = re.compile(r"\w+(?:'\w+)?|n't|'\w+|[^\w\s]")
_DETERMINERS = frozenset({"the", "a", "an"})
_PUNCTUATION = frozenset({",", ".", ";", "!", "?", ":"})


@dataclass
class AugmentedInstruction:
    """A training copy of an annotated instruction, reworded (same tasks, labels and graph)."""

    id: str
    text: str
    tasks: list[Task]
    graph: ControlFlowGraph

    def to_dict(self) -> dict[str, Any]:
        """The copy as JSON (the shape of an Example's)."""
        return {"id": self.id, "instruction": self.text, "tasks": [t.to_dict() for t in self.tasks], "graph": self.graph.to_list()}


@dataclass
class _Token:
    text: str
    space: bool  # a space before it
    keep: bool = True


def _reword(ex: AnnotatedInstruction, rng: random.Random) -> AugmentedInstruction | None:
    """One reworded copy of ``ex``: synonyms and phrasal verbs for task verbs, telegraphic or spoken style.

    Works on word tokens and carries every span along; None if a span does not
    fall on token boundaries or the copy would lose an argument.
    """
    text = ex.text
    tokens: list[_Token] = []
    starts: dict[int, int] = {}
    ends: dict[int, int] = {}
    for m in _TOKEN.finditer(text):
        starts[m.start()] = len(tokens)
        ends[m.end()] = len(tokens)
        tokens.append(_Token(m.group(), m.start() > 0 and text[m.start() - 1].isspace()))
    spans: list[tuple[int, int]] = []  # token index ranges [lo, hi] of every lexical unit and argument
    for t in ex.tasks:
        bounds: list[Span | Argument] = [t.lexical_unit, *t.arguments]
        for s in bounds:
            if s.start not in starts or s.end not in ends:
                return None
            spans.append((starts[s.start], ends[s.end]))
    lus = {starts[t.lexical_unit.start] for t in ex.tasks}
    inside = {i for lo, hi in spans for i in range(lo, hi + 1)}
    inserts: dict[int, list[str]] = {}  # words put after token i
    changed = False
    for t in ex.tasks:
        i = starts[t.lexical_unit.start]
        word = tokens[i].text
        cls = _VERB_CLASS.get((word.lower(), t.type))
        following = tokens[i + 1].text.lower() if i + 1 < len(tokens) else ""
        if cls is None or following in _PARTICLES or not rng.random() < 0.7:
            continue
        verb, particle = rng.choice(SYNONYMS[cls])
        if cls == "look" and following != "for":
            continue
        tokens[i].text = verb.capitalize() if word[:1].isupper() else verb
        if particle and i + 1 < len(tokens) and tokens[i + 1].text.lower() not in ("me", "him", "her", "us", "them", "it"):
            inserts[i] = list(particle)
        changed = True
    style = rng.choice(("telegraphic", "spoken", "spoken", "plain" if changed else "spoken"))
    sequential = all(t.dependency == "sequential" for t in ex.tasks)
    if style == "telegraphic":
        for k, tok in enumerate(tokens):
            if tok.text.lower() in _DETERMINERS and k not in lus and rng.random() < 0.7:
                tok.keep = False
            if tok.text in _PUNCTUATION and rng.random() < 0.5:
                tok.keep = False
    elif style == "spoken":
        for k, tok in enumerate(tokens):
            tok.text = tok.text.lower()
            if tok.text in _PUNCTUATION:
                tok.keep = False
            elif sequential and k not in inside and tok.text in ("and", "then") and rng.random() < 0.5:
                tok.keep = False  # commands run together without a connective
        free = [k for k in range(1, len(tokens)) if k not in inside and tokens[k].keep]
        if free and rng.random() < 0.4:
            k = rng.choice(free)
            inserts.setdefault(k - 1, []).extend(rng.choice(FILLERS).split() if rng.random() < 0.6 else [tokens[k].text])
    # every span keeps at least one word
    for lo, hi in spans:
        if not any(tokens[i].keep for i in range(lo, hi + 1)):
            return None
    opening = list(rng.choice(VOCATIVES)) if style == "spoken" and rng.random() < 0.6 else []
    out = " ".join(opening)
    begin: dict[int, int] = {}
    finish: dict[int, int] = {}
    for k, tok in enumerate(tokens):
        if tok.keep:
            if out and (tok.space or not begin):
                out += " "
            begin[k] = len(out)
            out += tok.text
            finish[k] = len(out)
        for word in inserts.get(k, ()):
            out += " " + word
    if out == text:
        return None

    def moved(s: Span | Argument) -> tuple[int, int] | None:
        lo, hi = starts[s.start], ends[s.end]
        kept = [i for i in range(lo, hi + 1) if tokens[i].keep]
        return (begin[kept[0]], finish[kept[-1]]) if kept else None

    tasks = []
    for t in ex.tasks:
        lo, hi = moved(t.lexical_unit) or (0, 0)
        arguments = []
        for a in t.arguments:
            a_lo, a_hi = moved(a) or (0, 0)
            resolved = a.resolved.lower() if a.resolved and style == "spoken" else a.resolved
            arguments.append(replace(a, text=out[a_lo:a_hi], start=a_lo, end=a_hi, resolved=resolved))
        tasks.append(replace(t, lexical_unit=Span(out[lo:hi], lo, hi), arguments=arguments))
    return AugmentedInstruction(ex.id + "~aug", out, tasks, ex.graph)


VERBLESS_SHARE = 0.5
"""The share of one-task switching, bringing and placing examples that also train as a verbless command ("lamp off")."""
_VERBLESS_ROLES = ("theme", "state", "location")
_VERBLESS_PLACES: dict[str, tuple[tuple[str, ...], tuple[str, ...]]] = {
    "bringing": (("goal", "beneficiary"), ("to",)),
    "placing": (("goal",), ("in", "into", "on", "onto", "inside", "under")),
}
"""Per task type, the where-to roles whose preposition is a verbless command's lexical unit, and those prepositions."""
_TRAILERS: tuple[str, ...] = ("", "", "please", "pls", "now")


def _verbless_parts(task: Task) -> tuple[list[tuple[str, str]], str] | None:
    """The arguments a verbless command keeps, in order, and the role whose first word is its lexical unit.

    A switching task with a theme and an on/off state: "lamp off in the hall"
    (the state word). A bringing or placing task with a theme and one where-to
    phrase: "remote to the sofa", "plates in the sink" (its preposition,
    docs/annotation.md).
    """
    by_role = {a.role: a for a in task.arguments}
    if "theme" not in by_role:
        return None
    if task.type == "switching":
        state = by_role.get("state")
        if state is None or state.text.lower() not in ("on", "off") or set(by_role) - set(_VERBLESS_ROLES):
            return None
        roles = ["theme", "state"] + (["location"] if "location" in by_role else [])
        return [(by_role[r].text, r) for r in roles], "state"
    if task.type not in _VERBLESS_PLACES:
        return None
    places, prepositions = _VERBLESS_PLACES[task.type]
    place = [r for r in by_role if r != "theme"]
    if len(place) != 1 or place[0] not in places or by_role[place[0]].text.split()[0].lower() not in prepositions:
        return None
    return [(by_role["theme"].text, "theme"), (by_role[place[0]].text, place[0])], place[0]


def _verbless(ex: AnnotatedInstruction, rng: random.Random) -> AugmentedInstruction | None:
    """"switch the lamp off in the hall" as a verbless command: "lamp off in the hall"; "take the cup to Anna": "cup to Anna".

    Only for one task of :func:`_verbless_parts`: the state word (which stays
    the state argument) or the where-to preposition (which stays inside its
    argument) becomes the lexical unit.
    """
    if len(ex.tasks) != 1 or (found := _verbless_parts(ex.tasks[0])) is None:
        return None
    task = ex.tasks[0]
    by_role = {a.role: a for a in task.arguments}
    kept, unit_role = found
    theme_words = kept[0][0].split()
    if theme_words[0].lower() in _DETERMINERS and len(theme_words) > 1 and rng.random() < 0.8:
        theme_words = theme_words[1:]
    if theme_words[0].lower() in ("it", "them", "that", "this"):
        return None
    parts: list[tuple[str, str | None]] = [(" ".join(theme_words), "theme")]
    parts += [(words.lower() if role == "state" else words, role) for words, role in kept[1:]]
    trailer = rng.choice(_TRAILERS)
    if trailer:
        parts.append((trailer, None))
    lower = rng.random() < 0.5
    out = ""
    arguments = []
    lexical_unit = Span("", 0, 0)
    for words, role in parts:
        if lower:
            words = words.lower()
        start = len(out) + (1 if out else 0)
        out += (" " if out else "") + words
        if role == unit_role:
            lexical_unit = Span(words.split()[0], start, start + len(words.split()[0]))
        if role is not None:
            arguments.append(replace(by_role[role], text=words, start=start, end=len(out), resolved=None))
    if not lower:
        out = out[:1].upper() + out[1:]
        arguments = [replace(a, text=out[a.start : a.end]) for a in arguments]
        lexical_unit = Span(out[lexical_unit.start : lexical_unit.end], lexical_unit.start, lexical_unit.end)
    moved = replace(task, lexical_unit=lexical_unit, arguments=arguments, sentence=0)
    return AugmentedInstruction(ex.id + "~verbless", out, [moved], ex.graph)


def augment(
    examples: Sequence[AnnotatedInstruction], seed: int = AUGMENT_SEED, share: float = 0.5
) -> list[AugmentedInstruction]:
    """Reworded training copies of a ``share`` of ``examples`` (only ever of the training data).

    The CRFs lean on word identity; copies with the lexicon's synonyms and
    phrasal verbs in place of the task verbs, without determiners and
    punctuation, in lower case, with vocatives, fillers and repeated words and
    with commands run together teach every stage the verb classes and sloppy
    speech. A :data:`VERBLESS_SHARE` of the one-task switching, bringing and
    placing examples also train as a verbless command (:func:`_verbless`). Deterministic: each
    example's copies depend on the seed and its id only.
    """
    out = []
    for ex in examples:
        rng = random.Random(f"{seed}:{ex.id}")
        if rng.random() < share and ex.tasks:
            copy = _reword(ex, rng)
            if copy is not None:
                out.append(copy)
        rng = random.Random(f"{seed}:{ex.id}:verbless")
        if share > 0 and rng.random() < VERBLESS_SHARE and (terse := _verbless(ex, rng)) is not None:
            out.append(terse)
    return out


@dataclass
class TrainingData:
    """Item and label sequences for each model file."""

    sequences: dict[str, tuple[list[list[list[str]]], list[list[str]]]] = field(default_factory=dict)

    def add(self, name: str, items: list[list[str]], labels: list[str]) -> None:
        xs, ys = self.sequences.setdefault(name, ([], []))
        xs.append(items)
        ys.append(labels)


def corpus_hash(examples: Iterable[AnnotatedInstruction]) -> str:
    """A short hash of the examples' annotations (which corpus a model was trained on)."""
    h = hashlib.sha1()
    for ex in sorted(examples, key=lambda e: e.id):
        h.update(json.dumps(ex.to_dict(), sort_keys=True).encode("utf-8"))
    return h.hexdigest()[:16]


def training_data(examples: Sequence[AnnotatedInstruction], spacy_model: str | None = None) -> TrainingData:
    """Parse every example once and turn its gold annotation into each CRF's sequences."""
    nlp = load_language(spacy_model)
    data = TrainingData()
    for ex, doc in zip(examples, nlp.pipe(ex.text for ex in examples)):
        if len(doc) == 0:
            continue
        df = doc_features(doc)
        gold_types = task_labels(doc, ex.tasks)
        token_items = task_items(df)
        data.add(TASK_MODEL_FILE, token_items, gold_types)
        data.add(TASK_MODEL_FILE, without_word_identity(df, token_items), gold_types)
        tasks = tasks_on_tokens(df, ex.tasks)
        if not tasks:
            continue
        _, lus, types = TaggingInput.of(df, tasks)
        if len(set(lus)) != len(lus):
            raise CorpusError(f"{ex.id}: two tasks share the lexical-unit token of {doc[lus[0]].text!r}")
        spans = [argument_token_spans(doc, t) for t in tasks]
        n = len(doc)
        natural = naive_splits(df, lus)
        regions = {
            "naive": regions_from_splits(lus, natural, n),
            # the seed labels each task over the whole text, with its g feature
            "max_joint": [(0, n)] * len(lus),
        }
        base = base_items(df)
        for k, (lu, tt) in enumerate(zip(lus, types)):
            data.add(argument_model_file("none"), base, bio_labels(n, spans[k]))
            items = association_items(df, lu, tt, lus)
            for variant, bounds in regions.items():
                lo, hi = bounds[k]
                data.add(argument_model_file(variant), items[lo:hi], bio_labels(n, spans[k], lo, hi))
        deps = [t.dependency for t in tasks]
        for variant in DEPENDENCY_MODELS:
            data.add(dependency_model_file(variant), dependency_items(df, lus, types, with_type=variant == "full"), deps)
    return data


def train_models(
    examples: Sequence[AnnotatedInstruction],
    output_dir: str | Path | None = None,
    spacy_model: str | None = None,
    params: dict[str, Any] | None = None,
    augment_share: float = AUGMENT_SHARE,
    only: Sequence[str] | None = None,
) -> dict[str, Any]:
    """Train all models on ``examples`` into ``output_dir``; returns the manifest it wrote.

    ``augment_share`` of the examples also train in one reworded copy each
    (:func:`augment`; 0 trains on the examples alone). ``only``: train just
    these model files (cross-validation of the stages a feature touches).
    """
    if not examples:
        raise CorpusError("no training examples; build the corpus first (python -m decomplex_bt.corpus.build)")
    out = Path(output_dir) if output_dir is not None else DEFAULT_MODELS_DIR
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise ModelError(f"cannot create the model directory {out}: {exc}") from exc
    params = {**CRF_PARAMS, **(params or {})}
    t0 = time.perf_counter()
    copies = augment(examples, share=augment_share) if augment_share > 0 else []
    data = training_data([*examples, *copies], spacy_model)
    models: dict[str, Any] = {}
    for name in model_files():
        if only is not None and name not in only:
            continue
        xs, ys = data.sequences.get(name, ([], []))
        t = time.perf_counter()
        own = {**params, **MODEL_PARAMS.get(name, {})}
        train_crf(xs, ys, out / name, own)
        models[name] = {
            **({"params": own} if own != params else {}),
            "sequences": len(xs),
            "bytes": (out / name).stat().st_size,
            "seconds": round(time.perf_counter() - t, 2),
        }
    manifest = {
        "corpus_hash": corpus_hash(examples),
        "examples": len(examples),
        "augmented_copies": len(copies),
        "spacy_model": spacy_model or "default",
        "params": params,
        "models": models,
        "total_bytes": sum(m["bytes"] for m in models.values()),
        "seconds": round(time.perf_counter() - t0, 2),
    }
    (out / MANIFEST_FILE).write_text(json.dumps(manifest, indent=2) + "\n", encoding="utf-8")
    return manifest
