"""The seed paper's evaluation tables on one split of the corpus.

- tasks: type P/R/F1 per type and micro (a task counts when its lexical-unit
  token and its type are right), end to end from text;
- arguments, given the gold tasks, for each association variant: exact match
  (all arguments of a task exactly right), token-level, span and head F1 (an
  argument counts when its role and its head word are right: the word a
  listener would name, whatever the span's edges);
- the keyword-and-rule tagger of :mod:`decomplex_bt.nlu.keyword_baseline` on
  the same tasks and arguments: the floor the CRFs must beat;
- dependencies, given the gold tasks: P/R/F1 per label and weighted F1 for the
  rule baseline, the -TF model and the full model;
- control flow graph, end to end from text: exact match and ordering error
  rate for baseline / -TF / full dependencies, with and without merging;
- the same graph figures and the dependency F1 for each phenomenon tag
  (:mod:`decomplex_bt.nlu.phenomena`: negative branches, implicit and
  out-of-order dependents, merges, ...), for the full model and the rule
  baseline: the seed paper reports none of this, and overall figures hide
  where the structure still breaks.

With a :class:`~decomplex_bt.nlu.spelling.SpellingRepair`, each text is
repaired first, as the Interpreter does, and its gold annotation moved into
the corrected text (:meth:`RepairedText.moved_tasks`).

:func:`evaluate` returns plain dicts (for tests, ``--json`` and the README);
:func:`render` prints them as rich tables.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from rich.console import Console
from rich.table import Table

from decomplex_bt.contract.interpretation import (
    DEPENDENCY_LABELS,
    TASK_TYPES,
    Argument,
    ControlFlowGraph,
    Interpretation,
    Task,
)
from decomplex_bt.graph import build_graph, graph_exact_match, ordering_error_rate
from decomplex_bt.nlu.annotation import AnnotatedInstruction
from decomplex_bt.nlu.argument_tagger import ArgumentTagger
from decomplex_bt.nlu.baseline import baseline_dependencies
from decomplex_bt.nlu.coreference import resolve_references
from decomplex_bt.nlu.dependency_rules import repair_dependencies
from decomplex_bt.nlu.dependency_tagger import DependencyTagger
from decomplex_bt.nlu.features import DocFeatures, doc_features, token_span
from decomplex_bt.nlu.keyword_baseline import keyword_arguments, keyword_tasks
from decomplex_bt.nlu.language import load_language
from decomplex_bt.nlu.model_files import DEFAULT_MODELS_DIR
from decomplex_bt.nlu.phenomena import TAGS, phenomena
from decomplex_bt.nlu.spelling import SpellingRepair
from decomplex_bt.nlu.tagging import TaggingInput, tasks_on_tokens, with_tagged
from decomplex_bt.nlu.task_tagger import TaskTagger, mention_tasks
from decomplex_bt.nlu.variants import ASSOCIATIONS, DEPENDENCY_MODELS

DEPENDENCY_SYSTEMS: tuple[str, ...] = ("baseline", "tf", "full")
"""Dependency labellers compared: the rule baseline, -TF and full."""

KEYWORD_BASELINE = "keyword_baseline"
"""The name under which the keyword-and-rule tagger's task and argument figures are reported."""

PHENOMENON_SYSTEMS: tuple[str, ...] = ("full", "baseline")
"""The dependency systems the per-phenomenon table compares."""


@dataclass
class PRF:
    """True positives, predictions and gold counts of one class."""

    tp: int = 0
    pred: int = 0
    gold: int = 0

    def to_dict(self) -> dict[str, float]:
        p = self.tp / self.pred if self.pred else 0.0
        r = self.tp / self.gold if self.gold else 0.0
        f = 2 * p * r / (p + r) if p + r else 0.0
        return {"precision": round(p, 4), "recall": round(r, 4), "f1": round(f, 4), "support": self.gold}


def score_sets(per_class: dict[str, PRF], gold: set[tuple[Any, str]], pred: set[tuple[Any, str]]) -> None:
    """Count (key, class) items of one example into ``per_class``."""
    for _, cls in gold:
        per_class.setdefault(cls, PRF()).gold += 1
    for _, cls in pred:
        per_class.setdefault(cls, PRF()).pred += 1
    for _, cls in gold & pred:
        per_class[cls].tp += 1


def micro(per_class: dict[str, PRF]) -> dict[str, float]:
    """Micro-averaged P/R/F1 over every class of ``per_class``."""
    total = PRF()
    for c in per_class.values():
        total.tp += c.tp
        total.pred += c.pred
        total.gold += c.gold
    return total.to_dict()


