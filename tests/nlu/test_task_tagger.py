"""Task identification: the CRF engine against CRFsuite itself, gold labels, the shipped task model."""

from __future__ import annotations

import random

import numpy as np
import pycrfsuite
import pytest

from decomplex_bt.contract.errors import ModelError
from decomplex_bt.contract.interpretation import TASK_TYPES, Span, Task
from decomplex_bt.nlu.crf import CRFModel, train_crf
from decomplex_bt.nlu.features import doc_features
from decomplex_bt.nlu.model_files import DEFAULT_MODELS_DIR
from decomplex_bt.nlu.task_tagger import TaskTagger, mention_tasks, task_labels


@pytest.fixture(scope="module")
def toy_model(tmp_path_factory):
    """A small real CRF over random sequences whose labels follow the attributes."""
    rng = random.Random(7)
    xs, ys = [], []
    for _ in range(150):
        x = [[f"w={rng.randint(0, 15)}", f"p={rng.randint(0, 3)}"] for _ in range(rng.randint(2, 9))]
        ys.append(["A" if int(i[0][2:]) % 3 == 0 else ("B" if i[1] == "p=1" else "O") for i in x])
        xs.append(x)
    path = tmp_path_factory.mktemp("crf") / "toy.crfsuite"
    train_crf(xs, ys, path, {"c1": 0.1, "c2": 0.01, "max_iterations": 60, "feature.possible_transitions": True})
    tagger = pycrfsuite.Tagger()
    tagger.open(str(path))
    yield CRFModel.load(path), tagger, xs
    tagger.close()


def test_engine_agrees_with_crfsuite(toy_model) -> None:
    model, tagger, xs = toy_model
    for x in xs[:15]:
        tagger.set(x)
        expected = tagger.tag()
        path, score = model.viterbi(model.emissions(x))
        assert [model.labels[y] for y in path] == expected
        labels, marginals = model.tag(x)
        assert labels == expected
        assert marginals == pytest.approx([tagger.marginal(y, t) for t, y in enumerate(expected)])
        # the path score is CRFsuite's: the same probability once normalised by any other path's score
        alt = ["O"] * len(x)
        e = model.emissions(x)
        alt_score = sum(e[t, model.label_index[y]] for t, y in enumerate(alt)) + sum(
            model.transition[model.label_index[a], model.label_index[b]] for a, b in zip(alt, alt[1:])
        )
        log_ratio = np.log(tagger.probability(expected)) - np.log(tagger.probability(alt))
        assert score - alt_score == pytest.approx(log_ratio, abs=1e-4)


def test_unknown_attributes_score_zero(toy_model) -> None:
    model, _, _ = toy_model
    e = model.emissions([["never-seen"], ["w=3", "also-unknown"]])
    assert np.allclose(e[0], 0.0)
    assert np.allclose(e[1], model.emissions([["w=3"]])[0])
    assert model.emissions([]).shape == (0, len(model.labels))


def test_missing_or_broken_model_file_is_a_model_error(tmp_path) -> None:
    with pytest.raises(ModelError, match="decomplex-bt train"):
        CRFModel.load(tmp_path / "absent.crfsuite")
    junk = tmp_path / "junk.crfsuite"
    junk.write_bytes(b"not a model at all")
    with pytest.raises(ModelError):
        CRFModel.load(junk)


@pytest.fixture(scope="module")
def tagger() -> TaskTagger:
    return TaskTagger.load(DEFAULT_MODELS_DIR)


def test_gold_labels_put_the_type_on_the_lexical_unit(nlp) -> None:
    doc = nlp("Turn on the tv")
    task = Task(id="t0", type="switching", lexical_unit=Span("Turn", 0, 4))
    assert task_labels(doc, [task]) == ["switching", "O", "O", "O"]


def _found(tagger: TaskTagger, nlp, text: str) -> list[tuple[str, str]]:
    df = doc_features(nlp(text))
    return [(t.lexical_unit.text, t.type) for t in mention_tasks(df, tagger.tag(df))]


def test_contract_example(tagger, nlp) -> None:
    assert _found(tagger, nlp, "Bring me some coffee if it is hot") == [("Bring", "bringing"), ("is", "check_state")]


def test_one_task_per_word_particles_stay_out(tagger, nlp) -> None:
    assert _found(tagger, nlp, "Pick up the towel and switch off the fan") == [
        ("Pick", "taking"),
        ("switch", "switching"),
    ]


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        # words and phrasing the corpus does not use
        ("Snatch the remote from the couch and hand it to grandpa.", [("Snatch", "taking"), ("hand", "bringing")]),
        ("Could you shut the garage door?", [("shut", "closing")]),
        ("I think my phone might be in the bathroom.", [("be", "check_state")]),
    ],
)
def test_generalises_beyond_the_corpus(tagger, nlp, text, expected) -> None:
    assert _found(tagger, nlp, text) == expected


def test_context_statement_has_no_task(tagger, nlp) -> None:
    assert _found(tagger, nlp, "I left my keys in the car this morning.") == []


def test_mentions_have_ids_sentences_and_confidences(tagger, nlp) -> None:
    df = doc_features(nlp("Go to the kitchen. Then open the fridge."))
    tasks = mention_tasks(df, tagger.tag(df))
    assert [t.id for t in tasks] == ["t0", "t1"]
    assert [t.sentence for t in tasks] == [0, 1]
    assert all(t.type in TASK_TYPES and 0.0 <= t.confidence["type"] <= 1.0 for t in tasks)


def _checks(nlp, text: str, words: list[str]) -> list[str]:
    """The check_state tasks left of mentions on ``words`` (each word's first occurrence after the last)."""
    from decomplex_bt.nlu.task_tagger import TaskMention

    df = doc_features(nlp(text))
    mentions, at = [], 0
    for word in words:
        at = next(i for i in range(at, len(df.words)) if df.words[i] == word)
        mentions.append(TaskMention(at, "check_state", 1.0))
        at += 1
    return [t.lexical_unit.text for t in mention_tasks(df, mentions)]


@pytest.mark.parametrize(("text", "tagged", "kept"), [
    ("Could you check if there's milk in the fridge?", ["check", "'s"], ["check"]),
    ("see whether the lamp is on in the bedroom", ["see", "is"], ["see"]),
    ("Find out if the fridge is still open, close it if so.", ["find", "is"], ["Find"]),
    # a restatement is a task of its own, and so is a test in another sentence
    ("See if the garden gate is locked. If it is not, close it.", ["see", "is", "is"], ["See", "is"]),
    ("Check whether the stove is off and if it is not, turn it off.", ["check", "is", "is"], ["Check", "is"]),
])
def test_check_if_x_is_y_is_one_task_the_check_verbs(nlp, text: str, tagged: list[str], kept: list[str]) -> None:
    assert _checks(nlp, text, [w.lower() for w in tagged]) == kept
