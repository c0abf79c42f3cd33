"""Training on a tiny corpus and the seed paper's evaluation tables on it."""

from __future__ import annotations

import io
import json
from collections import Counter

import pytest
from rich.console import Console

from decomplex_bt.contract.errors import CorpusError
from decomplex_bt.contract.interpretation import Argument, Interpretation, Span, Task
from decomplex_bt.corpus import Example
from decomplex_bt.graph import build_graph
from decomplex_bt.nlu.evaluation import PRF, evaluate, render
from decomplex_bt.nlu.model_files import MANIFEST_FILE, model_files
from decomplex_bt.nlu.phenomena import phenomena
from decomplex_bt.nlu.training import train_models


def _task(text: str, tid: str, type_: str, lu: str, dep: str, args: list[tuple[str, str]], after: int = 0) -> Task:
    start = text.index(lu, after)
    arguments = []
    for role, span in args:
        s = text.index(span)
        arguments.append(Argument(role=role, text=span, start=s, end=s + len(span)))
    return Task(id=tid, type=type_, lexical_unit=Span(lu, start, start + len(lu)), arguments=arguments, dependency=dep)


def tiny_corpus() -> list[Example]:
    """A handful of hand-made examples, enough for every model to train."""
    rows = [
        ("Go to the kitchen.", [("motion", "Go", "sequential", [("goal", "to the kitchen")])]),
        ("Bring me the cup.", [("bringing", "Bring", "sequential", [("beneficiary", "me"), ("theme", "the cup")])]),
        ("Open the door and close the window.", [
            ("opening", "Open", "sequential", [("theme", "the door")]),
            ("closing", "close", "sequential", [("theme", "the window")])]),
        ("Bring me the tea if it is hot.", [
            ("bringing", "Bring", "dependent_positive", [("beneficiary", "me"), ("theme", "the tea")]),
            ("check_state", "is", "conditional", [("theme", "it"), ("state", "hot")])]),
        ("If the tv is on, turn it off.", [
            ("check_state", "is", "conditional", [("theme", "the tv"), ("state", "on")]),
            ("switching", "turn", "dependent_positive", [("theme", "it"), ("state", "off")])]),
        ("Find the keys and take them.", [
            ("searching", "Find", "sequential", [("theme", "the keys")]),
            ("taking", "take", "sequential", [("theme", "them")])]),
        ("Put the mug on the table.", [("placing", "Put", "sequential", [("theme", "the mug"), ("goal", "on the table")])]),
        ("If the door is closed, open it; otherwise go to the kitchen.", [
            ("check_state", "is", "conditional", [("theme", "the door"), ("state", "closed")]),
            ("opening", "open", "dependent_positive", [("theme", "it")]),
            ("motion", "go", "dependent_negative", [("goal", "to the kitchen")])]),
    ]
    examples = []
    for n, (text, specs) in enumerate(rows):
        tasks = [_task(text, f"t{k}", *spec) for k, spec in enumerate(specs)]
        examples.append(Example(id=f"tiny-{n}", text=text, tasks=tasks, graph=build_graph(tasks)))
    return examples


@pytest.fixture(scope="module")
def trained(tmp_path_factory):
    out = tmp_path_factory.mktemp("models")
    return out, train_models(tiny_corpus(), out)


def test_training_writes_every_model_and_a_manifest(trained) -> None:
    out, manifest = trained
    for name in model_files():
        assert (out / name).stat().st_size > 0
    on_disk = json.loads((out / MANIFEST_FILE).read_text())
    assert on_disk == manifest
    assert manifest["examples"] == len(tiny_corpus())
    assert len(manifest["corpus_hash"]) == 16 and manifest["params"]["c1"] > 0
    # each example and each reworded training copy (AUGMENT_SHARE of them by default), plus the identity-free copy
    assert 0 < manifest["augmented_copies"] <= len(tiny_corpus())
    assert manifest["models"]["task.crfsuite"]["sequences"] == 2 * (len(tiny_corpus()) + manifest["augmented_copies"])


