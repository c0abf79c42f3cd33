"""What a person wants to know about a recorded run, without reading code.

:func:`summarize` turns a :class:`~decomplex_bt.recording.reader.Recording`
into a :class:`RunSummary` (instruction, outcome, duration, tasks, actions
with results and times, which tasks reached their goal and why, questions,
channels); :func:`format_summary` prints
it; :func:`replay_tree` gives the behaviour tree's status over time as text;
:func:`plot_timeline` draws tasks and actions on a time axis.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from decomplex_bt.contract.errors import RecordingError
from decomplex_bt.contract.status import TERMINAL_STATES
from decomplex_bt.recording.progress import tree_lines
from decomplex_bt.recording.reader import Recording


@dataclass
class ActionRecord:
    """One skill call: when it was sent, when it ended, and how."""

    skill: str
    args: list[str]
    request_id: str
    start_s: float
    end_s: float | None = None
    result: str = "no reply"
    message: str = ""
    outcome: bool | None = None
    task: str | None = None
    sim_start_s: float | None = None
    sim_end_s: float | None = None


@dataclass
class RunSummary:
    """The facts of one recorded run."""

    path: Path
    complete: bool
    instruction: str = ""
    outcome: str = "unknown"
    error: str = ""
    duration_s: float = 0.0
    tasks: list[dict[str, Any]] = field(default_factory=list)
    actions: list[ActionRecord] = field(default_factory=list)
    questions: list[dict[str, Any]] = field(default_factory=list)
    failed_nodes: list[dict[str, str]] = field(default_factory=list)
    achieved: list[dict[str, Any]] = field(default_factory=list)  # the terminal status' ``tasks``
    channels: dict[str, int] = field(default_factory=dict)
    sim_time_s: float | None = None


def _skill_of(topic: str) -> str:
    # .../world/skill/<skill>/request
    parts = topic.split("/")
    return parts[-2] if len(parts) >= 2 else topic


def _failed_nodes(snapshot: dict[str, Any]) -> list[dict[str, str]]:
    """Deepest failed nodes of a tree snapshot: the ones whose failure is not only a child's."""
    nodes = snapshot.get("nodes", [])
    by_id = {n.get("id"): n for n in nodes}
    failed = []
    for node in nodes:
        if str(node.get("status", "")).upper() != "FAILURE":
            continue
        children = [by_id.get(c) for c in node.get("children", [])]
        if any(c and str(c.get("status", "")).upper() == "FAILURE" for c in children):
            continue
        failed.append({"name": str(node.get("name", "?")), "message": str(node.get("message", ""))})
    return failed


def summarize(recording: Recording) -> RunSummary:
    """Collect the summary of one recorded run."""
    t0 = recording.start_ns
    rel = lambda ns: (ns - t0) / 1e9  # noqa: E731 - seconds since the first message
    summary = RunSummary(path=recording.path, complete=recording.complete, channels=dict(recording.counts()))
    summary.duration_s = rel(recording.end_ns) if recording.messages else 0.0
    pending: dict[str, ActionRecord] = {}
    for msg in recording.messages:
        topic, data = msg.topic, msg.data
        if topic.endswith("/instruction") and not summary.instruction:
            summary.instruction = str(data.get("text", ""))
        elif topic.endswith("/interpretation"):
            summary.instruction = summary.instruction or str(data.get("instruction", ""))
            summary.tasks = [t for t in data.get("tasks", []) if isinstance(t, dict)]
        elif "/status/" in topic:
            state = str(data.get("state", ""))
            if state in TERMINAL_STATES:
                summary.outcome = state
                summary.error = str(data.get("error", "") or "")
                summary.achieved = [t for t in data.get("tasks", []) if isinstance(t, dict)]
        elif topic.endswith("/request") and "/world/skill/" in topic:
            action = ActionRecord(
                skill=_skill_of(topic),
                args=[str(a) for a in data.get("args", [])],
                request_id=str(data.get("request_id", "")),
                start_s=rel(msg.log_time_ns),
                task=data.get("task"),
            )
            summary.actions.append(action)
            pending[action.request_id] = action
        elif topic.endswith("/reply") and "/world/skill/" in topic:
            answered = pending.pop(str(data.get("request_id", "")), None)
            if answered is not None:
                answered.end_s = rel(msg.log_time_ns)
                answered.result = str(data.get("result", "?"))
                answered.message = str(data.get("message", "") or "")
                answered.outcome = data.get("outcome")
                if isinstance(data.get("sim_time"), (int, float)) and isinstance(data.get("duration_sim"), (int, float)):
                    answered.sim_end_s = float(data["sim_time"])
                    answered.sim_start_s = answered.sim_end_s - float(data["duration_sim"])
            if isinstance(data.get("sim_time"), (int, float)):
                summary.sim_time_s = float(data["sim_time"])
        elif "/question/" in topic or "/answer/" in topic:
            summary.questions.append({"kind": "question" if "/question/" in topic else "answer",
                                      "t": rel(msg.log_time_ns), **data})
    snapshots = recording.on("bt/snapshot")
    if snapshots:
        summary.failed_nodes = _failed_nodes(snapshots[-1].data)
    if summary.outcome == "unknown" and not recording.complete:
        summary.outcome = "interrupted (recording has no end)"
    return summary


