"""Relative motion, written once: the words of a direction, a distance and an angle, and what they amount to.

"back up a little", "turn right", "move to your right", "spin around", "go
forward one meter": a ``motion`` task without a destination, whose
``direction``, ``distance`` and ``angle`` arguments (docs/interpretation.md)
say how the robot moves from where it stands. :func:`relative_motion` turns
those words into a :class:`RelativeMotion` (metres and degrees, left positive);
:meth:`RelativeMotion.steps` gives the ``turn`` and ``drive`` skill calls that
carry it out; :func:`moved_failure` decides from two poses of the robot
whether it moved as asked. The language features read the word lists
(:data:`DIRECTION_WORDS`, :data:`MEASURE_WORDS`), planning the amounts, the
world and the goal check the poses, so every one of them means the same by
"a bit".
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from dataclasses import dataclass

from decomplex_bt.contract.errors import GroundingError

# ---------------------------------------------------------------------------- the words

A_BIT_M = 0.3
"""What "a bit" and "a little" are, in metres."""

STEP_M = 0.5
"""One step of the robot, in metres: also how far it goes when no distance is said ("go forward")."""

TURN_DEG = 90.0
"""How far "turn left" / "turn right" turns when no angle is said, in degrees."""

SLIGHT_TURN_DEG = 20.0
"""What "a bit" / "a little" is as an angle ("turn right a bit")."""

UNITS: dict[str, float] = {
    "m": 1.0, "meter": 1.0, "meters": 1.0, "metre": 1.0, "metres": 1.0, "mtr": 1.0, "mtrs": 1.0,
    "cm": 0.01, "centimeter": 0.01, "centimeters": 0.01, "centimetre": 0.01, "centimetres": 0.01,
    "mm": 0.001, "millimeter": 0.001, "millimeters": 0.001,
    "ft": 0.3048, "foot": 0.3048, "feet": 0.3048, "inch": 0.0254, "inches": 0.0254, "yard": 0.9144, "yards": 0.9144,
    "step": STEP_M, "steps": STEP_M, "pace": STEP_M, "paces": STEP_M,
}
"""Units of length, in metres ("two meters", "50 cm", "one step")."""

DEGREE_WORDS = frozenset({"degree", "degrees", "deg", "°"})

VAGUE_DISTANCES: dict[str, float] = {
    "a bit": A_BIT_M, "a little": A_BIT_M, "a little bit": A_BIT_M, "abit": A_BIT_M, "bit": A_BIT_M,
    "little": A_BIT_M, "a touch": A_BIT_M, "a tad": A_BIT_M, "some": A_BIT_M, "a bit more": A_BIT_M,
    "a tiny bit": 0.1, "a tiny little bit": 0.1, "a smidge": 0.1, "an inch": 0.0254,
    "a lot": 1.0, "a long way": 2.0, "a ways": 1.0,
}
"""Distances said without a number ("a bit" = 0.3 m)."""

ANGLE_PHRASES: dict[str, float] = {
    "around": 180.0, "round": 180.0, "the other way": 180.0, "a 180": 180.0, "180": 180.0, "a u turn": 180.0,
    "a u-turn": 180.0, "a uturn": 180.0, "half a turn": 180.0, "a half turn": 180.0, "halfway around": 180.0,
    "all the way around": 360.0, "all the way round": 360.0, "a full turn": 360.0, "a full circle": 360.0,
    "a 360": 360.0, "full circle": 360.0, "a circle": 360.0, "once around": 360.0,
    "a quarter turn": 90.0, "a quarter": 90.0, "a 90": 90.0,
    "a bit": SLIGHT_TURN_DEG, "a little": SLIGHT_TURN_DEG, "a little bit": SLIGHT_TURN_DEG, "slightly": SLIGHT_TURN_DEG,
    "a tiny bit": 10.0,
}
"""Angles said without a number of degrees ("around" = 180, "all the way around" = 360)."""

NUMBER_WORDS: dict[str, float] = {
    "zero": 0, "half": 0.5, "a": 1, "an": 1, "one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "six": 6,
    "seven": 7, "eight": 8, "nine": 9, "ten": 10, "eleven": 11, "twelve": 12, "fifteen": 15, "twenty": 20,
    "thirty": 30, "forty": 40, "forty-five": 45, "fifty": 50, "sixty": 60, "ninety": 90, "hundred": 100,
    "couple": 2, "few": 3, "several": 3,
}

LEFT, RIGHT, FORWARD, BACK, AROUND = "left", "right", "forward", "back", "around"

DIRECTION_WORDS: dict[str, str] = {
    "left": LEFT, "right": RIGHT, "forward": FORWARD, "forwards": FORWARD, "ahead": FORWARD, "straight": FORWARD,
    "further": FORWARD, "farther": FORWARD, "onward": FORWARD, "onwards": FORWARD, "up": FORWARD,
    "back": BACK, "backward": BACK, "backwards": BACK, "behind": BACK,
    "around": AROUND, "round": AROUND, "about": AROUND,
}
"""The word of a direction and the way it names ("ahead" is forward; "around" a half turn)."""

TURNING_VERBS = frozenset("turn spin rotate pivot swivel twirl twist face do make".split())
"""Verbs whose left / right turns the robot on the spot ("turn left"); the others move it that way."""

BACKING_VERBS = frozenset("back reverse retreat retract".split())
"""Verbs that move the robot backwards by themselves ("back up a little", "reverse one meter")."""

SIDEWAYS_VERBS = frozenset("scoot shift sidestep slide budge".split())
"""Verbs that move the robot sideways: without a direction they do not say which side."""

MEASURE_WORDS: frozenset[str] = frozenset(UNITS) | DEGREE_WORDS | frozenset(
    "bit abit little tiny smidge tad quarter half full circle 90 180 360".split())
"""Words of an amount of motion, for the language features (``lex:measure``)."""


def _words(text: str) -> list[str]:
    return re.findall(r"\d+(?:[.,]\d+)?[a-z]*|[a-z°]+", text.lower())


def _quantity(words: list[str]) -> float | None:
    """The number a list of words says ("two", "1.5", "half a", "a couple of"), None unless every word is one."""
    total: float | None = None
    for w in words:
        if w in ("of", "like", "about", "around", "roughly", "approximately", "or", "so", "for", "by", "just"):
            continue
        if re.fullmatch(r"\d+(?:[.,]\d+)?", w):
            value = float(w.replace(",", "."))
        elif w in NUMBER_WORDS:
            value = NUMBER_WORDS[w]
        else:
            return None  # a word that is no number: "a lot of" says no amount
        if total is None:
            total = value
        elif total < 1:  # "half a meter"
            total *= value
        elif total >= 20 and value < 10:  # "forty five"
            total += value
        else:  # "a couple", "a few"
            total = max(total, value)
    return total


def distance_m(text: str) -> float:
    """The metres a ``distance`` argument says ("two meters" 2.0, "a bit" 0.3, "50 cm" 0.5, "one step" 0.5)."""
    phrase = " ".join(w for w in _words(text) if w not in ("for", "like", "about", "roughly", "just", "only"))
    if phrase in VAGUE_DISTANCES:
        return VAGUE_DISTANCES[phrase]
    words = phrase.split()
    glued = re.fullmatch(r"(\d+(?:[.,]\d+)?)([a-z]+)", words[-1]) if words else None
    if glued:  # "2m", "30cm"
        words = [*words[:-1], glued.group(1), glued.group(2)]
    if words and words[-1] in UNITS:
        amount = _quantity(words[:-1])
        return UNITS[words[-1]] * (1.0 if amount is None else amount)
    raise GroundingError(f'I do not know how far "{text}" is: say it in meters or steps ("two meters", "a bit")')


def angle_deg(text: str) -> float:
    """The degrees an ``angle`` argument says ("90 degrees" 90, "all the way around" 360, "a quarter turn" 90)."""
    words = [w for w in _words(text) if w not in ("about", "like", "roughly", "just")]
    phrase = " ".join(words)
    if phrase in ANGLE_PHRASES:
        return ANGLE_PHRASES[phrase]
    if words and words[-1] in DEGREE_WORDS:
        words = words[:-1]
    amount = _quantity(words)
    if amount is not None and words:
        return amount
    raise GroundingError(f'I do not know how far "{text}" turns: say it in degrees ("90 degrees", "all the way around")')


def direction_of(text: str) -> str:
    """The way a ``direction`` argument names ("to your right" right, "straight ahead" forward)."""
    words = _words(text)
    found = [DIRECTION_WORDS[w] for w in words if w in DIRECTION_WORDS]
    if "other" in words and "way" in words:
        return AROUND
    if not found:
        raise GroundingError(f'I do not know which way "{text}" is: say left, right, forward, back or around')
    return found[-1]


# ---------------------------------------------------------------------------- the motion


class WhichWay(GroundingError):
    """The words say how far but not which way ("turn 45 degrees", "scoot over a bit"): ``ways`` are the answers."""

    ways: tuple[str, str] = (LEFT, RIGHT)


def amount_text(value: float) -> str:
    """An amount as a skill argument: the shortest decimal ("0.3", "2", "90")."""
    return f"{round(value, 3):g}"


@dataclass(frozen=True)
class RelativeMotion:
    """How the robot moves from where it stands: a turn, then a drive, then a turn (metres and degrees).

    Left and forward are positive. A sideways move ("move to your right")
    turns, drives and turns back, so the robot ends up beside where it was,
    facing the same way.
    """

    turn_deg: float = 0.0
    drive_m: float = 0.0
    turn_back_deg: float = 0.0

    def steps(self) -> list[tuple[str, tuple[str, str]]]:
        """The ``turn`` and ``drive`` calls (skill, arguments) that carry the motion out, in order (zero amounts left out)."""
        out: list[tuple[str, tuple[str, str]]] = []
        for kind, value in (("turn", self.turn_deg), ("drive", self.drive_m), ("turn", self.turn_back_deg)):
            if abs(value) < 1e-9:
                continue
            if kind == "turn":
                out.append(("turn", (amount_text(abs(value)), LEFT if value > 0 else RIGHT)))
            else:
                out.append(("drive", (amount_text(abs(value)), FORWARD if value > 0 else BACK)))
        return out

    def expected(self) -> tuple[float, float, float]:
        """Where the motion leaves the robot in the frame it started in: (forward m, left m, turned degrees)."""
        heading = math.radians(self.turn_deg)
        return (round(self.drive_m * math.cos(heading), 6) + 0.0, round(self.drive_m * math.sin(heading), 6) + 0.0,
                self.turn_deg + self.turn_back_deg + 0.0)

    def describe(self) -> str:
        """The motion in words ("turn 90 degrees left, drive 0.3 m forward")."""
        parts = []
        for skill, (amount, way) in self.steps():
            parts.append(f"turn {amount} degrees {way}" if skill == "turn" else f"drive {amount} m {way}")
        return ", ".join(parts) or "stay where it is"


def relative_motion(verb: str, direction: str | None = None, distance: str | None = None,
                    angle: str | None = None) -> RelativeMotion:
    """The motion a ``motion`` task's words ask for: its verb and its direction / distance / angle texts.

    "turn left" 90 degrees left; "turn around" 180; "back up a little" 0.3 m
    back; "go forward one meter" 1 m; "move to your right" a sideways 0.5 m
    (one step, when no distance is said). GroundingError when a word says no
    amount or way this module knows; :class:`WhichWay` (a GroundingError) when
    a turn by degrees or a sideways move does not say which way ("turn 45 degrees").
    """
    verb = verb.lower()
    way = direction_of(direction) if direction else None
    turning = verb in TURNING_VERBS
    if way is None and verb in BACKING_VERBS:
        way = BACK
    if way == BACK and turning:  # "turn back"
        way = AROUND
    if way is None and verb in SIDEWAYS_VERBS and angle is None:
        raise WhichWay(f'"{verb}" which way: to the left or to the right?')
    if angle is not None or way == AROUND or (turning and distance is None):
        degrees = angle_deg(angle) if angle is not None else (ANGLE_PHRASES[AROUND] if way == AROUND else TURN_DEG)
        if way in (LEFT, RIGHT):
            return RelativeMotion(turn_deg=degrees if way == LEFT else -degrees)
        if way in (None, AROUND, BACK) and degrees % 360 in (0.0, 180.0):
            return RelativeMotion(turn_deg=degrees)  # a half or full turn is the same either way
        if way is None:
            raise WhichWay(f'"{verb} {angle}": which way should I turn, left or right?')
        raise GroundingError(f'I cannot turn {way}: say left, right or around')
    metres = distance_m(distance) if distance is not None else STEP_M
    if way in (None, FORWARD):
        return RelativeMotion(drive_m=metres)
    if way == BACK:
        return RelativeMotion(drive_m=-metres)
    side = TURN_DEG if way == LEFT else -TURN_DEG
    return RelativeMotion(turn_deg=side, drive_m=metres, turn_back_deg=-side)


# ---------------------------------------------------------------------------- did it move so?

DISTANCE_TOLERANCE_M = 0.05
ANGLE_TOLERANCE_DEG = 3.0


def _wrap(degrees: float) -> float:
    """An angle in (-180, 180]."""
    wrapped = (degrees + 180.0) % 360.0 - 180.0
    return 180.0 if wrapped == -180.0 else wrapped


def moved_by(start: Sequence[float], end: Sequence[float]) -> tuple[float, float, float]:
    """How the robot moved from pose ``start`` to pose ``end`` (``[x, y, yaw radians]``), in the start's frame:
    (forward m, left m, turned degrees in (-180, 180])."""
    dx, dy = end[0] - start[0], end[1] - start[1]
    c, s = math.cos(start[2]), math.sin(start[2])
    return (c * dx + s * dy, -s * dx + c * dy, _wrap(math.degrees(end[2] - start[2])))


def moved_failure(expected: Sequence[float], start: Sequence[float] | None, end: Sequence[float] | None) -> str | None:
    """None when the robot moved from ``start`` to ``end`` by ``expected`` (forward m, left m, degrees), else why not.

    Headings are compared modulo a full turn: a pose cannot tell a full turn from none.
    """
    if start is None or end is None or len(start) < 3 or len(end) < 3:
        return "the world does not report the robot's pose, so whether it moved cannot be checked"
    forward, left, turned = moved_by(start, end)
    off_place = math.dist((forward, left), (expected[0], expected[1])) > DISTANCE_TOLERANCE_M
    off_heading = abs(_wrap(turned - expected[2])) > ANGLE_TOLERANCE_DEG
    if not (off_place or off_heading):
        return None
    return f"the robot {moved_words((forward, left, turned))}, but was asked to {moved_words(expected, wanted=True)}"


def moved_words(moved: Sequence[float], wanted: bool = False) -> str:
    """A motion in words: "moved 0.3 m back", "turned 90 degrees left", "stayed where it was"."""
    forward, left, turned = moved
    parts = []
    for value, plus, minus in ((forward, "forward", "back"), (left, "to its left", "to its right")):
        if abs(value) >= DISTANCE_TOLERANCE_M / 2:
            parts.append(f"{amount_text(abs(round(value, 2)))} m {plus if value > 0 else minus}")
    went = f"{'move' if wanted else 'moved'} {' and '.join(parts)}" if parts else ""
    turn = ""
    if abs(_wrap(turned)) >= ANGLE_TOLERANCE_DEG / 2:
        turn = f"{'turn' if wanted else 'turned'} {amount_text(abs(round(_wrap(turned))))} degrees " \
               f"{'left' if _wrap(turned) > 0 else 'right'}"
    elif wanted and abs(turned) >= 359:
        turn = "turn all the way around"
    words = [w for w in (went, turn) if w]
    if words:
        return " and ".join(words)
    return "stay where it was" if wanted else "stayed where it was"


__all__ = [
    "A_BIT_M",
    "DIRECTION_WORDS",
    "MEASURE_WORDS",
    "STEP_M",
    "TURN_DEG",
    "RelativeMotion",
    "WhichWay",
    "amount_text",
    "angle_deg",
    "direction_of",
    "distance_m",
    "moved_by",
    "moved_failure",
    "moved_words",
    "relative_motion",
]