def test_training_is_deterministic(trained, tmp_path) -> None:
    out, _ = trained
    train_models(tiny_corpus(), tmp_path)
    for name in model_files():
        assert (tmp_path / name).read_bytes() == (out / name).read_bytes()


def test_no_examples_is_a_corpus_error(tmp_path) -> None:
    with pytest.raises(CorpusError):
        train_models([], tmp_path)


def test_evaluation_tables_on_the_training_data(trained) -> None:
    out, _ = trained
    results = evaluate(tiny_corpus(), models_dir=out)
    assert results["examples"] == len(tiny_corpus())
    assert set(results) == {"examples", "tasks", "arguments", "dependencies", "keyword_baseline", "graph", "phenomena"}
    assert results["tasks"]["micro"]["f1"] > 0.8  # it has seen these sentences
    assert set(results["arguments"]) == {"none", "naive", "max_joint"}
    assert results["arguments"]["max_joint"]["tasks"] == 14
    assert results["arguments"]["max_joint"]["span"]["f1"] >= results["arguments"]["none"]["span"]["f1"]
    # a head is right whenever the span is, so head F1 is never below span F1
    assert results["arguments"]["max_joint"]["head"]["f1"] >= results["arguments"]["max_joint"]["span"]["f1"]
    keyword = results["keyword_baseline"]
    assert keyword["arguments"]["tasks"] == 14
    assert 0.0 < keyword["tasks"]["f1"] <= 1.0  # the rules find some of these tasks, from the lexicon alone
    assert set(results["dependencies"]) == {"baseline", "tf", "full"}
    for system in results["graph"].values():
        for mode in ("merge", "no_merge"):
            assert 0.0 <= system[mode]["exact_match"] <= 1.0 and 0.0 <= system[mode]["oer"] <= 1.0
    buf = io.StringIO()
    render(results, Console(file=buf, width=120))
    text = buf.getvalue()
    for title in ("Task identification", "Argument identification", "Dependency resolution", "Control flow graph"):
        assert title in text
    assert "keyword baseline" in text


def test_figures_per_phenomenon_count_the_tagged_examples(trained) -> None:
    out, _ = trained
    corpus = tiny_corpus()
    results = evaluate(corpus, models_dir=out)
    expected = Counter(t for ex in corpus for t in phenomena(Interpretation(ex.text, ex.tasks, ex.graph)))
    assert expected, "the tiny corpus should show some phenomenon"
    assert {tag: d["examples"] for tag, d in results["phenomena"].items()} == dict(expected)
    for d in results["phenomena"].values():
        for system in ("full", "baseline"):
            assert set(d[system]) == {"exact_match", "oer", "dependency_f1"}
            assert 0.0 <= d[system]["exact_match"] <= 1.0 and 0.0 <= d[system]["dependency_f1"] <= 1.0
    buf = io.StringIO()
    render(results, Console(file=buf, width=160))
    assert "By phenomenon" in buf.getvalue()


def test_prf_counts() -> None:
    assert PRF(tp=3, pred=4, gold=6).to_dict() == {"precision": 0.75, "recall": 0.5, "f1": 0.6, "support": 6}
    assert PRF().to_dict()["f1"] == 0.0


@pytest.mark.slow
def test_shipped_models_on_the_test_split() -> None:
    """The paper's figures (dependency: the rule baseline's plus a margin) and its orderings."""
    from decomplex_bt.corpus import load_examples

    r = evaluate(load_examples("test"))
    assert r["tasks"]["micro"]["f1"] >= 0.94
    args = r["arguments"]
    assert args["max_joint"]["span"]["f1"] >= 0.93
    assert args["max_joint"]["exact_match"] >= args["naive"]["exact_match"] > args["none"]["exact_match"]
    deps = r["dependencies"]
    assert deps["full"]["weighted_f1"] >= 0.9 and deps["full"]["weighted_f1"] > deps["baseline"]["weighted_f1"]
    graph = r["graph"]["full"]
    assert graph["merge"]["exact_match"] >= 0.62 and graph["merge"]["oer"] <= 0.15
    assert graph["merge"]["exact_match"] > graph["no_merge"]["exact_match"]
