"""The model variants the paper compares, named once for the library and the command line.

Kept apart from the taggers so that listing them (``--association``,
``--dependency-model``) does not load spaCy.
"""

from __future__ import annotations

from decomplex_bt.contract.errors import InputError

#: argument association: none (no task-association feature), naive (nearest task's
#: clause), max_joint (the seed's choice by maximum joint probability)
ASSOCIATIONS: tuple[str, ...] = ("none", "naive", "max_joint")

#: dependency CRF: full (with task types) or tf (the paper's "-TF", without them)
DEPENDENCY_MODELS: tuple[str, ...] = ("full", "tf")


def check_association(association: str) -> str:
    """``association`` itself, or InputError naming the choices."""
    return _one_of(association, ASSOCIATIONS, "association")


def check_variant(variant: str) -> str:
    """``variant`` (a dependency model) itself, or InputError naming the choices."""
    return _one_of(variant, DEPENDENCY_MODELS, "dependency model")


def _one_of(value: str, choices: tuple[str, ...], what: str) -> str:
    if value not in choices:
        raise InputError(f"unknown {what} {value!r}; choose one of {', '.join(choices)}")
    return value
