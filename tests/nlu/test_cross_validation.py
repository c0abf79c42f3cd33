"""Cross-validation of training configurations: folds fixed by id, only the examples given, a choice by the mean."""

from __future__ import annotations

from collections import Counter

from decomplex_bt.corpus import load_examples
from decomplex_bt.nlu.cross_validation import (
    CRITERION,
    QUICK_CRITERION,
    Configuration,
    best,
    cross_validate,
    fold_of,
)


def test_folds_follow_the_id_alone_and_are_about_even():
    ids = [e.id for e in load_examples("train")]
    assert [fold_of(i, 3) for i in ids] == [fold_of(i, 3) for i in ids]
    sizes = Counter(fold_of(i, 3) for i in ids)
    assert set(sizes) == {0, 1, 2} and max(sizes.values()) < 1.2 * min(sizes.values())


def test_cross_validation_trains_on_the_other_folds_and_scores_the_held_out_one():
    examples = load_examples("train")[:36]
    lines: list[str] = []
    means = cross_validate(examples, [Configuration("off"), Configuration("copies 1", 1.0)], folds=2, progress=lines.append)
    assert set(means) == {"off", "copies 1"}
    for figures in means.values():
        assert all(0.0 <= figures[name] <= 1.0 for name in (*CRITERION, "oer"))
        assert abs(figures["score"] - sum(figures[n] for n in CRITERION) / len(CRITERION)) < 1e-3  # the mean of the four
    assert sum("fold" in line for line in lines) == 4 and any("copies" in line and "+ 0 copies" not in line for line in lines)
    assert best(means) in means
    assert best({"a": {"score": 0.5}, "b": {"score": 0.7}}) == "b"


def test_the_quick_comparison_trains_and_scores_the_task_and_dependency_stages_alone():
    examples = load_examples("train")[:36]
    lines: list[str] = []
    means = cross_validate(examples, [Configuration("copies 0.5", 0.5)], folds=2, progress=lines.append, quick=True)
    figures = means["copies 0.5"]
    assert set(figures) == {*QUICK_CRITERION, "score"}
    assert all(0.0 < figures[name] <= 1.0 for name in QUICK_CRITERION)
    assert abs(figures["score"] - sum(figures[n] for n in QUICK_CRITERION) / 2) < 1e-3
    assert sum("fold" in line for line in lines) == 2
