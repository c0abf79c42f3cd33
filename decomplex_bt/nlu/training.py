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
import time
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from decomplex_bt.contract.errors import CorpusError, ModelError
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
"""CRFsuite L-BFGS parameters used for every model (c1/c2 chosen on the dev split)."""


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
) -> dict[str, Any]:
    """Train all models on ``examples`` into ``output_dir``; returns the manifest it wrote."""
    if not examples:
        raise CorpusError("no training examples; build the corpus first (python -m decomplex_bt.corpus.build)")
    out = Path(output_dir) if output_dir is not None else DEFAULT_MODELS_DIR
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise ModelError(f"cannot create the model directory {out}: {exc}") from exc
    params = {**CRF_PARAMS, **(params or {})}
    t0 = time.perf_counter()
    data = training_data(examples, spacy_model)
    models: dict[str, Any] = {}
    for name in model_files():
        xs, ys = data.sequences.get(name, ([], []))
        t = time.perf_counter()
        train_crf(xs, ys, out / name, params)
        models[name] = {
            "sequences": len(xs),
            "bytes": (out / name).stat().st_size,
            "seconds": round(time.perf_counter() - t, 2),
        }
    manifest = {
        "corpus_hash": corpus_hash(examples),
        "examples": len(examples),
        "spacy_model": spacy_model or "default",
        "params": params,
        "models": models,
        "total_bytes": sum(m["bytes"] for m in models.values()),
        "seconds": round(time.perf_counter() - t0, 2),
    }
    (out / MANIFEST_FILE).write_text(json.dumps(manifest, indent=2) + "\n", encoding="utf-8")
    return manifest
