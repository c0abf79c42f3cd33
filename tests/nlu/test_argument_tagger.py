"""Argument identification: BIO conversion, association variants, the max-joint split search."""

from __future__ import annotations

import random

import numpy as np
import pytest

from decomplex_bt.contract.errors import InputError
from decomplex_bt.nlu.argument_tagger import (
    ArgumentTagger,
    arguments_from_labels,
    bio_labels,
    naive_splits,
    regions_from_splits,
)
from decomplex_bt.nlu.crf import CRFModel
from decomplex_bt.nlu.features import doc_features
from decomplex_bt.nlu.model_files import DEFAULT_MODELS_DIR
from decomplex_bt.nlu.variants import ASSOCIATIONS


@pytest.fixture(scope="module")
def taggers() -> dict[str, ArgumentTagger]:
    return {a: ArgumentTagger.load(DEFAULT_MODELS_DIR, a) for a in ASSOCIATIONS}


def _args(tagger: ArgumentTagger, nlp, text: str, lus: list[int], types: list[str]) -> list[set[tuple[str, str]]]:
    df = doc_features(nlp(text))
    return [{(a.role, a.text) for a in args} for args in tagger.tag(df, lus, types)]


def test_bio_round_trip(nlp) -> None:
    doc = nlp("Put the red mug on the table")
    df = doc_features(doc)
    labels = bio_labels(len(doc), [("theme", 1, 4), ("goal", 4, 7)])
    assert labels == ["O", "B-theme", "I-theme", "I-theme", "B-goal", "I-goal", "I-goal"]
    args = arguments_from_labels(df, labels)
    assert [(a.role, a.text, a.start, a.end) for a in args] == [
        ("theme", "the red mug", 4, 15),
        ("goal", "on the table", 16, 28),
    ]
    # a slice of the labels, and an I- that opens a span
    assert bio_labels(len(doc), [("theme", 1, 4)], lo=2, hi=5) == ["B-theme", "I-theme", "O"]  # cut: starts anew
    assert [a.text for a in arguments_from_labels(df, ["I-theme", "I-theme"], lo=2)] == ["red mug"]


def test_naive_split_follows_the_clauses(nlp) -> None:
    df = doc_features(nlp("Bring me a pen if you can find it on the table"))
    (split,) = naive_splits(df, [0, 7])
    assert split == 4  # "if you can" belongs to find's clause
    assert regions_from_splits([0, 7], [split], 12) == [(0, 4), (4, 12)]


def test_contract_example_every_variant(taggers, nlp) -> None:
    text = "Bring me some coffee if it is hot"
    bring = {("beneficiary", "me"), ("theme", "some coffee")}
    is_hot = {("theme", "it"), ("state", "hot")}
    assert _args(taggers["max_joint"], nlp, text, [0, 6], ["bringing", "check_state"]) == [bring, is_hot]
    assert _args(taggers["naive"], nlp, text, [0, 6], ["bringing", "check_state"]) == [bring, is_hot]
    # without association both tasks get the one labelling of the whole text
    none = _args(taggers["none"], nlp, text, [0, 6], ["bringing", "check_state"])
    assert none[0] == none[1]


def test_max_joint_gives_the_gap_to_the_right_task(taggers, nlp) -> None:
    text = "Take the book from the shelf if you can find it in the study"
    found = _args(taggers["max_joint"], nlp, text, [0, 9], ["taking", "searching"])
    assert found == [{("theme", "the book"), ("source", "from the shelf")}, {("theme", "it"), ("location", "in the study")}]


def test_no_tasks_no_arguments(taggers, nlp) -> None:
    assert taggers["max_joint"].tag(doc_features(nlp("Hello there")), [], []) == []


def test_unknown_association_is_an_input_error() -> None:
    with pytest.raises(InputError, match="max_joint"):
        ArgumentTagger.load(DEFAULT_MODELS_DIR, "greedy")


def _masked_best(model: CRFModel, e: np.ndarray, lo: int, hi: int, fixed: int) -> float:
    """Brute force: Viterbi with every item outside [lo, hi) forced to ``fixed``."""
    masked = np.full_like(e, -1e9)
    masked[lo:hi] = e[lo:hi]
    outside = np.r_[0:lo, hi : len(e)].astype(int)
    masked[outside, fixed] = e[outside, fixed]
    return model.viterbi(masked)[1]


def test_constrained_scores_match_brute_force(taggers) -> None:
    model = taggers["max_joint"].model
    rng = np.random.default_rng(3)
    o = model.label_index["O"]
    for n in (1, 2, 5, 9):
        e = rng.normal(size=(n, len(model.labels))) * 3
        left, prefixes = model.free_then_fixed(e, o)
        right = model.fixed_then_free(e, o)
        for s in range(1, n + 1):
            assert left[s - 1] == pytest.approx(_masked_best(model, e, 0, s, o))
            # the forward pass gives each prefix's own best path
            assert prefixes.path(s) == model.viterbi(e[:s])[0]
        for s in range(n):
            assert right[s] == pytest.approx(_masked_best(model, e, s, n, o))
        if n > 2:
            # a slice entered from and left to O scores like the masked whole
            _, inner = model.viterbi(e[1 : n - 1], o, o)
            assert inner + e[0, o] + e[n - 1, o] == pytest.approx(_masked_best(model, e, 1, n - 1, o))
            # slices with O labels before / after them: scores differ from the whole by a constant
            before = model.fixed_then_free(e[1:], o, fixed_before=True) + e[0, o]
            after = model.free_then_fixed(e[:-1], o, fixed_after=True)[0] + e[-1, o]
            for s in range(1, n):
                assert before[s - 1] == pytest.approx(_masked_best(model, e, s, n, o))
                assert after[s - 1] == pytest.approx(_masked_best(model, e, 0, s, o))


