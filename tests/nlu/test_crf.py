"""The numpy CRF engine against CRFsuite itself, on the shipped models and real instructions.

The task and dependency stages tag batches with :meth:`CRFModel.tag_numpy`;
its labels must be CRFsuite's and its marginals CRFsuite's to rounding, one
sequence at a time as well as in a batch.
"""

from __future__ import annotations

import random

import numpy as np
import pycrfsuite
import pytest

from decomplex_bt.corpus import load_examples
from decomplex_bt.nlu.argument_features import base_items
from decomplex_bt.nlu.crf import CRFModel, Prefixes, train_crf
from decomplex_bt.nlu.dependency_features import dependency_items
from decomplex_bt.nlu.dependency_tagger import DependencyTagger
from decomplex_bt.nlu.interpreter import Interpreter
from decomplex_bt.nlu.tagging import lexical_unit_tokens
from decomplex_bt.nlu.task_features import task_items
from decomplex_bt.nlu.variants import DEPENDENCY_MODELS

MARGINAL_TOLERANCE = 1e-9


@pytest.fixture(scope="module")
def real(interpreter: Interpreter):
    """The features of the dev instructions and their gold tasks (the texts the benchmark times)."""
    examples = [ex for ex in load_examples("dev") if ex.text.strip()]
    dfs = [interpreter.features(doc) for doc in interpreter.nlp.pipe([ex.text for ex in examples])]
    return dfs, [ex.tasks for ex in examples]


def _assert_same_as_crfsuite(model: CRFModel, xseqs: list) -> None:
    expected = [model.tag(x) for x in xseqs]
    for found in (model.tag_numpy(xseqs), [model.tag_numpy([x])[0] for x in xseqs]):
        assert len(found) == len(expected)
        for (labels, marginals), (want_labels, want_marginals) in zip(found, expected):
            assert labels == want_labels
            assert marginals == pytest.approx(want_marginals, abs=MARGINAL_TOLERANCE, rel=0)


def test_task_model_agrees_with_crfsuite(interpreter, real) -> None:
    dfs, _ = real
    xseqs = [task_items(df) for df in dfs]
    assert sum(map(len, xseqs)) > 1000
    _assert_same_as_crfsuite(interpreter.task_tagger.model, xseqs)


@pytest.mark.parametrize("variant", DEPENDENCY_MODELS)
def test_dependency_models_agree_with_crfsuite(variant, real) -> None:
    from decomplex_bt.nlu.model_files import DEFAULT_MODELS_DIR

    tagger = DependencyTagger.load(DEFAULT_MODELS_DIR, variant)
    dfs, tasks = real
    xseqs = [
        dependency_items(df, lexical_unit_tokens(df, ts), [t.type for t in ts], with_type=variant == "full")
        for df, ts in zip(dfs, tasks)
        if ts
    ]
    assert len(xseqs) > 100 and any(len(x) > 2 for x in xseqs)
    _assert_same_as_crfsuite(tagger.model, xseqs)


def test_empty_sequences_keep_their_place(interpreter, real) -> None:
    model = interpreter.task_tagger.model
    dfs, _ = real
    x = task_items(dfs[0])
    assert model.tag_numpy([]) == []
    assert model.tag_numpy([[], []]) == [([], []), ([], [])]
    both = model.tag_numpy([[], x, []])
    assert both[0] == both[2] == ([], [])
    assert both[1] == model.tag_numpy([x])[0]


def test_the_batch_switches_engine_at_its_size(interpreter, real, monkeypatch) -> None:
    model = interpreter.task_tagger.model
    dfs, _ = real
    xseqs = [task_items(df) for df in dfs[: model.NUMPY_FROM]]
    calls = []
    monkeypatch.setattr(model, "tag_numpy", lambda xs: calls.append(len(xs)) or [model.tag(x) for x in xs])
    model.tag_batch(xseqs[:-1])
    assert calls == []
    model.tag_batch(xseqs)
    assert calls == [len(xseqs)]


def test_weights_are_the_files_not_the_rounded_dump(interpreter) -> None:
    """Tagger.info() parses CRFsuite's text dump (six decimals); the weights read from the file round to it."""
    model = interpreter.task_tagger.model
    tagger = pycrfsuite.Tagger()
    tagger.open(str(model.path))  # CRFsuite's own reading of the same file
    try:
        info = tagger.info()
    finally:
        tagger.close()
    # the label ids of the dump are strings: "10" sorts before "2"
    assert list(model.labels) == sorted(info.labels, key=lambda label: int(info.labels[label]))
    e = {a: model.emissions([[a]])[0] for a, _ in info.state_features}
    dumped = np.array([e[a][model.label_index[y]] for a, y in info.state_features])
    assert np.abs(dumped - np.array(list(info.state_features.values()))).max() <= 5e-7
    assert any(round(w, 6) != w for w in e[next(iter(e))])  # not the rounded numbers
    for (src, dst), w in info.transitions.items():
        assert model.transition[model.label_index[src], model.label_index[dst]] == pytest.approx(w, abs=5e-7)


