"""Dependency resolution: the full and -TF CRFs over the tasks of an instruction (given the tasks)."""

from __future__ import annotations

import pytest

from decomplex_bt.contract.errors import InputError
from decomplex_bt.nlu.dependency_tagger import DependencyTagger
from decomplex_bt.nlu.features import doc_features
from decomplex_bt.nlu.model_files import DEFAULT_MODELS_DIR
from decomplex_bt.nlu.variants import DEPENDENCY_MODELS


@pytest.fixture(scope="module")
def full() -> DependencyTagger:
    return DependencyTagger.load(DEFAULT_MODELS_DIR, "full")


def _labels(tagger: DependencyTagger, nlp, text: str, words: list[str], types: list[str]) -> list[str]:
    doc = nlp(text)
    lus, start = [], 0
    for w in words:
        i = next(t.i for t in doc[start:] if t.text == w)
        lus.append(i)
        start = i + 1
    return [label for label, _ in tagger.label(doc_features(doc), lus, types)]


def test_contract_example(full, nlp) -> None:
    assert _labels(full, nlp, "Bring me some coffee if it is hot", ["Bring", "is"], ["bringing", "check_state"]) == [
        "dependent_positive",
        "conditional",
    ]


def test_find_and_bring_alone_is_sequential(full, nlp) -> None:
    assert _labels(full, nlp, "Find my phone and bring it to me.", ["Find", "bring"], ["searching", "bringing"]) == [
        "sequential",
        "sequential",
    ]


def test_otherwise_gives_the_negative_branch(full, nlp) -> None:
    labels = _labels(
        full, nlp, "If the door is open, close it. Otherwise go to the kitchen.",
        ["is", "close", "go"], ["check_state", "closing", "motion"],
    )
    assert labels == ["conditional", "dependent_positive", "dependent_negative"]


def test_unless_makes_the_governed_task_negative(full, nlp) -> None:
    labels = _labels(full, nlp, "Turn off the heater unless it is cold.", ["Turn", "is"], ["switching", "check_state"])
    assert labels == ["dependent_negative", "conditional"]


@pytest.mark.parametrize("variant", DEPENDENCY_MODELS)
def test_every_variant_labels_with_probabilities(variant, nlp) -> None:
    tagger = DependencyTagger.load(DEFAULT_MODELS_DIR, variant)
    doc = nlp("Open the window and then take the cup to the kitchen")
    out = tagger.label(doc_features(doc), [0, 5], ["opening", "bringing"])
    assert len(out) == 2
    assert all(0.0 <= p <= 1.0 for _, p in out)
    assert tagger.label(doc_features(doc), [], []) == []


def test_unknown_variant_is_an_input_error() -> None:
    with pytest.raises(InputError, match="full"):
        DependencyTagger.load(DEFAULT_MODELS_DIR, "huge")
