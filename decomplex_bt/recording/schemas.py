"""JSON Schemas of the recorded channels, chosen by topic.

Every channel of a recording is JSON-encoded with a JSON Schema (MCAP schema
encoding ``jsonschema``). Log lines use the exact name ``foxglove.Log``
(Foxglove recognises well-known schemas only by exact name) with its fields;
the project's own channels are named ``decomplex_bt.<Kind>``.
"""

from __future__ import annotations

import re
from typing import Any

_TIME = {
    "type": "object",
    "properties": {"sec": {"type": "integer", "minimum": 0}, "nsec": {"type": "integer", "minimum": 0}},
    "required": ["sec", "nsec"],
}

FOXGLOVE_LOG: dict[str, Any] = {
    "title": "foxglove.Log",
    "description": "A log message",
    "type": "object",
    "properties": {
        "timestamp": _TIME,
        "level": {"type": "integer", "description": "0 unknown, 1 debug, 2 info, 3 warning, 4 error, 5 fatal",
                  "enum": [0, 1, 2, 3, 4, 5]},
        "message": {"type": "string"},
        "name": {"type": "string"},
        "file": {"type": "string"},
        "line": {"type": "integer", "minimum": 0},
    },
    "required": ["timestamp", "level", "message", "name", "file", "line"],
}


def _object(title: str, description: str, properties: dict[str, Any] | None = None,
            required: list[str] | None = None) -> dict[str, Any]:
    schema: dict[str, Any] = {"title": title, "description": description, "type": "object",
                              "properties": properties or {}}
    if required:
        schema["required"] = required
    return schema


_STR = {"type": "string"}
_LIST = {"type": "array"}
_OBJ = {"type": "object"}
_NUM = {"type": "number"}

# (topic pattern after "decomplex/<robot>/", schema name, schema)
_CHANNELS: list[tuple[re.Pattern[str], dict[str, Any]]] = [
    (re.compile(r"instruction$"), _object("decomplex_bt.Instruction", "An instruction as received",
                                          {"id": _STR, "text": _STR}, ["text"])),
    (re.compile(r"interpretation$"), _object("decomplex_bt.Interpretation", "The Interpretation JSON (docs/interpretation.md)",
                                             {"instruction": _STR, "tasks": _LIST, "graph": _LIST},
                                             ["instruction", "tasks", "graph"])),
    (re.compile(r"graph$"), _object("decomplex_bt.ControlFlowGraph", "The control flow graph", {"graph": _LIST})),
    (re.compile(r"plan$"), _object("decomplex_bt.ExecutionPlan", "Tasks with their grounded action sequences",
                                   {"instruction": _STR, "world": _STR, "nodes": _LIST})),
    (re.compile(r"bt/tree$"), _object("decomplex_bt.BehaviourTree", "The behaviour tree's structure")),
    (re.compile(r"bt/snapshot$"), _object("decomplex_bt.TreeSnapshot",
                                          "Every node's status after a tick that changed something")),
    (re.compile(r"world/skill/[^/]+/request$"), _object("decomplex_bt.SkillRequest", "A skill request to the world",
                                                        {"request_id": _STR, "args": _LIST})),
    (re.compile(r"world/skill/[^/]+/reply$"), _object("decomplex_bt.SkillReply", "The world's reply to a skill request",
                                                      {"request_id": _STR, "result": _STR, "message": _STR,
                                                       "sim_time": _NUM})),
    (re.compile(r"world/state$"), _object("decomplex_bt.WorldState",
                                          "Robot pose, object poses, container and appliance states",
                                          {"sim_time": _NUM, "robot": _OBJ, "objects": _OBJ, "places": _OBJ})),
    (re.compile(r"status/[^/]+$"), _object("decomplex_bt.InstructionStatus", "Progress of one instruction",
                                           {"id": _STR, "state": _STR}, ["state"])),
    (re.compile(r"question/[^/]+$"), _object("decomplex_bt.Question", "A question the robot asks",
                                             {"text": _STR, "candidates": _LIST})),
    (re.compile(r"answer/[^/]+$"), _object("decomplex_bt.Answer", "The answer to a question", {"answer": _STR})),
    (re.compile(r"(^|/)log$"), FOXGLOVE_LOG),
]

GENERIC = _object("decomplex_bt.Event", "A recorded event")


def schema_for(topic: str) -> dict[str, Any]:
    """The JSON Schema of the channel for ``topic`` (a generic object schema if none matches)."""
    for pattern, schema in _CHANNELS:
        if pattern.search(topic):
            return schema
    return GENERIC


def log_message(message: str, *, level: int = 2, name: str = "decomplex_bt", time_ns: int,
                file: str = "", line: int = 0) -> dict[str, Any]:
    """A ``foxglove.Log``-shaped dict (levels: 1 debug, 2 info, 3 warning, 4 error, 5 fatal)."""
    return {
        "timestamp": {"sec": time_ns // 1_000_000_000, "nsec": time_ns % 1_000_000_000},
        "level": level,
        "message": message,
        "name": name,
        "file": file,
        "line": line,
    }