@pytest.fixture(scope="module")
def toy(tmp_path_factory):
    """A small CRF whose transitions only exist between labels seen next to each other."""
    rng = random.Random(3)
    xs, ys = [], []
    for _ in range(120):
        x = [[f"w={rng.randint(0, 9)}"] for _ in range(rng.randint(1, 7))]
        ys.append(["A" if int(i[0][2:]) < 3 else ("B" if int(i[0][2:]) < 6 else "C") for i in x])
        xs.append(x)
    path = tmp_path_factory.mktemp("crf") / "toy.crfsuite"
    train_crf(xs, ys, path, {"c2": 0.1, "max_iterations": 50})
    return CRFModel.load(path), xs


def test_ties_go_to_the_first_label_as_in_crfsuite(toy) -> None:
    model, xs = toy
    # unknown attributes score zero for every label: a lone item ties all of them
    ties = [[["never-seen"]], [["never-seen"], ["unknown-too"]], [["w=1"], ["never-seen"]], *xs[:30]]
    expected = [model.tag(x) for x in ties]
    assert expected[0][0] == [model.labels[0]]
    assert [labels for labels, _ in model.tag_numpy(ties)] == [labels for labels, _ in expected]


def test_batch_paths_are_each_passs_own_first_label_on_ties(toy, tmp_path) -> None:
    # A model trained on single items has no transition weights, and unknown attributes (and empty
    # items) score zero for every label: every such item ties all labels, wherever it stands.
    # Passes of different lengths run side by side in one batch; each must get its own path,
    # the first label on ties, as CRFsuite's.
    _, xs = toy
    singles = [[item] for x in xs for item in x]
    path = tmp_path / "no_transitions.crfsuite"
    digit = [int(x[0][0][2:]) for x in singles]  # each item is one attribute "w=<digit>"
    train_crf(singles, [["A" if d < 3 else ("B" if d < 6 else "C")] for d in digit],
              path, {"c2": 0.1, "max_iterations": 50})
    model = CRFModel.load(path)
    assert not model.transition.any()
    rng = random.Random(5)
    vocab = [["never-seen"], ["unknown-too"], [], ["w=1"], ["w=4"], ["w=8"]]
    batch = [[rng.choice(vocab) for _ in range(n)] for n in (4, 1, 7, 3, 3, 12, 2, 1)] + list(xs[:10])
    alone = [[model.labels[y] for y in model.viterbi(model.emissions(x))[0]] for x in batch]
    first = model.labels[0]
    assert all(labels[t] == first for x, labels in zip(batch, alone) for t, item in enumerate(x)
               if not set(item) - {"never-seen", "unknown-too"})
    assert [labels for labels, _ in model.tag_numpy(batch)] == alone
    assert alone == [model.tag(x)[0] for x in batch]  # CRFsuite's own choice on ties
    assert Prefixes(np.zeros((3, 3)), np.zeros((3, 3))).path(3) == [0, 0, 0]


def test_toy_marginals_are_crfsuites(toy) -> None:
    model, xs = toy
    tagger = pycrfsuite.Tagger()
    tagger.open(str(model.path))
    try:
        for (labels, marginals), x in zip(model.tag_numpy(xs), xs):
            tagger.set(x)
            assert labels == tagger.tag()
            want = [tagger.marginal(y, t) for t, y in enumerate(labels)]
            assert marginals == pytest.approx(want, abs=MARGINAL_TOLERANCE, rel=0)
    finally:
        tagger.close()


def test_a_model_retrained_on_disk_keeps_its_weights(toy, tmp_path) -> None:
    """Both engines read the bytes loaded: a file trained anew meanwhile changes neither."""
    model, xs = toy
    path = tmp_path / "model.crfsuite"
    path.write_bytes(model.path.read_bytes())
    loaded = CRFModel.load(path)
    ys = [["A" if item[0] < "w=5" else "C" for item in x] for x in xs]  # other labels, other weights
    train_crf(xs, ys, path, {"c2": 0.1, "max_iterations": 20})
    assert loaded.tag_numpy(xs[:20]) == model.tag_numpy(xs[:20])
    assert [loaded.tag(x) for x in xs[:20]] == [model.tag(x) for x in xs[:20]]
    assert CRFModel.load(path).tag_numpy(xs[:20]) != model.tag_numpy(xs[:20])


def test_an_empty_item_scores_zero_wherever_it_stands(toy) -> None:
    model, _ = toy
    e = model.emissions([[], ["w=3"], [], [], ["w=3", "w=7"], []])
    assert np.array_equal(e[[0, 2, 3, 5]], np.zeros((4, len(model.labels))))
    assert np.array_equal(e[1], model.emissions([["w=3"]])[0])
    assert np.allclose(e[4], model.emissions([["w=3"]])[0] + model.emissions([["w=7"]])[0])
    assert model.emissions([[]]).shape == (1, len(model.labels)) and not model.emissions([[]]).any()


def test_a_large_call_scores_as_many_small_ones(interpreter, real) -> None:
    """A batch's items scored in one call get the scores each has alone (an empty one at the end too)."""
    dfs, _ = real
    model = interpreter.argument_tagger.model
    items = [item for df in dfs for item in base_items(df)] + [[]]
    small = np.vstack([model.emissions([item]) for item in items])
    assert np.allclose(model.emissions(items), small, rtol=0, atol=1e-12)
    assert not model.emissions(items)[-1].any()
