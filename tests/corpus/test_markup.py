"""The hand markup converter: offsets, occurrences, co-reference, sentences and its error messages."""

from __future__ import annotations

from pathlib import Path

import pytest

from decomplex_bt.contract.errors import CorpusError
from decomplex_bt.corpus.markup import check_files, example_from_entry, main, parse_task_line, word_occurrences


def entry(text: str, *tasks: str, **extra) -> dict:
    return {"id": "x-1", "text": text, "tasks": list(tasks), **extra}


def spans(task) -> dict[str, tuple[str, int, int, str | None]]:
    return {a.role: (a.text, a.start, a.end, a.resolved) for a in task.arguments}


def test_the_briefs_example_gets_exact_offsets_and_coreference(nlp):
    text = "Bring me a pen if you can find it on the table; if you cannot, search the drawer."
    ex = example_from_entry(
        entry(
            text,
            "bringing Bring dp | beneficiary=me | theme=a pen",
            "searching find c | theme=it->a pen | location=on the table",
            "searching search dn | location=the drawer",
        ),
        nlp,
    )
    bring, find, _search = ex.tasks
    assert [t.id for t in ex.tasks] == ["t0", "t1", "t2"]
    assert (bring.lexical_unit.start, bring.lexical_unit.end) == (0, 5)
    assert spans(bring) == {"beneficiary": ("me", 6, 8, None), "theme": ("a pen", 9, 14, None)}
    assert find.lexical_unit.start == text.index("find")
    assert spans(find)["theme"] == ("it", text.index(" it ") + 1, text.index(" it ") + 3, "a pen")
    assert spans(find)["location"][1] == text.index("on the table")
    assert [t.dependency for t in ex.tasks] == ["dependent_positive", "conditional", "dependent_negative"]
    assert all(t.confidence == {"type": 1.0, "dependency": 1.0} for t in ex.tasks)
    for t in ex.tasks:
        for a in t.arguments:
            assert text[a.start : a.end] == a.text


def test_lexical_units_are_found_in_order_and_at_forces_a_later_occurrence(nlp):
    text = "If the tv is on and the door is open, close it. The lamp is on."
    ex = example_from_entry(
        entry(
            text,
            "check_state is@2 c | theme=the door | state=open",
            "closing close dp | theme=it->the door",
        ),
        nlp,
    )
    assert ex.tasks[0].lexical_unit.start == text.index("is open")
    # Without @2 the sequential search finds the first "is" after the start.
    first = example_from_entry(entry(text, "check_state is c | theme=the tv | state=on"), nlp)
    assert first.tasks[0].lexical_unit.start == text.index("is on")


def test_arguments_take_the_nearest_occurrence_unless_forced(nlp):
    text = "Turn on the tv. Then see whether the tv is on."
    ex = example_from_entry(entry(text, "switching Turn s | state=on | theme=the tv", "check_state is c | theme=the tv | state=on"), nlp)
    assert spans(ex.tasks[0])["theme"][1] == text.index("the tv")
    assert spans(ex.tasks[1])["theme"][1] == text.rindex("the tv")
    assert spans(ex.tasks[1])["state"][1] == text.rindex("on")
    forced = example_from_entry(entry(text, "switching Turn s | state=on | theme=the tv@2"), nlp)
    assert spans(forced.tasks[0])["theme"][1] == text.rindex("the tv")


def test_whole_words_only_and_sentence_index(nlp):
    text = "Go to the kitchen. Then turn on the oven."
    ex = example_from_entry(entry(text, "motion Go s | goal=to the kitchen", "switching turn s | state=on | theme=the oven"), nlp)
    # "on" must not match inside another word, and the second task is in sentence 1.
    assert spans(ex.tasks[1])["state"][1] == text.index(" on ") + 1
    assert [t.sentence for t in ex.tasks] == [0, 1]


def test_no_task_entry_and_note(nlp):
    ex = example_from_entry(entry("I left my keys in the car.", note="context only"), nlp)
    assert ex.tasks == [] and ex.note == "context only" and ex.source == "hand"


def test_yaml_12_keeps_on_and_off_as_strings(tmp_path: Path, nlp):
    path = tmp_path / "a.yaml"
    path.write_text('- id: y-1\n  text: "switch it off"\n  tasks:\n    - "switching switch s | state=off"\n  note: on\n')
    examples, problems = check_files([path], nlp)
    assert problems == []
    assert examples[0].note == "on"
    assert examples[0].tasks[0].argument("state").text == "off"


