"""Fixtures of these tests: the spaCy pipeline, from the one loader the package uses."""

from __future__ import annotations

import pytest
from spacy.language import Language

from decomplex_bt.nlu.language import load_language


@pytest.fixture(scope="session")
def nlp() -> Language:
    """The pipeline the interpreter parses with (loaded once)."""
    return load_language()
