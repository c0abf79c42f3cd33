"""Spelling repair before the parse: typos corrected with offsets, known words and names left alone."""

from __future__ import annotations

import json

import pytest

from decomplex_bt import Interpreter
from decomplex_bt.cli import main
from decomplex_bt.contract.interpretation import Interpretation
from decomplex_bt.corpus import load_examples
from decomplex_bt.corpus.words import WORDS_SPLIT, build_word_list
from decomplex_bt.nlu.evaluation import evaluate
from decomplex_bt.nlu.spelling import WORDS_FILE, SpellingRepair, read_word_list, world_words


@pytest.fixture(scope="module")
def repair() -> SpellingRepair:
    return SpellingRepair.load()


@pytest.mark.parametrize(
    ("written", "meant"),
    [
        ("plese brng me the watter bottle from the kitchn", "please bring me the water bottle from the kitchen"),
        ("trun on the radio", "turn on the radio"),
        ("swich off the lamp", "switch off the lamp"),
        ("get the remot from the bedrom", "get the remote from the bedroom"),
        ("open the fridg", "open the fridge"),
        ("serch the drawer for my glasess", "search the drawer for my glasses"),
        ("put the cup on the tabel", "put the cup on the table"),
        ("chek if the refrigirator is closed", "check if the refrigerator is closed"),
        ("turn of teh tv", "turn of the tv"),
    ],
)
def test_typos_in_verbs_nouns_and_function_words_are_corrected(repair, written, meant) -> None:
    fixed = repair.repair(written)
    assert fixed.original == written
    assert fixed.corrected == meant
    assert fixed.changed


@pytest.mark.parametrize(
    "text",
    [
        "Bring me the water bottle from the kitchen.",
        "Snatch the credenza key and reboot the router",  # English words the corpus never showed
        "bring the cup to Anna",
        "go to room 12 and take 2 cups",
        "I can't find the t-shirt",  # words with an apostrophe or hyphen attached
        "open the kitchn's door",
        "turn on the tv ok",  # too short to judge
        "",
    ],
)
def test_known_words_numbers_and_short_words_are_left_alone(repair, text) -> None:
    fixed = repair.repair(text)
    assert fixed.corrected == text
    assert fixed.corrections == ()


def test_names_capitalised_mid_sentence_or_in_mixed_case_are_left_alone(repair) -> None:
    assert repair.repair("bring the cup to Kitchn").corrected == "bring the cup to Kitchn"
    assert repair.repair("charge my iPhonn").corrected == "charge my iPhonn"
    # at the start of a sentence a capital is no sign of a name
    assert repair.repair("Plese close it. Trun off the fan").corrected == "Please close it. Turn off the fan"


def test_case_and_punctuation_are_kept(repair) -> None:
    fixed = repair.repair("KITCHN, now!  Brng the mugg... (please)")
    assert fixed.corrected == "KITCHEN, now!  Bring the mug... (please)"
    assert repair.repair("\"Trun on\" the 'remot'").corrected == "\"Turn on\" the 'remote'"


def test_corrections_report_offsets_in_both_texts(repair) -> None:
    text = "plese brng me the watter bottle from the kitchn"
    fixed = repair.repair(text)
    assert [(c.original, c.corrected) for c in fixed.corrections] == [
        ("plese", "please"), ("brng", "bring"), ("watter", "water"), ("kitchn", "kitchen")]
    for c in fixed.corrections:
        assert text[c.start : c.end] == c.original
        assert fixed.corrected[c.corrected_start : c.corrected_end] == c.corrected
        assert 0.0 < c.confidence <= 1.0
        assert fixed.to_corrected(c.start) == c.corrected_start
        assert fixed.to_corrected(c.end) == c.corrected_end
        assert fixed.to_original(c.corrected_end) == c.end
    bottle = text.index("bottle")
    assert fixed.corrected[fixed.to_corrected(bottle) :].startswith("bottle")
    assert fixed.to_original(fixed.to_corrected(bottle)) == bottle


def test_context_chooses_between_equally_close_words(repair) -> None:
    """'trun' is one edit from 'turn', 'run' and 'true': 'turn on' is what people say."""
    (c,) = repair.repair("trun on the radio").corrections
    assert c.corrected == "turn"
    (c,) = repair.repair("swich off the light").corrections  # not "which"
    assert c.corrected == "switch"


def test_equally_likely_candidates_give_a_low_confidence() -> None:
    repair = SpellingRepair(words={"bowl": 5, "book": 5, "bring": 50, "the": 80})
    (c,) = repair.repair("bring the bool").corrections
    assert c.corrected == "book"  # ties go to the first spelling: deterministic
    assert c.confidence < 0.5
    (sure,) = repair.repair("brig the book").corrections
    assert sure.corrected == "bring" and sure.confidence >= 0.75


def test_the_worlds_names_are_known_and_proposed(repair, apartment) -> None:
    names = world_words(apartment)
    assert {"nightstand", "telly", "worktop"} <= set(names)
    # a world word the robot's list lacks is a correction only when the world is given
    assert "worktop" not in repair.words
    assert repair.repair("put it on the worktp").corrected == "put it on the worktp"
    assert repair.repair("put it on the worktp", names).corrected == "put it on the worktop"
    # a name the world knows is never corrected, even when it is one edit from a known word
    bare = SpellingRepair(words={"table": 9, "tablet": 9})
    assert bare.repair("the tablex").corrected == "the table"
    assert bare.repair("the tablex", ["tablex"]).corrected == "the tablex"


