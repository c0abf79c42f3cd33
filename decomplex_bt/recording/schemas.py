"""JSON Schemas of the recorded channels, chosen by topic.

Every channel of a recording is JSON-encoded with a JSON Schema (MCAP schema
encoding ``jsonschema``). Log lines, the 3D scene and the robot's frame use
the exact names ``foxglove.Log``, ``foxglove.SceneUpdate`` and
``foxglove.FrameTransform`` (Foxglove recognises well-known schemas only by
exact name) with Foxglove's fields; the project's own channels are named
``decomplex_bt.<Kind>``.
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


_NUMBER = {"type": "number"}


def _struct(title: str, fields: dict[str, Any]) -> dict[str, Any]:
    return {"title": title, "type": "object", "properties": fields}


_VECTOR3 = _struct("foxglove.Vector3", {"x": _NUMBER, "y": _NUMBER, "z": _NUMBER})
_QUATERNION = _struct("foxglove.Quaternion", {"x": _NUMBER, "y": _NUMBER, "z": _NUMBER, "w": _NUMBER})
_POINT3 = _struct("foxglove.Point3", {"x": _NUMBER, "y": _NUMBER, "z": _NUMBER})
_COLOR = _struct("foxglove.Color", {"r": _NUMBER, "g": _NUMBER, "b": _NUMBER, "a": _NUMBER})
_POSE = _struct("foxglove.Pose", {"position": _VECTOR3, "orientation": _QUATERNION})
_BOOL, _TEXT, _INT = {"type": "boolean"}, {"type": "string"}, {"type": "integer"}


def _array(item: dict[str, Any]) -> dict[str, Any]:
    return {"type": "array", "items": item}


_PRIMITIVES: dict[str, dict[str, Any]] = {
    "arrows": _struct("foxglove.ArrowPrimitive", {"pose": _POSE, "shaft_length": _NUMBER, "shaft_diameter": _NUMBER,
                                                  "head_length": _NUMBER, "head_diameter": _NUMBER, "color": _COLOR}),
    "cubes": _struct("foxglove.CubePrimitive", {"pose": _POSE, "size": _VECTOR3, "color": _COLOR}),
    "spheres": _struct("foxglove.SpherePrimitive", {"pose": _POSE, "size": _VECTOR3, "color": _COLOR}),
    "cylinders": _struct("foxglove.CylinderPrimitive", {"pose": _POSE, "size": _VECTOR3, "bottom_scale": _NUMBER,
                                                        "top_scale": _NUMBER, "color": _COLOR}),
    "lines": _struct("foxglove.LinePrimitive", {"type": {"type": "integer", "enum": [0, 1, 2]}, "pose": _POSE,
                                                "thickness": _NUMBER, "scale_invariant": _BOOL,
                                                "points": _array(_POINT3), "color": _COLOR, "colors": _array(_COLOR),
                                                "indices": _array(_INT)}),
    "triangles": _struct("foxglove.TriangleListPrimitive", {"pose": _POSE, "points": _array(_POINT3), "color": _COLOR,
                                                            "colors": _array(_COLOR), "indices": _array(_INT)}),
    "texts": _struct("foxglove.TextPrimitive", {"pose": _POSE, "billboard": _BOOL, "font_size": _NUMBER,
                                                "scale_invariant": _BOOL, "color": _COLOR, "text": _TEXT}),
    "models": _struct("foxglove.ModelPrimitive", {"pose": _POSE, "scale": _VECTOR3, "color": _COLOR,
                                                  "override_color": _BOOL, "url": _TEXT, "media_type": _TEXT,
                                                  "data": {"type": "string", "contentEncoding": "base64"}}),
}

FOXGLOVE_SCENE_UPDATE: dict[str, Any] = {
    "title": "foxglove.SceneUpdate",
    "description": "An update to the entities displayed in a 3D scene",
    "type": "object",
    "properties": {
        "deletions": _array(_struct("foxglove.SceneEntityDeletion", {
            "timestamp": _TIME, "type": {"type": "integer", "enum": [0, 1], "description": "0 matching id, 1 all"},
            "id": _TEXT})),
        "entities": _array(_struct("foxglove.SceneEntity", {
            "timestamp": _TIME, "frame_id": _TEXT, "id": _TEXT, "lifetime": _TIME, "frame_locked": _BOOL,
            "metadata": _array(_struct("foxglove.KeyValuePair", {"key": _TEXT, "value": _TEXT})),
            **{name: _array(schema) for name, schema in _PRIMITIVES.items()}})),
    },
}
"""Foxglove's 3D scene message (its fields as the Foxglove SDK defines them; every entity lists every primitive kind)."""

FOXGLOVE_FRAME_TRANSFORM: dict[str, Any] = {
    "title": "foxglove.FrameTransform",
    "description": "A transform between two reference frames in 3D space",
    "type": "object",
    "properties": {"timestamp": _TIME, "parent_frame_id": _TEXT, "child_frame_id": _TEXT,
                   "translation": _VECTOR3, "rotation": _QUATERNION},
}
"""Foxglove's frame transform: where a child frame (the robot) is in its parent (the world)."""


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
    (re.compile(r"scene/[^/]+$"), FOXGLOVE_SCENE_UPDATE),
    (re.compile(r"(^|/)tf$"), FOXGLOVE_FRAME_TRANSFORM),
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
        "timestamp": timestamp(time_ns),
        "level": level,
        "message": message,
        "name": name,
        "file": file,
        "line": line,
    }


def timestamp(time_ns: int) -> dict[str, int]:
    """A Foxglove time ``{sec, nsec}`` from nanoseconds since the epoch."""
    return {"sec": time_ns // 1_000_000_000, "nsec": time_ns % 1_000_000_000}
