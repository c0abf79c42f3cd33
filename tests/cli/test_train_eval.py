"""``decomplex-bt train`` and ``decomplex-bt eval`` on a small corpus in a temporary directory."""

from __future__ import annotations

import json

import pytest

from decomplex_bt.cli import main
from decomplex_bt.corpus import blind_sets, load_blind_part, load_blind_set, load_examples, load_training_examples
from decomplex_bt.corpus.huric import write_hrc_file
from decomplex_bt.nlu.model_files import MANIFEST_FILE, model_files


@pytest.fixture(scope="module")
def small_corpus(tmp_path_factory):
    """Twenty examples of the shipped corpus (every split, so each split has a few) as a JSONL file."""
    examples = load_examples()
    picked = []
    for split in ("train", "dev", "test"):
        picked += [e for e in examples if e.split == split and e.tasks][:7]
    path = tmp_path_factory.mktemp("corpus") / "small.jsonl"
    path.write_text("".join(json.dumps(e.to_dict()) + "\n" for e in picked), encoding="utf-8")
    return path, picked


@pytest.fixture(scope="module")
def models(small_corpus, tmp_path_factory):
    path, _ = small_corpus
    out = tmp_path_factory.mktemp("models")
    assert main(["train", "--corpus", str(path), "--output", str(out)]) == 0
    return out


def test_train_writes_models_and_reports_seconds(models, small_corpus, capsys) -> None:
    _, picked = small_corpus
    for name in model_files():
        assert (models / name).is_file()
    manifest = json.loads((models / MANIFEST_FILE).read_text())
    assert manifest["examples"] == sum(e.split == "train" for e in picked)
    path, _ = small_corpus
    main(["train", "--corpus", str(path), "--output", str(models)])
    out = capsys.readouterr().out
    assert out.startswith("trained 6 models on 7 examples") and out.rstrip().endswith(" s")


def test_eval_json_has_every_table(models, small_corpus, capsys) -> None:
    path, _ = small_corpus
    capsys.readouterr()
    assert main(["eval", "--corpus", str(path), "--split", "dev", "--models", str(models), "--json"]) == 0
    results = json.loads(capsys.readouterr().out)
    assert results["examples"] == 7 and results["data"] == "dev split"
    assert set(results["arguments"]) == {"none", "naive", "max_joint"}
    assert set(results["graph"]["full"]) == {"merge", "no_merge"}


def test_eval_on_every_example_of_a_corpus_file(models, small_corpus, capsys) -> None:
    path, picked = small_corpus
    capsys.readouterr()
    assert main(["eval", "--corpus", str(path), "--split", "all", "--models", str(models), "--json"]) == 0
    results = json.loads(capsys.readouterr().out)
    assert results["examples"] == len(picked) and results["data"] == "all split"
    assert "phenomena" in results


def test_the_shipped_blind_sets_are_listed() -> None:
    assert "stranger" in blind_sets()
    assert len(load_blind_set("stranger")) == 330


def test_only_the_train_part_of_a_blind_set_is_trained_on() -> None:
    train, heldout = load_blind_part("stranger", "train"), load_blind_part("stranger", "heldout")
    assert len(train) + len(heldout) == 330 and {e.split for e in heldout} == {"dev", "test"}
    pool = {e.id for e in load_training_examples()}
    assert {e.id for e in train} <= pool and not {e.id for e in heldout} & pool
    assert not {e.id for e in load_examples("dev") + load_examples("test")} & pool


def test_eval_scores_the_never_trained_part_of_a_blind_set(models, capsys) -> None:
    capsys.readouterr()
    assert main(["eval", "--blind", "stranger", "--split", "heldout", "--models", str(models), "--json"]) == 0
    results = json.loads(capsys.readouterr().out)
    assert results["examples"] == len(load_blind_part("stranger", "heldout"))
    assert results["data"] == "blind set stranger, heldout part"


def test_eval_tables_are_printed(models, small_corpus, capsys) -> None:
    path, _ = small_corpus
    capsys.readouterr()
    assert main(["eval", "--corpus", str(path), "--split", "train", "--models", str(models)]) == 0
    out = capsys.readouterr().out
    assert "Task identification (train split)" in out and "Dependency resolution" in out


def test_train_and_eval_on_huric_files(small_corpus, tmp_path, capsys) -> None:
    _, picked = small_corpus
    hrc = tmp_path / "hrc"
    hrc.mkdir()
    for ex in picked:
        write_hrc_file(ex, hrc / f"{ex.id}.hrc")
    out = tmp_path / "models"
    assert main(["train", "--hrc", str(hrc), "--hrc-only", "--output", str(out)]) == 0
    assert json.loads((out / MANIFEST_FILE).read_text())["examples"] == len(picked)
    capsys.readouterr()
    assert main(["eval", "--hrc", str(hrc), "--models", str(out), "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["examples"] == len(picked)


@pytest.mark.parametrize(
    "argv",
    [
        ["train", "--hrc-only"],
        ["train", "--corpus", "/nonexistent/corpus.jsonl"],
        ["eval", "--corpus", "/nonexistent/corpus.jsonl"],
        ["eval", "--models", "/nonexistent/models", "--split", "dev"],
        ["eval", "--blind", "nobody_wrote_this"],
        ["eval", "--split", "heldout"],
    ],
)
def test_errors_are_one_line(argv, capsys) -> None:
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err