def test_split_scores_are_both_sides_run_together(taggers) -> None:
    """The passes run side by side give exactly the scores and paths of the separate ones."""
    model = taggers["max_joint"].model
    rng = np.random.default_rng(4)
    o = model.label_index["O"]
    for n_left, n_right in ((1, 1), (2, 6), (7, 3), (5, 5)):
        left = rng.normal(size=(n_left, len(model.labels))) * 3
        right = rng.normal(size=(n_right, len(model.labels))) * 3
        for enter, leave in ((None, None), (o, o), (None, o)):
            free_left, prefixes, free_right = model.split_scores(left, enter, right, leave, o)
            alone_left, alone_prefixes = model.free_then_fixed(left, o, enter, fixed_after=True)
            assert free_left == alone_left.tolist()
            assert free_right == model.fixed_then_free(right, o, leave, fixed_before=True).tolist()
            assert all(prefixes.path(s, o) == alone_prefixes.path(s, o) for s in range(1, n_left + 1))
            assert prefixes.path(n_left) == model.viterbi(left, enter)[0]


def test_windowed_max_joint_equals_brute_force(taggers, nlp) -> None:
    """Every split the fast search picks is one of the best by masked Viterbi over the whole text."""
    from decomplex_bt.nlu.argument_features import association_features, association_items, base_items

    tagger = taggers["max_joint"]
    model = tagger.model
    o = model.label_index["O"]
    text = "Bring me a pen if you can find it on the table; if you cannot, search the drawer. Then switch off the lamp."
    df = doc_features(nlp(text))
    n = len(df.doc)
    lus, types = [0, 7, 18, 23], ["bringing", "searching", "searching", "switching"]
    base = model.emissions(base_items(df))
    windows = [(0, 7), (1, 18), (8, 23), (19, n)]
    emissions = [
        base[lo:hi] + model.emissions(association_features(df, lu, tt, lus, lo, hi))
        for (lo, hi), lu, tt in zip(windows, lus, types)
    ]
    naive = naive_splits(df, lus)
    [fast], _ = tagger.max_joint_splits([emissions], [lus], [naive], [n])
    whole = [model.emissions(association_items(df, lu, tt, lus)) for lu, tt in zip(lus, types)]
    lo = 0
    for j in range(len(lus) - 1):
        hi = naive[j + 1] if j + 1 < len(naive) else n
        joint = {
            s: _masked_best(model, whole[j], lo, s, o) + _masked_best(model, whole[j + 1], s, hi, o)
            for s in range(lus[j] + 1, lus[j + 1] + 1)
        }
        assert joint[fast[j]] == pytest.approx(max(joint.values()), abs=1e-4)
        lo = fast[j]


def test_random_task_positions_never_break_tagging(taggers, nlp) -> None:
    df = doc_features(nlp("Go to the kitchen, open the fridge, take the milk and bring it to me."))
    rng = random.Random(5)
    for _ in range(20):
        lus = sorted(rng.sample(range(len(df.doc)), rng.randint(1, 5)))
        types = [rng.choice(["motion", "opening", "taking", "bringing"]) for _ in lus]
        for tagger in taggers.values():
            out = tagger.tag(df, lus, types)
            assert len(out) == len(lus)
            assert all(a.text == df.doc.text[a.start : a.end] for args in out for a in args)


def test_all_starts_in_one_batch_equals_gap_by_gap(taggers, nlp) -> None:
    """A few instructions (all passes in one batch) get exactly the splits and labels of gap-by-gap batches."""
    from decomplex_bt.nlu.tagging import TaggingInput

    tagger = taggers["max_joint"]
    rng = random.Random(11)
    texts = [
        "Go to the kitchen, open the fridge, take the milk and bring it to me.",
        "If the window in the study is open, close it; otherwise water the plants and turn on the radio.",
        "Find my glasses and put them on the desk next to the lamp.",
    ]
    inputs = []
    for text in texts:
        df = doc_features(nlp(text))
        for _ in range(4):
            lus = sorted(rng.sample(range(len(df.doc)), rng.randint(0, 5)))
            inputs.append(TaggingInput(df, lus, [rng.choice(["motion", "opening", "taking", "bringing"]) for _ in lus]))
    assert len(inputs) >= ArgumentTagger.ALL_STARTS_BELOW  # the whole batch goes gap by gap
    by_gaps = tagger.tag_batch(inputs)
    # fewer than ALL_STARTS_BELOW at a time: all passes in one batch
    one_batch = [tagger.tag_batch([one])[0] for one in inputs]
    assert one_batch == by_gaps


def test_no_argument_opens_with_a_clitic(nlp) -> None:
    df = doc_features(nlp("check if there's milk in the fridge"))
    s = df.words.index("'s")
    labels = ["O"] * len(df.words)
    labels[s], labels[s + 1] = "B-theme", "I-theme"
    (theme,) = arguments_from_labels(df, labels)
    assert (theme.role, theme.text) == ("theme", "milk")