def weighted_f1(table: dict[str, dict[str, float]]) -> float:
    """F1 averaged over the classes of ``table`` (as :meth:`PRF.to_dict` gives them), weighted by support."""
    support = sum(v["support"] for v in table.values())
    if not support:
        return 0.0
    return round(sum(v["f1"] * v["support"] for v in table.values()) / support, 4)


@dataclass
class Models:
    """Every tagger the evaluation compares, loaded from one models directory."""

    tasks: TaskTagger
    arguments: dict[str, ArgumentTagger]
    dependencies: dict[str, DependencyTagger]

    @classmethod
    def load(cls, models_dir: str | Path | None = None) -> Models:
        root = Path(models_dir) if models_dir is not None else DEFAULT_MODELS_DIR
        return cls(
            tasks=TaskTagger.load(root),
            arguments={a: ArgumentTagger.load(root, a) for a in ASSOCIATIONS},
            dependencies={v: DependencyTagger.load(root, v) for v in DEPENDENCY_MODELS},
        )


def _arguments(tagger: ArgumentTagger, df: DocFeatures, tasks: Sequence[Task]) -> list[Task]:
    """``tasks`` with the arguments ``tagger`` finds for them."""
    return with_tagged(tasks, arguments=tagger.tag_batch([TaggingInput.of(df, tasks)])[0])


def _dependencies(system: str, models: Models, df: DocFeatures, tasks: Sequence[Task]) -> list[Task]:
    """``tasks`` labelled by one dependency system (the rule baseline's labels count as certain).

    The models' labels go through the dependency rules, as in the Interpreter.
    """
    if not tasks:
        return []
    if system == "baseline":
        return with_tagged(tasks, dependencies=[(label, 1.0) for label in baseline_dependencies(df.doc, list(tasks))])
    found = models.dependencies[system].label_batch([TaggingInput.of(df, tasks)])[0]
    return repair_dependencies(with_tagged(tasks, dependencies=found), df.text)


@dataclass
class _ArgumentCounts:
    """What one association variant got right over the gold tasks."""

    exact: int = 0
    tasks: int = 0
    token: dict[str, PRF] = field(default_factory=dict)
    span: dict[str, PRF] = field(default_factory=dict)
    head: dict[str, PRF] = field(default_factory=dict)

    def count(self, df: DocFeatures, gold: Task, found: Sequence[Argument]) -> None:
        """Score the arguments ``found`` for one gold task."""
        self.tasks += 1
        gold_spans = {((a.start, a.end), a.role) for a in gold.arguments}
        pred_spans = {((a.start, a.end), a.role) for a in found}
        self.exact += gold_spans == pred_spans
        score_sets(self.span, gold_spans, pred_spans)
        score_sets(self.token, _token_roles(df, gold.arguments), _token_roles(df, found))
        score_sets(self.head, _head_roles(df, gold.arguments), _head_roles(df, found))

    def to_dict(self) -> dict[str, Any]:
        return {
            "exact_match": round(self.exact / self.tasks, 4) if self.tasks else 0.0,
            "token": micro(self.token),
            "span": micro(self.span),
            "head": micro(self.head),
            "tasks": self.tasks,
        }


@dataclass
class _GraphCounts:
    """Exact graphs and the sum of ordering error rates of one dependency system."""

    exact: int = 0
    oer: float = 0.0
    examples: int = 0

    def to_dict(self) -> dict[str, float]:
        n = max(self.examples, 1)
        return {"exact_match": round(self.exact / n, 4), "oer": round(self.oer / n, 4)}


@dataclass
class _PhenomenonCounts:
    """One phenomenon tag's graph counts and dependency label counts, per system compared."""

    graphs: dict[str, _GraphCounts] = field(default_factory=lambda: {s: _GraphCounts() for s in PHENOMENON_SYSTEMS})
    labels: dict[str, dict[str, PRF]] = field(default_factory=lambda: {s: {} for s in PHENOMENON_SYSTEMS})
    examples: int = 0

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"examples": self.examples}
        for system in PHENOMENON_SYSTEMS:
            table = {label: self.labels[system].get(label, PRF()).to_dict() for label in DEPENDENCY_LABELS}
            out[system] = {**self.graphs[system].to_dict(), "dependency_f1": weighted_f1(table)}
        return out


def _token_roles(df: DocFeatures, arguments: Sequence[Argument]) -> set[tuple[int, str]]:
    out: set[tuple[int, str]] = set()
    for a in arguments:
        span = token_span(df.doc, a.start, a.end)
        if span:
            out.update((i, a.role) for i in range(*span))
    return out


def argument_head(df: DocFeatures, argument: Argument) -> int | None:
    """The token an argument is about: its span's syntactic root, or a leading preposition's object
    ("to the kitchen" -> "kitchen")."""
    span = token_span(df.doc, argument.start, argument.end)
    if span is None:
        return None
    root = df.doc[span[0] : span[1]].root
    if root.pos_ == "ADP":
        obj = next((c for c in root.children if c.dep_ in ("pobj", "pcomp") and span[0] <= c.i < span[1]), None)
        if obj is not None:
            root = obj
    return root.i


