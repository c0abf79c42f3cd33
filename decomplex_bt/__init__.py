"""decomplex_bt: complex English instructions to behaviour trees for a home robot.

The pipeline (each stage its own subpackage): :mod:`decomplex_bt.nlu`
(tasks, arguments, co-reference, dependencies), :mod:`decomplex_bt.graph`
(control flow graph), :mod:`decomplex_bt.planning` (grounding and PDDL
planning), :mod:`decomplex_bt.bt` (behaviour trees and their execution),
:mod:`decomplex_bt.world` (world model and PyBullet simulation),
:mod:`decomplex_bt.transport` (Zenoh), :mod:`decomplex_bt.skillserver` (serving
a robot's skills over Zenoh: the SDK, and the PyBullet world served with it) and
:mod:`decomplex_bt.recording` (MCAP).
"""

from __future__ import annotations

from typing import Any

__version__ = "0.1.0"

__all__ = ["Interpretation", "Interpreter", "__version__"]


def __getattr__(name: str) -> Any:
    # Imported lazily: loading spaCy costs about a second and most commands
    # (inspect, send, world) never need it.
    if name == "Interpreter":
        from decomplex_bt.nlu.interpreter import Interpreter

        return Interpreter
    if name == "Interpretation":
        from decomplex_bt.contract.interpretation import Interpretation

        return Interpretation
    raise AttributeError(name)
