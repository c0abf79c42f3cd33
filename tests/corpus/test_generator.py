"""The generator: valid, deterministic, varied, and the graph it composed is the one the rules give."""

from __future__ import annotations

import random
import re

import pytest

from decomplex_bt.corpus import split_of
from decomplex_bt.corpus.blocks import condition_clause, dependents, restatement
from decomplex_bt.corpus.clauses import Composer
from decomplex_bt.corpus.composition import TaskSpec, assemble, finish
from decomplex_bt.corpus.generator import content_id, generate
from decomplex_bt.corpus.gold import gold_graph
from decomplex_bt.corpus.stats import PHENOMENA
from decomplex_bt.corpus.validate import validate_corpus


@pytest.fixture(scope="module")
def sample(nlp):
    return generate(nlp, n_single=30, n_complex=60, n_context=4, seed=7)


def test_generated_examples_validate_and_have_the_asked_sizes(sample, nlp):
    assert validate_corpus(sample, nlp) == []
    sizes = [len(e.tasks) for e in sample]
    assert sizes.count(1) == 30 and sizes.count(0) == 4
    assert sum(2 <= n <= 7 for n in sizes) == 60
    assert [e.id for e in sample] == [content_id("g", e.text) for e in sample]
    assert len({e.id for e in sample}) == len(sample) and all(re.fullmatch(r"g-[0-9a-f]{8}", e.id) for e in sample)
    assert all(e.source == "generated" for e in sample)


def test_an_example_keeps_its_id_and_split_whatever_is_generated_around_it(sample, nlp):
    fewer = generate(nlp, n_single=10, n_complex=0, n_context=0, seed=7)  # the sample's first ten, alone
    ids = {e.text: e.id for e in sample}
    assert [e.id for e in fewer] == [ids[e.text] for e in fewer]
    assert content_id("g", "Bring me the cup.") == content_id("g", "Bring me the cup.") != content_id("g", "Bring me a cup.")
    assert split_of(content_id("g", "Bring me the cup.")) == split_of(content_id("g", "Bring me the cup."))


def test_the_same_seed_gives_the_same_corpus_and_another_seed_does_not(sample, nlp):
    again = generate(nlp, n_single=30, n_complex=60, n_context=4, seed=7)
    assert [e.to_dict() for e in again] == [e.to_dict() for e in sample]
    other = generate(nlp, n_single=30, n_complex=60, n_context=4, seed=8)
    assert [e.text for e in other] != [e.text for e in sample]


def test_language_is_varied(sample):
    texts = [e.text for e in sample]
    assert len(set(texts)) == len(texts)
    openings = {" ".join(t.lower().split()[:2]) for t in texts}
    assert len(openings) > 40
    lexical_units = {t.lexical_unit.text.lower() for e in sample for t in e.tasks}
    assert len(lexical_units) > 25
    assert len({e.text.rstrip(".?").split()[-1] for e in sample}) > 40


def test_every_phenomenon_and_cue_appears(nlp):
    examples = generate(nlp, n_single=10, n_complex=150, n_context=3, seed=3)
    missing = [name for name, present in PHENOMENA.items() if not any(present(e) for e in examples)]
    assert missing == []
    text = " ".join(e.text.lower() for e in examples)
    for cue in ("otherwise", "if not", "unless", "in case", "could you", "please", "then"):
        assert cue in text, cue
    assert any(e.text == e.text.lower() for e in examples)
    assert any(not e.text.endswith((".", "?")) for e in examples)


def test_composed_offsets_are_exact_without_searching(nlp):
    c = Composer(random.Random(1))
    spec = TaskSpec("bringing")
    items = finish(["please", *c.bringing(spec).items, ",", "then", *c.switching(TaskSpec("switching")).items, "."])
    ex = assemble(items, nlp)
    assert ex.text.startswith("Please ")
    for t in ex.tasks:
        assert ex.text[t.lexical_unit.start : t.lexical_unit.end] == t.lexical_unit.text
        for a in t.arguments:
            assert ex.text[a.start : a.end] == a.text
    assert gold_graph(ex.tasks).to_list() == ex.graph.to_list() == [{"task": "t0"}, {"task": "t1"}]


def test_restated_condition_merges_and_pronouns_resolve(nlp):
    c = Composer(random.Random(2))
    cond_items, cond = condition_clause(c, TaskSpec("searching", "conditional"), "search", negated=False)
    again = TaskSpec("searching", "conditional")
    items = finish([*cond_items, ",", *dependents(c, cond, True, 1), ".", *restatement(c, again, cond, negated=True), ",", *dependents(c, cond, False, 1), "."])
    ex = assemble(items, nlp)
    (node,) = ex.graph.nodes
    assert node.merged == [ex.tasks[2].id]
    assert gold_graph(ex.tasks).to_list() == ex.graph.to_list()
    restated = ex.tasks[2]
    assert restated.argument("theme").resolved == ex.tasks[0].argument("theme").text
    assert re.match(r"(if|in case) you (can.t|cannot|don.t|do not) find", ex.text.split(". ")[1], re.IGNORECASE)


def test_surface_forms_are_clean(sample):
    for e in sample:
        assert not re.search(r"\s[,.;?]|  |[,;] [,;.]", e.text), e.text
        assert not re.search(r"\ba [aeiou]|\ban [bcdfgjklmnpqrstvwxz]", e.text, re.IGNORECASE), e.text
        assert not re.search(r"\b(\w+) \1\b", e.text, re.IGNORECASE), e.text
        assert not re.search(r"\bif them\b|\bthey is\b|\bit are\b", e.text, re.IGNORECASE), e.text