def format_summary(summary: RunSummary) -> str:
    """A plain-text report of the run."""
    lines = [
        f"recording   {summary.path}{'' if summary.complete else '  (cut short: read without its summary)'}",
        f"instruction {summary.instruction!r}",
        f"outcome     {summary.outcome}" + (f": {summary.error}" if summary.error else ""),
        f"duration    {summary.duration_s:.2f} s wall" + (
            f", {summary.sim_time_s:.1f} s simulated" if summary.sim_time_s is not None else ""),
    ]
    if summary.tasks:
        lines.append("tasks")
        for t in summary.tasks:
            # .get throughout: a damaged recording may hold a task with a key cut or garbled
            args = ", ".join(f"{a.get('role', '?')}={a.get('resolved') or a.get('text', '?')}"
                             for a in t.get("arguments", []) if isinstance(a, dict))
            unit = t.get("lexical_unit")
            word = unit.get("text", "?") if isinstance(unit, dict) else "?"
            lines.append(f"  {t.get('id', '?')!s:<4} {t.get('type', '?')!s:<12} {word!r:<12} "
                         f"{t.get('dependency', '')!s:<19} {args}")
    if summary.actions:
        lines.append("actions")
        for a in summary.actions:
            end = f"{a.end_s:7.2f}" if a.end_s is not None else "      ?"
            outcome = "" if a.outcome is None else f" outcome={'yes' if a.outcome else 'no'}"
            why = f"  ({a.message})" if a.message and a.result != "success" else ""
            lines.append(f"  {a.start_s:7.2f} → {end} s  {a.skill}({', '.join(a.args)})  {a.result}{outcome}{why}")
    if summary.achieved:
        lines.append("achieved")
        for t in summary.achieved:
            mark = "yes" if t.get("achieved") else "NO "
            lines.append(f"  {t.get('task', '?'):<4} {mark} {t.get('description', '')}: {t.get('reason', '')}")
    if summary.failed_nodes:
        lines.append("failed")
        for node in summary.failed_nodes:
            lines.append(f"  {node['name']}" + (f": {node['message']}" if node["message"] else ""))
    if summary.questions:
        lines.append("questions")
        for q in summary.questions:
            text = q.get("text") or q.get("answer") or ""
            lines.append(f"  {q['t']:7.2f} s  {q['kind']}: {text}")
    lines.append("channels")
    for topic, count in sorted(summary.channels.items()):
        lines.append(f"  {count:6d}  {topic}")
    return "\n".join(lines)


def replay_tree(recording: Recording) -> str:
    """The behaviour tree's status after each recorded change, as indented text blocks."""
    snapshots = recording.on("bt/snapshot")
    if not snapshots:
        raise RecordingError(f"{recording.path} has no behaviour-tree snapshots")
    t0 = recording.start_ns
    blocks = []
    for msg in snapshots:
        lines = [f"--- t = {(msg.log_time_ns - t0) / 1e9:.2f} s", *tree_lines(msg.data.get("nodes", []))]
        blocks.append("\n".join(lines))
    return "\n".join(blocks)


def _save(fig: Any, path: str | Path, *, dpi: int) -> Path:
    """Lay out, write and close a matplotlib figure."""
    import matplotlib.pyplot as plt

    fig.tight_layout()
    out = Path(path)
    fig.savefig(out, dpi=dpi)
    plt.close(fig)
    return out


