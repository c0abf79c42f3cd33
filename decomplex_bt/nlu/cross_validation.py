"""Choosing a training configuration by k-fold cross-validation on the training data alone.

``python -m decomplex_bt.nlu.cross_validation`` splits the corpus' train split
(with the blind sets' train-split parts, as the shipped models are trained)
into folds fixed by each example's id (sha1(id) mod k, so a rebuild that keeps
an example keeps its fold), trains every configuration on k-1 folds, scores it
on the held-out one with :func:`decomplex_bt.nlu.evaluation.evaluate` and
prints the mean of each figure per configuration. The dev and test splits and
the blind sets' dev and test parts are never read: they stay honest for the final check.

The choice is the configuration with the best mean :data:`CRITERION` (the mean
of task F1, argument span F1, dependency F1 and graph exact match: a training
choice should not buy one stage at another's cost). Training is deterministic,
so the same corpus gives the same figures. One process, one configuration and
fold at a time, progress printed as it goes (the machine may be shared).

``--stages tasks,dependencies`` is the quick comparison for a feature change
of those two stages: only the task CRF and the full dependency CRF are
trained, and scored on task F1 (end to end) and dependency F1 (gold tasks);
run it once on each version of the code.
"""

from __future__ import annotations

import argparse
import hashlib
import sys
import tempfile
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from decomplex_bt.contract.interpretation import DEPENDENCY_LABELS
from decomplex_bt.nlu.annotation import AnnotatedInstruction
from decomplex_bt.nlu.dependency_tagger import DependencyTagger
from decomplex_bt.nlu.evaluation import PRF, evaluate, micro, score_sets, weighted_f1
from decomplex_bt.nlu.features import doc_features
from decomplex_bt.nlu.language import load_language
from decomplex_bt.nlu.model_files import TASK_MODEL_FILE, dependency_model_file
from decomplex_bt.nlu.tagging import TaggingInput, tasks_on_tokens
from decomplex_bt.nlu.task_tagger import TaskTagger, mention_tasks
from decomplex_bt.nlu.training import train_models


@dataclass(frozen=True)
class Configuration:
    """One way to train: its name and the share of examples that also train in a reworded copy."""

    name: str
    augment_share: float = 0.0


CONFIGURATIONS: tuple[Configuration, ...] = (
    Configuration("off", 0.0),
    Configuration("copies 0.25", 0.25),
    Configuration("copies 0.5", 0.5),
    Configuration("copies 1.0", 1.0),
)
"""What is compared by default: no training copies, and copies of a quarter, half or all of the examples."""

FIGURES: tuple[tuple[str, Callable[[dict[str, Any]], float]], ...] = (
    ("task_f1", lambda r: r["tasks"]["micro"]["f1"]),
    ("argument_span_f1", lambda r: r["arguments"]["max_joint"]["span"]["f1"]),
    ("dependency_f1", lambda r: r["dependencies"]["full"]["weighted_f1"]),
    ("graph_exact", lambda r: r["graph"]["full"]["merge"]["exact_match"]),
    ("oer", lambda r: r["graph"]["full"]["merge"]["oer"]),
)
"""The figures read from each fold's evaluation (the shipped pipeline: max-joint arguments, full dependencies, merging)."""

CRITERION = ("task_f1", "argument_span_f1", "dependency_f1", "graph_exact")
"""The figures whose mean decides."""


def fold_of(example_id: str, folds: int) -> int:
    """The fold of an example: sha1(id) mod ``folds`` (salted, so it does not follow the split's own hash)."""
    return int(hashlib.sha1(f"fold:{example_id}".encode()).hexdigest(), 16) % folds


QUICK_CRITERION = ("task_f1", "dependency_f1")
"""The figures of the quick comparison (``--stages tasks,dependencies``)."""


def stage_figures(held_out: Sequence[AnnotatedInstruction], models_dir: str) -> dict[str, float]:
    """Task F1 (end to end) and dependency F1 (gold tasks) of the task and full dependency CRFs in ``models_dir``."""
    root = Path(models_dir)
    tasks, dependencies = TaskTagger.load(root), DependencyTagger.load(root, "full")
    task_counts: dict[str, PRF] = {}
    dependency_counts: dict[str, PRF] = {}
    nlp = load_language(None)
    for ex, doc in zip(held_out, nlp.pipe(ex.text for ex in held_out)):
        if not len(doc):
            continue
        df = doc_features(doc)
        gold = tasks_on_tokens(df, ex.tasks)
        found = mention_tasks(df, tasks.tag(df))
        score_sets(task_counts, {(t.lexical_unit.start, t.type) for t in gold}, {(t.lexical_unit.start, t.type) for t in found})
        if gold:
            labels = [label for label, _ in dependencies.label_batch([TaggingInput.of(df, gold)])[0]]
            score_sets(dependency_counts, set(enumerate(t.dependency for t in gold)), set(enumerate(labels)))
    table = {label: dependency_counts.get(label, PRF()).to_dict() for label in DEPENDENCY_LABELS}
    out = {"task_f1": micro(task_counts)["f1"], "dependency_f1": weighted_f1(table)}
    out["score"] = sum(out[name] for name in QUICK_CRITERION) / len(QUICK_CRITERION)
    return out