def _head_roles(df: DocFeatures, arguments: Sequence[Argument]) -> set[tuple[int, str]]:
    return {(h, a.role) for a in arguments if (h := argument_head(df, a)) is not None}


@dataclass
class _Repaired:
    """An annotated instruction after spelling repair: the corrected text, the gold moved into it."""

    id: str
    text: str
    tasks: list[Task]
    graph: ControlFlowGraph
    corrections: int

    def to_dict(self) -> dict[str, Any]:
        return {"id": self.id, "text": self.text, "tasks": [t.to_dict() for t in self.tasks], "graph": self.graph.to_list()}


def _repaired(ex: AnnotatedInstruction, spelling: SpellingRepair) -> _Repaired:
    fixed = spelling.repair(ex.text)
    return _Repaired(ex.id, fixed.corrected, fixed.moved_tasks(ex.tasks), ex.graph, len(fixed.corrections))


def evaluate(
    examples: Sequence[AnnotatedInstruction],
    models_dir: str | Path | None = None,
    spacy_model: str | None = None,
    spelling: SpellingRepair | None = None,
) -> dict[str, Any]:
    """Every table of the seed paper on ``examples``, as a dict (texts spelling-repaired first with ``spelling``)."""
    models = Models.load(models_dir)
    nlp = load_language(spacy_model)
    task_counts: dict[str, PRF] = {}
    arg_counts = {a: _ArgumentCounts() for a in ASSOCIATIONS}
    keyword_task_counts: dict[str, PRF] = {}
    keyword_arg_counts = _ArgumentCounts()
    dep_counts: dict[str, dict[str, PRF]] = {s: {} for s in DEPENDENCY_SYSTEMS}
    graph_counts = {(s, m): _GraphCounts() for s in DEPENDENCY_SYSTEMS for m in (True, False)}
    tag_counts = {tag: _PhenomenonCounts() for tag in TAGS}
    usable: list[AnnotatedInstruction] = [ex for ex in examples if ex.text.strip()]
    corrections = 0
    if spelling is not None:
        repaired = [_repaired(ex, spelling) for ex in usable]
        corrections = sum(r.corrections for r in repaired)
        usable = list(repaired)
    for ex, doc in zip(usable, nlp.pipe(ex.text for ex in usable)):
        df = doc_features(doc)
        gold = tasks_on_tokens(df, ex.tasks)
        tagged = [tag_counts[t] for t in sorted(phenomena(Interpretation(ex.text, ex.tasks, ex.graph)))]
        for counts in tagged:
            counts.examples += 1
        # 1. tasks, end to end
        predicted = mention_tasks(df, models.tasks.tag(df))
        score_sets(
            task_counts,
            {(t.lexical_unit.start, t.type) for t in gold},
            {(t.lexical_unit.start, t.type) for t in predicted},
        )
        score_sets(
            keyword_task_counts,
            {(t.lexical_unit.start, t.type) for t in gold},
            {(df.token_starts[m.token], m.type) for m in keyword_tasks(df.doc)},
        )
        # 2. arguments given the gold tasks
        for variant, tagger in models.arguments.items():
            for g, p in zip(gold, _arguments(tagger, df, gold)):
                arg_counts[variant].count(df, g, p.arguments)
        for g, found in zip(gold, keyword_arguments(df.doc, gold)):
            keyword_arg_counts.count(df, g, found)
        # 3. dependencies given the gold tasks
        gold_labels = {(i, t.dependency) for i, t in enumerate(gold)}
        for system in DEPENDENCY_SYSTEMS:
            found_labels = {(i, t.dependency) for i, t in enumerate(_dependencies(system, models, df, gold))}
            score_sets(dep_counts[system], gold_labels, found_labels)
            if system in PHENOMENON_SYSTEMS:
                for counts in tagged:
                    score_sets(counts.labels[system], gold_labels, found_labels)
        # 4. graphs end to end (max_joint arguments, each dependency system, then co-reference, which reads
        # the labels, as in the Interpreter)
        if predicted:
            predicted = _arguments(models.arguments["max_joint"], df, predicted)
        for system in DEPENDENCY_SYSTEMS:
            labelled = _dependencies(system, models, df, predicted)
            if labelled:
                labelled = resolve_references(df, labelled)
            for merge in (True, False):
                built = build_graph(labelled, merge=merge, text=ex.text)
                exact = graph_exact_match(ex.graph, built, ex.tasks, labelled)
                oer = ordering_error_rate(ex.tasks, labelled, ex.graph, built)
                scoreboards = [graph_counts[(system, merge)]]
                if merge and system in PHENOMENON_SYSTEMS:
                    scoreboards += [counts.graphs[system] for counts in tagged]
                for scored in scoreboards:
                    scored.examples += 1
                    scored.exact += exact
                    scored.oer += oer

    per_type = {t: task_counts.get(t, PRF()).to_dict() for t in TASK_TYPES if t in task_counts}
    arguments = {variant: c.to_dict() for variant, c in arg_counts.items()}
    dependencies = {}
    for system, per_label in dep_counts.items():
        table = {label: per_label.get(label, PRF()).to_dict() for label in DEPENDENCY_LABELS}
        dependencies[system] = {"per_label": table, "weighted_f1": weighted_f1(table)}
    graph = {
        system: {("merge" if merge else "no_merge"): graph_counts[(system, merge)].to_dict() for merge in (True, False)}
        for system in DEPENDENCY_SYSTEMS
    }
    spelled = {"spelling_corrections": corrections} if spelling is not None else {}
    return {
        "examples": len(usable),
        **spelled,
        "tasks": {"per_type": per_type, "micro": micro(task_counts)},
        "arguments": arguments,
        "dependencies": dependencies,
        KEYWORD_BASELINE: {"tasks": micro(keyword_task_counts), "arguments": keyword_arg_counts.to_dict()},
        "graph": graph,
        "phenomena": {tag: counts.to_dict() for tag, counts in tag_counts.items() if counts.examples},
    }


