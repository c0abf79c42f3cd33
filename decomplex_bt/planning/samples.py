"""Hand-built Interpretations of typical instructions, for benchmarks, tests and demos.

``make_interpretation`` writes the Interpretation JSON (docs/interpretation.md) from a compact form
(arguments by role; offsets found in the text), so an instruction can be
planned without the language models.
"""

from __future__ import annotations

from typing import Any

from decomplex_bt.contract.interpretation import Interpretation

ArgSpec = str | tuple[str, str]  # text, or (text, resolved antecedent)


def _span(text: str, part: str, after: int = 0) -> dict[str, Any]:
    start = text.lower().find(part.lower(), after)
    if start < 0:
        start = text.lower().find(part.lower())
    if start < 0:
        raise ValueError(f"{part!r} is not in {text!r}")
    return {"text": text[start : start + len(part)], "start": start, "end": start + len(part)}


def make_interpretation(text: str, tasks: list[dict[str, Any]], graph: list[dict[str, Any]] | None = None) -> Interpretation:
    """An Interpretation from ``{"id", "type", "lu", "dep"?, "args": {role: ArgSpec}, "confidence"?}`` tasks.

    Without ``graph`` every task is one top-level node, in order.
    """
    out_tasks = []
    for t in tasks:
        lu = _span(text, t["lu"])
        args = []
        for role, spec in t.get("args", {}).items():
            part, resolved = (spec, None) if isinstance(spec, str) else spec
            arg = {"role": role, **_span(text, part, lu["start"])}
            if resolved is not None:
                arg["resolved"] = resolved
            args.append(arg)
        out_tasks.append(
            {
                "id": t["id"],
                "type": t["type"],
                "lexical_unit": lu,
                "arguments": args,
                "dependency": t.get("dep", "sequential"),
                "confidence": t.get("confidence", {"type": 1.0, "dependency": 1.0}),
            }
        )
    if graph is None:
        graph = [{"task": t["id"]} for t in tasks]
    return Interpretation.from_dict({"instruction": text, "tasks": out_tasks, "graph": graph})


def pen_on_table() -> Interpretation:
    """"Bring me a pen if you can find it on the desk; if you cannot, search the drawer. Then switch off the lamp.\""""
    text = "Bring me a pen if you can find it on the desk; if you cannot, search the drawer. Then switch off the lamp."
    return make_interpretation(
        text,
        [
            {"id": "t0", "type": "bringing", "lu": "Bring", "dep": "dependent_positive", "args": {"beneficiary": "me", "theme": "a pen"}},
            {"id": "t1", "type": "searching", "lu": "find", "dep": "conditional", "args": {"theme": ("it", "a pen"), "location": "on the desk"}},
            {"id": "t2", "type": "searching", "lu": "search", "dep": "dependent_negative", "args": {"location": "the drawer"}},
            {"id": "t3", "type": "switching", "lu": "switch", "args": {"state": "off", "theme": "the lamp"}},
        ],
        [{"task": "t1", "then": [{"task": "t0"}], "else": [{"task": "t2"}]}, {"task": "t3"}],
    )


def mug_from_kitchen_table() -> Interpretation:
    """"Bring me the mug if it is on the kitchen table, otherwise look for it in the cupboard.\""""
    text = "Bring me the mug if it is on the kitchen table, otherwise look for it in the cupboard."
    return make_interpretation(
        text,
        [
            {"id": "t0", "type": "bringing", "lu": "Bring", "dep": "dependent_positive", "args": {"beneficiary": "me", "theme": "the mug"}},
            {"id": "t1", "type": "check_state", "lu": "is", "dep": "conditional", "args": {"theme": ("it", "the mug"), "location": "on the kitchen table"}},
            {"id": "t2", "type": "searching", "lu": "look", "dep": "dependent_negative", "args": {"theme": ("it", "the mug"), "location": "in the cupboard"}},
        ],
        [{"task": "t1", "then": [{"task": "t0"}], "else": [{"task": "t2"}]}],
    )


def milk_out_of_fridge() -> Interpretation:
    """"Take the milk out of the fridge and give it to Anna.\""""
    text = "Take the milk out of the fridge and give it to Anna."
    return make_interpretation(
        text,
        [
            {"id": "t0", "type": "taking", "lu": "Take", "args": {"theme": "the milk", "source": "out of the fridge"}},
            {"id": "t1", "type": "bringing", "lu": "give", "args": {"theme": ("it", "the milk"), "beneficiary": "to Anna"}},
        ],
    )


def book_on_shelf_while_holding() -> Interpretation:
    """"Pick up the apple, then put the book on the bedside table.\""""
    text = "Pick up the apple, then put the book on the bedside table."
    return make_interpretation(
        text,
        [
            {"id": "t0", "type": "taking", "lu": "Pick", "args": {"theme": "the apple"}},
            {"id": "t1", "type": "placing", "lu": "put", "args": {"theme": "the book", "goal": "on the bedside table"}},
        ],
    )


def tv_and_remote() -> Interpretation:
    """"Turn on the tv and bring the remote to grandma.\""""
    text = "Turn on the tv and bring the remote to grandma."
    return make_interpretation(
        text,
        [
            {"id": "t0", "type": "switching", "lu": "Turn", "args": {"state": "on", "theme": "the tv"}},
            {"id": "t1", "type": "bringing", "lu": "bring", "args": {"theme": "the remote", "beneficiary": "grandma"}},
        ],
    )


def coffee_if_hot() -> Interpretation:
    """"Bring me some coffee if it is hot.\" (the example of docs/interpretation.md)."""
    text = "Bring me some coffee if it is hot"
    return make_interpretation(
        text,
        [
            {"id": "t0", "type": "bringing", "lu": "Bring", "dep": "dependent_positive", "args": {"beneficiary": "me", "theme": "some coffee"}},
            {"id": "t1", "type": "check_state", "lu": "is", "dep": "conditional", "args": {"theme": ("it", "some coffee"), "state": "hot"}},
        ],
        [{"task": "t1", "then": [{"task": "t0"}], "else": []}],
    )


APARTMENT_SAMPLES = (pen_on_table, mug_from_kitchen_table, milk_out_of_fridge, book_on_shelf_while_holding, tv_and_remote, coffee_if_hot)
"""Instructions that ground without questions in the apartment (and its larger variants)."""


def apartment_samples() -> list[Interpretation]:
    """Fresh Interpretations of every APARTMENT_SAMPLES instruction."""
    return [make() for make in APARTMENT_SAMPLES]
