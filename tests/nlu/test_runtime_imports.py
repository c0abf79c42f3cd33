"""Inference stands apart from training: interpreting imports neither the corpus nor the trainer."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

# modules only the offline tools (training, evaluation, the corpus build) may load
TRAINING_SIDE = ("decomplex_bt.corpus", "decomplex_bt.nlu.training", "decomplex_bt.nlu.evaluation")

PROGRAMS = {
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


@pytest.mark.parametrize("program", PROGRAMS.values(), ids=list(PROGRAMS))
def test_inference_loads_no_corpus_and_no_trainer(program: str) -> None:
    modules = _modules_after(program)
    assert "decomplex_bt.nlu.interpreter" in modules  # the program did load the pipeline
    loaded = [m for m in modules if m.startswith(TRAINING_SIDE)]
    assert loaded == [], f"inference imported {loaded}"


def test_the_trainer_does_load_the_corpus() -> None:
    """The check above can fail: importing the trainer shows up in the same listing."""
    modules = _modules_after("import decomplex_bt.nlu.training")
    assert "decomplex_bt.corpus" in modules and "decomplex_bt.nlu.training" in modules