def _prf_row(name: str, d: dict[str, float]) -> list[str]:
    return [name, f"{d['precision']:.3f}", f"{d['recall']:.3f}", f"{d['f1']:.3f}", str(d.get("support", ""))]


def tables(results: dict[str, Any], title: str = "") -> Iterable[Table]:
    """The evaluation results as rich tables, one per stage."""
    t = Table(title=f"Task identification {title}".strip())
    for col in ("type", "P", "R", "F1", "gold"):
        t.add_column(col)
    for name, d in results["tasks"]["per_type"].items():
        t.add_row(*_prf_row(name, d))
    t.add_row(*_prf_row("micro", results["tasks"]["micro"]))
    keyword = results.get(KEYWORD_BASELINE)
    if keyword:
        t.add_row(*_prf_row("keyword baseline (micro)", keyword["tasks"]))
    yield t
    t = Table(title="Argument identification (gold tasks)")
    for col in ("association", "exact match", "token P", "token R", "token F1", "span F1", "head F1"):
        t.add_column(col)
    rows = dict(results["arguments"])
    if keyword:
        rows["keyword baseline"] = keyword["arguments"]
    for variant, d in rows.items():
        tok = d["token"]
        t.add_row(
            variant, f"{d['exact_match']:.3f}", f"{tok['precision']:.3f}", f"{tok['recall']:.3f}",
            f"{tok['f1']:.3f}", f"{d['span']['f1']:.3f}", f"{d['head']['f1']:.3f}",
        )
    yield t
    t = Table(title="Dependency resolution (gold tasks): F1 per label")
    t.add_column("system")
    for label in DEPENDENCY_LABELS:
        t.add_column(label)
    t.add_column("weighted F1")
    for system, d in results["dependencies"].items():
        t.add_row(system, *(f"{d['per_label'][lab]['f1']:.3f}" for lab in DEPENDENCY_LABELS), f"{d['weighted_f1']:.3f}")
    yield t
    t = Table(title="Control flow graph (end to end)")
    for col in ("dependencies", "exact (merge)", "OER (merge)", "exact (no merge)", "OER (no merge)"):
        t.add_column(col)
    for system, d in results["graph"].items():
        m, nm = d["merge"], d["no_merge"]
        t.add_row(system, f"{m['exact_match']:.3f}", f"{m['oer']:.3f}", f"{nm['exact_match']:.3f}", f"{nm['oer']:.3f}")
    yield t
    if results.get("phenomena"):
        t = Table(title="By phenomenon (end to end, with merging): full model vs rule baseline")
        for col in ("phenomenon", "n", "exact", "OER", "dep F1", "base exact", "base OER", "base dep F1"):
            t.add_column(col)
        for tag, d in results["phenomena"].items():
            full, base = d["full"], d["baseline"]
            t.add_row(tag, str(d["examples"]), f"{full['exact_match']:.3f}", f"{full['oer']:.3f}",
                      f"{full['dependency_f1']:.3f}", f"{base['exact_match']:.3f}", f"{base['oer']:.3f}",
                      f"{base['dependency_f1']:.3f}")
        yield t


def render(results: dict[str, Any], console: Console | None = None, title: str = "") -> None:
    """Print the tables of :func:`evaluate`'s results."""
    console = console or Console()
    console.print(f"{results['examples']} examples")
    for table in tables(results, title):
        console.print(table)