def plot_timeline(summary: RunSummary, path: str | Path) -> Path:
    """Draw the run's actions (and the tasks they serve) on a time axis into a PNG."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    if not summary.actions:
        raise RecordingError(f"{summary.path} has no actions to plot")
    colours = {"success": "#4caf50", "failure": "#e53935", "no reply": "#9e9e9e"}
    # The robot's own (simulated) time when every reply says it; the world runs
    # far faster than real time, so wall time would squeeze the picture flat.
    simulated = all(a.sim_start_s is not None for a in summary.actions)
    fig, ax = plt.subplots(figsize=(10, 0.45 * len(summary.actions) + 1.6))
    labels = []
    for i, a in enumerate(summary.actions):
        if simulated and a.sim_start_s is not None:
            start, end = a.sim_start_s, a.sim_end_s if a.sim_end_s is not None else a.sim_start_s
        else:
            start, end = a.start_s, a.end_s if a.end_s is not None else summary.duration_s
        ax.barh(i, max(end - start, 0.002 * (1 + 99 * simulated)), left=start, color=colours.get(a.result, "#2196f3"))
        mark = "" if a.outcome is None else (" ✓" if a.outcome else " ✗")
        labels.append(f"{a.task + ': ' if a.task else ''}{a.skill}({', '.join(a.args)}){mark}")
    ax.set_yticks(range(len(labels)), labels, fontsize=8)
    ax.invert_yaxis()
    ax.set_xlabel("simulated seconds (the robot's time)" if simulated else "seconds since the instruction (wall clock)")
    title = summary.instruction if len(summary.instruction) < 90 else summary.instruction[:87] + "..."
    ax.set_title(f"{title}\noutcome: {summary.outcome}", fontsize=9)
    return _save(fig, path, dpi=110)


def _latest(recording: Recording, suffix: str, until_ns: int) -> dict[str, Any] | None:
    found = [m for m in recording.on(suffix) if m.log_time_ns <= until_ns]
    return found[-1].data if found else None


def _box_faces(pose: dict[str, Any], size: dict[str, float]) -> list[list[tuple[float, float, float]]]:
    """The six faces of a box primitive (yawed about z, as every box of the scene is)."""
    import math

    p, q = pose["position"], pose["orientation"]
    yaw = 2 * math.atan2(q.get("z", 0.0), q.get("w", 1.0))
    c, s = math.cos(yaw), math.sin(yaw)
    hx, hy, hz = size["x"] / 2, size["y"] / 2, size["z"] / 2
    corners = [(p["x"] + c * x - s * y, p["y"] + s * x + c * y, p["z"] + z)
               for z in (-hz, hz) for x, y in ((-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy))]
    bottom, top = corners[:4], corners[4:]
    sides = [[bottom[i], bottom[(i + 1) % 4], top[(i + 1) % 4], top[i]] for i in range(4)]
    return [bottom, top, *sides]


def plot_scene(recording: Recording, path: str | Path, *, at_s: float | None = None,
               label: tuple[str, ...] = ("room/", "person/")) -> Path:
    """Draw the recorded 3D scene (``scene/world``, ``scene/objects``, ``tf``) as it was ``at_s`` seconds
    into the run (default: its end) into a PNG, headless, as Foxglove's 3D panel shows it."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    until = recording.end_ns if at_s is None else recording.start_ns + int(at_s * 1e9)
    world, objects = _latest(recording, "scene/world", until), _latest(recording, "scene/objects", until)
    transform = _latest(recording, "/tf", until)
    if world is None:
        raise RecordingError(f"{recording.path} has no 3D scene (scene/world) to draw")
    tx, ty = (transform["translation"]["x"], transform["translation"]["y"]) if transform else (0.0, 0.0)
    fig = plt.figure(figsize=(8, 5.6))
    ax = fig.add_subplot(projection="3d")
    faces, colours = [], []
    for entity in [*world["entities"], *(objects or {}).get("entities", [])]:
        offset = (tx, ty) if entity.get("frame_id") == "robot" else (0.0, 0.0)
        shapes = [*entity.get("cubes", []), *entity.get("cylinders", [])]
        for shape in shapes:
            pose = {"position": {**shape["pose"]["position"]}, "orientation": shape["pose"]["orientation"]}
            pose["position"]["x"] += offset[0]
            pose["position"]["y"] += offset[1]
            colour = shape["color"]
            for face in _box_faces(pose, shape["size"]):
                faces.append(face)
                colours.append((colour["r"], colour["g"], colour["b"], min(1.0, colour.get("a", 1.0))))
        if entity["id"].startswith(label) or entity["id"] == "robot":
            for text in entity.get("texts", [])[:1]:
                p = text["pose"]["position"]
                ax.text(p["x"] + offset[0], p["y"] + offset[1], p["z"] + 0.3, text["text"], fontsize=7, ha="center")
    ax.add_collection3d(Poly3DCollection(faces, facecolors=colours, edgecolors=(0, 0, 0, 0.15), linewidths=0.2))
    xs = [v[0] for f in faces for v in f]
    ys = [v[1] for f in faces for v in f]
    ax.set_xlim(min(xs), max(xs))
    ax.set_ylim(min(ys), max(ys))
    ax.set_zlim(0, 3)
    ax.set_box_aspect((max(xs) - min(xs), max(ys) - min(ys), 3))
    ax.view_init(elev=55, azim=-60)
    ax.set_axis_off()
    when = (until - recording.start_ns) / 1e9
    fig.suptitle(f"{recording.path.name}: the 3D scene at t = {when:.1f} s", fontsize=9)
    return _save(fig, path, dpi=100)