def test_repair_is_deterministic(repair) -> None:
    text = "pls chek if theres a parcel at recepton and brng it to my dsk"
    assert repair.repair(text) == SpellingRepair.load().repair(text)


def test_the_shipped_word_list_is_built_from_the_train_split(tmp_path) -> None:
    rebuilt = build_word_list(tmp_path / "words.txt")
    assert rebuilt.read_text(encoding="utf-8") == WORDS_FILE.read_text(encoding="utf-8"), (
        "the shipped word list is stale: run `python -m decomplex_bt.corpus.words`")
    words, pairs = read_word_list(rebuilt)
    train = " ".join(ex.text.lower() for ex in load_examples(WORDS_SPLIT))
    assert "kitchen" in words and "bring" in words and ("turn", "on") in pairs
    assert "snatch" in words  # the lexicon's verbs, seen in the corpus or not
    assert "teh" in train and "teh" not in words  # the corpus' own typos are left out


def test_interpreter_parses_the_corrected_text(interpreter) -> None:
    text = "plese brng me the watter bottle from the kitchn"
    interp = interpreter.interpret(text)
    assert interp.instruction == "please bring me the water bottle from the kitchen"
    assert interp.original_instruction == text
    (task,) = interp.tasks
    assert task.type == "bringing"
    assert task.argument("theme").text == "the water bottle"
    assert task.argument("source").text == "from the kitchen"
    for span in [task.lexical_unit, *task.arguments]:  # spans point into the corrected text
        assert interp.instruction[span.start : span.end] == span.text
    d = json.loads(json.dumps(interp.to_dict()))
    assert [c["original"] for c in d["corrections"]] == ["plese", "brng", "watter", "kitchn"]
    assert all(text[c["start"] : c["end"]] == c["original"] for c in d["corrections"])
    assert Interpretation.from_dict(d).to_dict() == d


def test_typo_verbs_evoke_their_tasks(interpreter) -> None:
    assert [t.type for t in interpreter.interpret("trun on the radio").tasks] == ["switching"]
    assert [t.type for t in interpreter.interpret("swich off the lamp").tasks] == ["switching"]
    assert [t.type for t in interpreter.interpret("opne the fridg").tasks] == ["opening"]


def test_batch_and_single_agree(interpreter) -> None:
    texts = ["trun on the radio", "Bring me the cup.", "", "get the remot from the bedrom"]
    assert [i.to_dict() for i in interpreter.interpret_batch(texts)] == [interpreter.interpret(t).to_dict() for t in texts]


def test_clean_text_has_no_spelling_keys(interpreter) -> None:
    d = interpreter.interpret("Bring me the cup from the kitchen").to_dict()
    assert list(d) == ["instruction", "tasks", "graph"]


def test_repair_can_be_switched_off(interpreter) -> None:
    off = Interpreter(interpreter.nlp, interpreter.task_tagger, interpreter.argument_tagger, interpreter.dependency_tagger)
    interp = off.interpret("trun on the radio")
    assert interp.instruction == "trun on the radio"
    assert interp.original_instruction is None and interp.corrections == []
    # whatever the models make of the typo (they have seen people type "trun"), it is read as written
    assert all(t.lexical_unit.text in interp.instruction.split() for t in interp.tasks)
    assert "turn" not in {t.lexical_unit.text for t in interp.tasks}


def test_parse_cli_flag(capsys) -> None:
    assert main(["parse", "--json", "trun on the radio"]) == 0
    on = json.loads(capsys.readouterr().out)
    assert main(["parse", "--json", "--no-spelling-repair", "trun on the radio"]) == 0
    off = json.loads(capsys.readouterr().out)
    assert on["instruction"] == "turn on the radio" and on["tasks"]
    assert on["original_instruction"] == "trun on the radio" and on["corrections"]
    assert off["instruction"] == "trun on the radio"
    assert "original_instruction" not in off and "corrections" not in off


def test_the_evaluation_can_score_repaired_texts(repair) -> None:
    """The test split's one typo ("brign me ..."): with repair the gold, moved into the corrected text,
    is matched exactly (the models may read the typo without repair too: they back off to the
    verb's context)."""
    (typo,) = [ex for ex in load_examples("test") if "brign" in ex.text]
    off = evaluate([typo])
    on = evaluate([typo], spelling=repair)
    assert "spelling_corrections" not in off and on["spelling_corrections"] == 1
    assert off["tasks"]["micro"]["f1"] <= on["tasks"]["micro"]["f1"] == 1.0
    assert on["arguments"]["max_joint"]["span"]["f1"] == 1.0
    assert on["graph"]["full"]["merge"]["exact_match"] == 1.0
    fixed = repair.repair(typo.text)
    for task in fixed.moved_tasks(typo.tasks):
        for span in [task.lexical_unit, *task.arguments]:
            assert fixed.corrected[span.start : span.end] == span.text
