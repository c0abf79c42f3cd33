"""Where the trained models live: the shipped directory and the file name of every model.

Read by the taggers when they load a model and by the trainer when it writes
one, so the two agree on the names; it imports neither spaCy nor CRFsuite
(the command line lists the files without loading them).
"""

from __future__ import annotations

from pathlib import Path

from decomplex_bt.nlu.variants import ASSOCIATIONS, DEPENDENCY_MODELS

DEFAULT_MODELS_DIR = Path(__file__).resolve().parent.parent / "models"
"""The models shipped with the package (``decomplex_bt/models``)."""

MANIFEST_FILE = "manifest.json"
"""What the trainer writes beside the models: corpus hash, sizes, parameters, seconds."""

TASK_MODEL_FILE = "task.crfsuite"
"""The task CRF of stage 1."""


def argument_model_file(association: str) -> str:
    """File name of the argument model of one association variant."""
    return f"arguments_{association}.crfsuite"


def dependency_model_file(variant: str) -> str:
    """File name of the dependency model ``full`` or ``tf``."""
    return f"dependency_{variant}.crfsuite"


def model_files() -> list[str]:
    """Every model file the interpreter and the evaluation load, in training order."""
    return (
        [TASK_MODEL_FILE]
        + [argument_model_file(a) for a in ASSOCIATIONS]
        + [dependency_model_file(v) for v in DEPENDENCY_MODELS]
    )
