"""Training copies (issue 13): reworded, spans carried along exactly, deterministic, only of what they are given."""

from __future__ import annotations

from decomplex_bt.corpus import load_examples
from decomplex_bt.nlu.training import augment


def _train():
    return load_examples("train")[:300]


def test_copies_keep_every_span_exact_and_the_labels():
    examples = {e.id: e for e in _train()}
    copies = augment(list(examples.values()))
    assert len(copies) > 60
    for copy in copies:
        original = examples[copy.id.split("~")[0]]
        assert copy.text != original.text
        assert [(t.type, t.dependency) for t in copy.tasks] == [(t.type, t.dependency) for t in original.tasks]
        assert copy.graph == original.graph
        for t in copy.tasks:
            assert copy.text[t.lexical_unit.start : t.lexical_unit.end] == t.lexical_unit.text
            assert " " not in t.lexical_unit.text
            for a in t.arguments:
                assert copy.text[a.start : a.end] == a.text and a.text


def test_copies_are_deterministic_and_vary_the_wording():
    first, again = augment(_train()), augment(_train())
    assert [c.to_dict() for c in first] == [c.to_dict() for c in again]
    texts = " ".join(c.text for c in first)
    assert any(c.text == c.text.lower() and not c.text.endswith(".") for c in first)  # transcribed speech
    for word in ("robot", "um"):
        assert word in texts.split()
    verbs = {t.lexical_unit.text.lower() for c in first for t in c.tasks}
    assert verbs & {"haul", "lug", "snatch", "stow", "spot", "flip", "hurry", "step", "lay", "grasp"}


def test_one_switching_task_also_trains_as_a_verbless_command():
    terse = [c for c in augment(load_examples("train")) if c.id.endswith("~verbless") and c.tasks[0].type == "switching"]
    assert len(terse) > 20
    for copy in terse:
        (task,) = copy.tasks
        assert task.lexical_unit.text.lower() in ("on", "off")
        state = task.argument("state")
        assert state is not None and (state.start, state.end) == (task.lexical_unit.start, task.lexical_unit.end)
        assert not {"turn", "switch"} & set(copy.text.lower().split())


def test_one_bringing_or_placing_task_also_trains_as_a_verbless_command_on_its_preposition():
    terse = [c for c in augment(load_examples("train")) if c.id.endswith("~verbless") and c.tasks[0].type != "switching"]
    assert {c.tasks[0].type for c in terse} == {"bringing", "placing"} and len(terse) > 20
    for copy in terse:
        (task,) = copy.tasks
        place = next(a for a in task.arguments if a.role != "theme")
        assert copy.text[task.lexical_unit.start : task.lexical_unit.end] == task.lexical_unit.text
        assert (place.start, place.text.split()[0]) == (task.lexical_unit.start, task.lexical_unit.text)
        assert copy.text[place.start : place.end] == place.text and task.argument("theme") is not None
