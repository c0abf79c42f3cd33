"""The build: deterministic byte for byte, sorted, and it stops with every hand problem listed."""

from __future__ import annotations

from pathlib import Path

import pytest

from decomplex_bt.contract.errors import CorpusError
from decomplex_bt.corpus import CORPUS_FILE, load_examples
from decomplex_bt.corpus.build import compile_corpus, main, write_corpus


def test_writing_the_loaded_corpus_gives_back_the_shipped_bytes(tmp_path: Path):
    out = tmp_path / "again.jsonl"
    write_corpus(load_examples(), out)
    assert out.read_bytes() == CORPUS_FILE.read_bytes()


def test_an_unwritable_output_is_a_corpus_error(tmp_path: Path):
    blocker = tmp_path / "file"
    blocker.write_text("")
    with pytest.raises(CorpusError, match="cannot write the corpus"):
        write_corpus([], blocker / "corpus.jsonl")


@pytest.mark.slow
@pytest.mark.timeout(1200)  # two full builds: a deadline against a hang, generous for a loaded machine
def test_build_is_deterministic_and_sorted(tmp_path: Path, capsys):
    first, second = tmp_path / "a.jsonl", tmp_path / "b.jsonl"
    assert main(["--output", str(first)]) == 0
    assert main(["--output", str(second)]) == 0
    assert first.read_bytes() == second.read_bytes()
    ids = [e.id for e in load_examples(path=first)]
    assert ids == sorted(ids) and len(ids) == len(set(ids))
    assert "by source: generated 7" in capsys.readouterr().out


def test_build_lists_every_problem_of_the_hand_files(tmp_path: Path):
    (tmp_path / "x.yaml").write_text(
        '- id: x-1\n  text: "Open the door."\n  tasks:\n    - "opening Open q | theme=the door"\n'
        '- id: x-2\n  text: "Open the door."\n  tasks:\n    - "opening Open s | theme=the window"\n'
    )
    with pytest.raises(CorpusError) as info:
        compile_corpus(hand_dir=tmp_path)
    message = str(info.value)
    assert "2 problems" in message and "x-1: task 1: unknown dependency 'q'" in message and "x-2:" in message


@pytest.mark.slow
def test_shipped_file_is_what_the_build_writes_now(tmp_path: Path):
    fresh = tmp_path / "corpus.jsonl"
    assert main(["--output", str(fresh)]) == 0
    assert fresh.read_bytes() == CORPUS_FILE.read_bytes(), "rebuild: python -m decomplex_bt.corpus.build"
