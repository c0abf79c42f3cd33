"""The model variants the paper compares, named once for the library and the command line.

Kept apart from the taggers so that listing them (``--association``,
``--dependency-model``) does not load spaCy.
"""

from __future__ import annotations

#: argument association: none (no task-association feature), naive (nearest task's
#: clause), max_joint (the seed's choice by maximum joint probability)
ASSOCIATIONS: tuple[str, ...] = ("none", "naive", "max_joint")

#: dependency CRF: full (with task types) or tf (the paper's "-TF", without them)
DEPENDENCY_MODELS: tuple[str, ...] = ("full", "tf")
