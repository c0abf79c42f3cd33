"""Inference stands apart from training, and the language package apart from the corpus.

Each program runs in a fresh interpreter and lists what it imported: the
interpreter loads neither the corpus nor the trainer; the trainer and the
evaluation read annotated instructions without importing the corpus package
(the corpus tools import the language package's spaCy loader, not the reverse).
"""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

CORPUS = "decomplex_bt.corpus"
OFFLINE = ("decomplex_bt.nlu.training", "decomplex_bt.nlu.evaluation")

INFERENCE = {
    "import the interpreter": "import decomplex_bt.nlu.interpreter",
    "interpret one instruction": (
        "import decomplex_bt\n"
        "interp = decomplex_bt.Interpreter.load().interpret('Bring me the cup if it is on the table.')\n"
        "assert interp.tasks, 'the shipped models found no task'"
    ),
}


def _modules_after(program: str) -> list[str]:
    """The names in ``sys.modules`` after ``program`` ran in a fresh interpreter."""
    code = program + "\nimport json, sys\nprint(json.dumps(sorted(sys.modules)))"
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout.splitlines()[-1])


@pytest.mark.parametrize("program", INFERENCE.values(), ids=list(INFERENCE))
def test_inference_loads_no_corpus_and_no_trainer(program: str) -> None:
    modules = _modules_after(program)
    assert "decomplex_bt.nlu.interpreter" in modules  # the program did load the pipeline
    loaded = [m for m in modules if m.startswith((CORPUS, *OFFLINE))]
    assert loaded == [], f"inference imported {loaded}"


def test_training_and_evaluation_import_no_corpus() -> None:
    modules = _modules_after("import " + ", ".join(OFFLINE))
    assert set(OFFLINE) <= set(modules)
    assert [m for m in modules if m.startswith(CORPUS)] == []


def test_the_corpus_tools_parse_with_the_language_package() -> None:
    """The listing does show the corpus when it is imported (the checks above can fail)."""
    modules = _modules_after("import decomplex_bt.corpus.build")
    assert CORPUS in modules and "decomplex_bt.nlu.language" in modules