@pytest.mark.parametrize(
    "line, message",
    [
        ("switching Turn", "three words"),
        ("switching Turn x", "unknown dependency 'x'"),
        ("switching Turn s | state", "must read role=TEXT"),
        ("switching Turn s | theme=it->", "no antecedent"),
        ("switching Turn@0 s", "must be 1 or more"),
    ],
)
def test_bad_task_lines_say_what_is_wrong(line: str, message: str):
    with pytest.raises(CorpusError, match=message):
        parse_task_line(line)


@pytest.mark.parametrize(
    "bad, message",
    [
        (entry("Turn on the tv", "switching Switch s"), "lexical unit 'Switch' does not occur"),
        (entry("Turn on the tv", "switching Turn s | theme=the radio"), "theme='the radio' does not occur"),
        (entry("Turn on the tv", "switching Turn s | theme=the tv@2"), "occurs only 1 times"),
        (entry("Turn on the tv", "switching Turn s", "switching Turn s"), "task 2: lexical unit 'Turn' does not occur"),
        ({"id": "x", "tasks": []}, "'text' is missing"),
        ({"text": "Go", "tasks": []}, "'id' is missing"),
        ({"id": "x", "text": "Go", "tasks": "motion Go s"}, "'tasks' must be a list"),
        ({"id": "x", "text": "Go", "tasks": [], "label": 1}, "unknown keys label"),
    ],
)
def test_bad_entries_say_what_is_wrong(bad: dict, message: str, nlp):
    with pytest.raises(CorpusError, match=message):
        example_from_entry(bad, nlp)


def test_script_reports_every_problem_as_file_id_message(tmp_path: Path, capsys):
    path = tmp_path / "b.yaml"
    path.write_text(
        "- id: b-1\n  text: \"Bring me the mug.\"\n  tasks:\n    - \"bringing Bring s | beneficiary=me | theme=the mug\"\n"
        "- id: b-2\n  text: \"Bring me the mug.\"\n  tasks:\n    - \"fetching Bring s | theme=the mug\"\n"
        "- id: b-3\n  text: \"Bring me the mug.\"\n  tasks:\n    - \"bringing Bring s | theme=the cup\"\n"
        "- id: b-4\n  text: \"Please look-up the recipe.\"\n  tasks:\n    - \"searching look-up s\"\n"
    )
    assert main([str(path)]) == 1
    out = capsys.readouterr().out.splitlines()
    assert any(line.startswith(f"{path}: b-2: ") and "unknown task type 'fetching'" in line for line in out)
    assert any(line.startswith(f"{path}: b-3: ") and "'the cup' does not occur" in line for line in out)
    assert any(line.startswith(f"{path}: b-4: ") and "not exactly one spaCy token" in line for line in out)
    assert not any(": b-1: " in line for line in out)
    assert len(out) == 3


def test_an_id_used_twice_is_reported_with_the_file_that_had_it_first(tmp_path: Path, nlp):
    entry_yaml = '- id: d-1\n  text: "Open the door."\n  tasks:\n    - "opening Open s | theme=the door"\n'
    first, second = tmp_path / "one.yaml", tmp_path / "two.yaml"
    first.write_text(entry_yaml)
    second.write_text(entry_yaml)
    _, problems = check_files([first, second], nlp)
    assert problems == [f"{second}: d-1: id already used in {first}"]


def test_script_passes_a_clean_file_and_reports_broken_yaml(tmp_path: Path, capsys):
    good = tmp_path / "good.yaml"
    good.write_text('- id: g-1\n  text: "Open the door."\n  tasks:\n    - "opening Open s | theme=the door"\n')
    assert main([str(good)]) == 0
    broken = tmp_path / "broken.yaml"
    broken.write_text("- id: [unclosed\n")
    assert main([str(broken)]) == 1
    assert "cannot read YAML" in capsys.readouterr().out


@pytest.mark.parametrize("text", ["If the door isn't open, open it.", "If the door isnt open, open it."])
def test_a_lexical_unit_may_stand_before_a_contracted_not(text: str, nlp):
    ex = example_from_entry(
        entry(text, "check_state is c | theme=the door | state=open", "opening open@2 dn | theme=it->the door"), nlp
    )
    lu = ex.tasks[0].lexical_unit
    assert (lu.text, lu.start, lu.end) == ("is", 12, 14)
    assert ex.tasks[1].lexical_unit.start == text.index(", open") + 2


def test_only_a_verb_takes_a_not_without_apostrophe():
    assert word_occurrences("the hunt isnt on, hu", "hu") == [18]
    assert word_occurrences("the hunt isnt on", "is") == [9]