def figures(results: dict[str, Any]) -> dict[str, float]:
    """The :data:`FIGURES` of one evaluation, and the :data:`CRITERION` mean as ``score``."""
    out = {name: float(read(results)) for name, read in FIGURES}
    out["score"] = sum(out[name] for name in CRITERION) / len(CRITERION)
    return out


def cross_validate(
    examples: Sequence[AnnotatedInstruction],
    configurations: Sequence[Configuration] = CONFIGURATIONS,
    folds: int = 3,
    progress: Callable[[str], None] = print,
    quick: bool = False,
) -> dict[str, dict[str, float]]:
    """Each configuration's mean figures over ``folds`` folds of ``examples`` (only ever training data).

    ``quick``: the task and full dependency CRFs alone (:func:`stage_figures`).
    """
    parts = [[e for e in examples if fold_of(e.id, folds) == k] for k in range(folds)]
    means: dict[str, dict[str, float]] = {}
    for config in configurations:
        scores = []
        for k, held_out in enumerate(parts):
            trained_on = [e for j, part in enumerate(parts) if j != k for e in part]
            t0 = time.perf_counter()
            with tempfile.TemporaryDirectory(prefix="decomplex-cv-") as models_dir:
                if quick:
                    manifest = train_models(trained_on, output_dir=models_dir, augment_share=config.augment_share,
                                            only=(TASK_MODEL_FILE, dependency_model_file("full")))
                    scores.append(stage_figures(held_out, models_dir))
                else:
                    manifest = train_models(trained_on, output_dir=models_dir, augment_share=config.augment_share)
                    scores.append(figures(evaluate(held_out, models_dir=models_dir)))
            shown = ", ".join(f"{name} {value:.4f}" for name, value in scores[-1].items())
            progress(
                f"{config.name}: fold {k + 1}/{folds} ({len(trained_on)} examples + "
                f"{manifest['augmented_copies']} copies, {len(held_out)} held out, "
                f"{time.perf_counter() - t0:.0f} s): {shown}"
            )
        means[config.name] = {name: round(sum(s[name] for s in scores) / folds, 4) for name in scores[0]}
        progress(f"{config.name}: mean " + ", ".join(f"{n} {v:.4f}" for n, v in means[config.name].items()))
    return means


def best(means: dict[str, dict[str, float]]) -> str:
    """The configuration with the highest mean score (the first listed on a tie)."""
    return max(means, key=lambda name: means[name]["score"])


def main(argv: list[str] | None = None) -> int:
    """Cross-validate the configurations on the corpus' train split and print the choice."""
    from decomplex_bt.contract.errors import DecomplexError
    from decomplex_bt.corpus import load_training_examples

    parser = argparse.ArgumentParser(prog="python -m decomplex_bt.nlu.cross_validation", description=__doc__.splitlines()[0])
    parser.add_argument("--folds", type=int, default=3, help="number of folds (default: %(default)s)")
    parser.add_argument("--share", type=float, action="append", default=None, metavar="SHARE",
                        help="a training-copy share to compare (repeatable; default: 0, 0.25, 0.5, 1.0)")
    parser.add_argument("--stages", choices=("all", "tasks,dependencies"), default="all",
                        help="train and score every stage (default), or only the task and full dependency CRFs")
    args = parser.parse_args(argv)
    if args.folds < 2:
        parser.error("--folds must be at least 2")
    configs = CONFIGURATIONS
    if args.share:
        configs = tuple(Configuration("off" if s == 0 else f"copies {s:g}", s) for s in args.share)
    try:
        means = cross_validate(load_training_examples(), configs, args.folds, progress=lambda line: print(line, flush=True),
                               quick=args.stages != "all")
    except DecomplexError as exc:
        print(f"cross-validation failed: {exc}", file=sys.stderr)
        return 1
    print(f"chosen: {best(means)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
