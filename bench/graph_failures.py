"""List the graph-exact failures of the full model on a split or blind set, each with its class.

    python bench/graph_failures.py test          # or dev, train, stranger (a blind set); -q: counts only

A dev tool (not part of the package or its tests). Each failure is shown with its
text, the gold and predicted tasks as WORD/TYPE/LABEL, and both graphs, and is put
in one class:

- ``a-task``: the predicted tasks (lexical unit and type) differ from gold;
- ``b-label``: the tasks are right, some dependency label is wrong, and gold labels
  on the predicted tasks would give the gold graph;
- ``b-label+arg``: as b, but gold labels alone would not be enough (an argument too);
- ``c-arg/merge``: tasks and labels right, the graph still differs: an argument or
  its co-reference keeps a restated condition from merging (or merges one).

The pipeline is the evaluation's: max-joint arguments, the full dependency model
with the dependency rules, then co-reference, then ``build_graph`` with the text.
"""

from __future__ import annotations

import collections
import sys
from dataclasses import replace

from decomplex_bt.contract.interpretation import ControlFlowGraph, GraphNode, Interpretation, Task
from decomplex_bt.corpus import load_blind_set, load_examples
from decomplex_bt.graph import build_graph, graph_exact_match
from decomplex_bt.nlu.coreference import resolve_references
from decomplex_bt.nlu.evaluation import Models, _arguments, _dependencies
from decomplex_bt.nlu.features import doc_features
from decomplex_bt.nlu.language import load_language
from decomplex_bt.nlu.phenomena import TAGS, phenomena
from decomplex_bt.nlu.task_tagger import mention_tasks

SHORT = {"conditional": "c", "dependent_positive": "dp", "dependent_negative": "dn", "sequential": "s"}


def said(tasks: list[Task]) -> str:
    return " ".join(f"{t.lexical_unit.text}/{t.type}/{SHORT[t.dependency]}" for t in tasks)


def drawn(graph: ControlFlowGraph, tasks: list[Task]) -> str:
    word = {t.id: t.lexical_unit.text for t in tasks}

    def node(n: GraphNode) -> str:
        out = word.get(n.task, n.task) + ("+" + ",".join(word.get(m, m) for m in n.merged) if n.merged else "")
        if n.is_conditional:
            out += "{T:" + " ".join(map(node, n.then or [])) + " | E:" + " ".join(map(node, n.else_ or [])) + "}"
        return out

    return " ".join(map(node, graph.nodes))


def main(argv: list[str]) -> int:
    which, quiet = argv[0] if argv else "test", "-q" in argv
    examples = load_examples(which) if which in ("train", "dev", "test") else load_blind_set(which)
    examples = [e for e in examples if e.text.strip()]
    models, nlp = Models.load(), load_language()
    counts: collections.Counter[str] = collections.Counter()
    by_tag: dict[str, collections.Counter[str]] = collections.defaultdict(collections.Counter)
    exact = 0
    for ex, doc in zip(examples, nlp.pipe(e.text for e in examples)):
        df = doc_features(doc)
        found = mention_tasks(df, models.tasks.tag(df))
        labelled = _dependencies("full", models, df, _arguments(models.arguments["max_joint"], df, found)) if found else []
        labelled = resolve_references(df, labelled) if labelled else []
        graph = build_graph(labelled, text=ex.text)
        if graph_exact_match(ex.graph, graph, ex.tasks, labelled):
            exact += 1
            continue
        if [(t.lexical_unit.start, t.type) for t in ex.tasks] != [(t.lexical_unit.start, t.type) for t in labelled]:
            kind = "a-task"
        elif [t.dependency for t in ex.tasks] != [t.dependency for t in labelled]:
            fixed = [replace(p, dependency=g.dependency) for p, g in zip(labelled, ex.tasks)]
            kind = "b-label" if graph_exact_match(ex.graph, build_graph(fixed, text=ex.text), ex.tasks, fixed) else (
                "b-label+arg")
        else:
            kind = "c-arg/merge"
        tags = phenomena(Interpretation(ex.text, ex.tasks, ex.graph))
        counts[kind] += 1
        for tag in tags:
            by_tag[tag][kind] += 1
        if not quiet:
            print(f"== {ex.id} [{kind}] {sorted(tags)}\n  {ex.text}\n  gold: {said(ex.tasks)}\n  pred: {said(labelled)}")
            print(f"  G: {drawn(ex.graph, ex.tasks)}\n  P: {drawn(graph, labelled)}")
    print(f"\n{which}: {exact}/{len(examples)} exact = {exact / max(len(examples), 1):.3f}; failures: {dict(counts)}")
    for tag in TAGS:
        if tag in by_tag:
            print(f"  {tag:18s} {dict(by_tag[tag])}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
