"""The shipped corpus (data/corpus.jsonl): it validates completely and covers what the models must learn.

The coverage minimums are the project's targets; while the hand writers are
still writing, the count test may fail - that is expected, not to be weakened.
"""

from __future__ import annotations

import json

import pytest

from decomplex_bt.contract.interpretation import CORE_ROLES, DEPENDENCY_LABELS, TASK_TYPES
from decomplex_bt.corpus import CORPUS_FILE, SPLITS, load_examples, split_of
from decomplex_bt.corpus.composition import same_wording
from decomplex_bt.corpus.stats import PHENOMENA, corpus_stats
from decomplex_bt.corpus.validate import validate_corpus


@pytest.fixture(scope="module")
def corpus():
    return load_examples()


@pytest.fixture(scope="module")
def stats(corpus):
    return corpus_stats(corpus)


def test_shipped_corpus_validates_completely(corpus, nlp):
    problems = validate_corpus(corpus, nlp)
    assert problems == [], "\n".join(problems[:30])


def test_file_is_sorted_by_id_with_the_split_of_each_id():
    lines = CORPUS_FILE.read_text(encoding="utf-8").splitlines()
    ids = [json.loads(line)["id"] for line in lines]
    assert ids == sorted(ids)
    for line in lines:
        d = json.loads(line)
        assert d["split"] == split_of(d["id"])


def test_no_wording_appears_twice(corpus):
    seen: dict[str, str] = {}
    for ex in corpus:
        key = same_wording(ex.text)
        assert key not in seen, f"{ex.id} repeats {seen[key]}"
        seen[key] = ex.id


def test_coverage_minimums(stats):
    assert stats["size"]["single"] >= 400
    assert stats["size"]["complex"] >= 400
    assert stats["source"]["hand"] >= 300
    assert stats["size"]["longer"] == 0


def test_every_label_is_present(stats):
    assert {t for t in TASK_TYPES if stats["task_type"][t] == 0} == set()
    assert {r for r in CORE_ROLES if stats["role"][r] == 0} == set()
    assert {d for d in DEPENDENCY_LABELS if stats["dependency"][d] == 0} == set()


def test_every_phenomenon_is_present(stats):
    assert {p for p in PHENOMENA if stats["phenomenon"][p] == 0} == set()


def test_every_split_is_non_empty_for_each_source(stats):
    for split in SPLITS:
        assert stats["split"][split] > 0
        for source in ("hand", "generated"):
            assert stats["source_split"][f"{source}/{split}"] > 0, f"{source}/{split}"
