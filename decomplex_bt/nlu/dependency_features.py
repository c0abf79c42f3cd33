"""The dependency CRF's items (stage 4): one item per task, from its lexical unit, its clause and its neighbours.

The seed's Table II features and what this project adds to them
(:func:`dependency_items`), built from the shared
:class:`~decomplex_bt.nlu.features.DocFeatures`.
"""

from __future__ import annotations

from collections.abc import Sequence
from functools import lru_cache

from decomplex_bt.nlu.features import DocFeatures, condition_cue
from decomplex_bt.nlu.lexicon import (
    ALTERNATIVES,
    ATTEMPT_PHRASES,
    ATTEMPT_WORDS,
    BRANCH_END_PHRASES,
    CONDITION_MARKS,
    FAILURE_WORDS,
    HEDGES,
    NEGATIONS,
    REPLACEMENT_WORDS,
    REQUEST_WORDS,
)

WORDS_BEFORE = 10
"""How many words before a lexical unit (back to the previous task) the dependency CRF sees."""
WORDS_AFTER = 12
"""How many words after a lexical unit (up to the next task) the dependency CRF sees."""


def _clause(df: DocFeatures, lu: int, lo: int, hi: int) -> list[int]:
    """Tokens in [lo, hi) that are the lexical unit ``lu`` or hang under it (its clause)."""
    return [i for i in range(lo, hi) if i == lu or lu in df.ancestors[i]]


def _add_condition_cues(df: DocFeatures, lus: Sequence[int], items: list[list[str]]) -> None:
    """Each task's own cue and its neighbours', and the branch polarity they imply.

    The polarity of the nearest cued condition before a task (flipped by
    "otherwise") and of the first one after it in the same sentence ("switch
    the lights on and shut the blinds, unless ...": both negative).
    """
    sent = df.sentence_of
    cues = [
        condition_cue(df.words, max(lus[k - 1] + 1 if k else 0, df.sentence_starts[sent[lu]]), lu)
        for k, lu in enumerate(lus)
    ]
    negated = [("neg" in item or "gap_neg" in item) != (cue == "unless") for item, cue in zip(items, cues)]
    opens = [cue is not None and cue != "whether" for cue in cues]
    for k, item in enumerate(items):
        item.append("cue=" + (cues[k] or "none"))
        if k > 0:
            item.append("-1:cue=" + (cues[k - 1] or "none"))
        if k + 1 < len(items):
            item.append("1:cue=" + (cues[k + 1] or "none"))
    before: bool | None = None
    flipped = False
    for k, item in enumerate(items):
        if before is not None:
            flipped = flipped or "gap=otherwise" in item or "gap=else" in item
            item.append("cue_branch=" + ("neg" if before != flipped else "pos"))
        if opens[k]:
            before, flipped = negated[k], False
    for k, item in enumerate(items):
        for j in range(k + 1, len(items)):
            if sent[lus[j]] != sent[lus[k]]:
                break
            if opens[j]:
                item.append("later_cue=" + ("neg" if negated[j] else "pos"))
                break


def _add_word_window(df: DocFeatures, lus: Sequence[int], items: list[list[str]], with_lemma: bool) -> None:
    """The words just before and after each lexical unit, bounded by the neighbouring tasks.

    They carry the connectives that decide a branch's scope (", and then" ends
    a branch, "and" continues it) and the words of a condition stated after
    its dependents. ``with_lemma`` adds the lexical unit's lemma (not in -TF:
    it gives the task type away).
    """
    words, n = df.words, len(df.words)
    for k, lu in enumerate(lus):
        lo = lus[k - 1] + 1 if k else 0
        hi = lus[k + 1] if k + 1 < len(lus) else n
        items[k].extend(sorted({"gw=" + w for w in words[max(lo, lu - WORDS_BEFORE) : lu]}))
        items[k].extend(sorted({"aw=" + w for w in words[lu + 1 : min(hi, lu + WORDS_AFTER)]}))
        if with_lemma:
            items[k].append("lu=" + df.lemmas[lu])


def _add_connective(df: DocFeatures, lus: Sequence[int], items: list[list[str]]) -> list[list[str]]:
    """The connective right before each task (its last one to three words, in order) and its coordination.

    The word window is a bag; here order counts: ", and then" ends a branch
    where "and then" continues it. Request words ("could you please") between
    the connective and the verb are skipped. ``conj_prev``: spaCy coordinates
    the task's verb with the previous task's ("close it and switch ...").
    Returns each task's ``lead1=`` attribute (none when nothing stands before it).
    """
    words, deps = df.words, df.deps
    lead1: list[list[str]] = []
    for k, lu in enumerate(lus):
        lo = lus[k - 1] + 1 if k else 0
        if k and deps[lu] == "conj" and df.ancestors[lu][:1] == (lus[k - 1],):
            items[k].append("conj_prev")
        end = lu
        while end > lo and words[end - 1] in REQUEST_WORDS:
            end -= 1
        lead = words[max(lo, end - 3) : end]
        if not lead:
            items[k].append("lead=" + ("none" if k else "start"))
        for n in range(1, len(lead) + 1):
            items[k].append(f"lead{n}=" + " ".join(lead[-n:]))
        lead1.append(["lead1=" + lead[-1]] if lead else [])
    return lead1


@lru_cache(maxsize=16)
def _phrases_by_first_word(phrases: tuple[tuple[str, ...], ...]) -> dict[str, tuple[tuple[str, ...], ...]]:
    """``phrases`` by their first word (in their order), so that a text is scanned once."""
    out: dict[str, list[tuple[str, ...]]] = {}
    for phrase in phrases:
        out.setdefault(phrase[0], []).append(phrase)
    return {word: tuple(found) for word, found in out.items()}


def _has_phrase(words: Sequence[str], phrases: tuple[tuple[str, ...], ...], tail: int | None = None) -> bool:
    """Whether one of ``phrases`` occurs in ``words`` as consecutive words (ending in the last ``tail`` words, if given)."""
    by_first = _phrases_by_first_word(phrases)
    last = 0 if tail is None else len(words) - tail
    for i, word in enumerate(words):
        for phrase in by_first.get(word, ()):
            if i + len(phrase) > last and tuple(words[i : i + len(phrase)]) == phrase:
                return True
    return False


def _bare_condition(words: Sequence[str]) -> str | None:
    """The polarity of a condition without a task of its own in ``words`` (the words between two tasks).

    "if that fails", "if you can't", "if not", "otherwise", "failing that" are
    negative; "if so", "if you do", "if it works" positive. None if no
    condition word stands there.
    """
    marks = [i for i, w in enumerate(words) if w in CONDITION_MARKS or w in ("otherwise", "else", "failing")]
    if not marks and "should" in words and set(words) & FAILURE_WORDS:
        marks = [words.index("should")]  # "should that fail", "should it not work"
    if not marks:
        return None
    rest = set(words[marks[-1] :])
    if words[marks[-1]] in ("otherwise", "else", "failing") or rest & (NEGATIONS | {"fails", "fail"}):
        return "neg"
    return "pos"


def _add_discourse(df: DocFeatures, lus: Sequence[int], items: list[list[str]], lead1: list[list[str]]) -> None:
    """What the neighbouring clauses and sentences say about a task's role in a branch.

    - ``bare_next`` / ``bare_prev``: a bare condition ("if that fails", "if you
      can't", "if so") stands between this task and the next / the previous one,
      with its polarity and whether it opens a new sentence: a plain command before
      a failure clause is a conditional whose outcome decides;
    - ``attempt``: "try to", "attempt to", "have a go at" (:data:`ATTEMPT_PHRASES`) governs the task;
    - ``replaces``: "instead" / "just" in the task's own words; ``replaced_later``:
      a later task, after a condition word, carries them (the earlier task is
      then the other branch of that condition);
    - ``ends_branch`` / ``ends_branch_after``: "either way", "in any case",
      "whatever happens", "regardless" before the task (back to the previous
      task) or after it (up to the next one);
    - the previous task's connective (``lead1``: each task's, from :func:`_add_connective`)
      and whether the task opens its sentence.
    """
    words, n, sent = df.words, len(df.words), df.sentence_of
    bounds = [lus[k - 1] + 1 if k else 0 for k in range(len(lus))]
    gaps = [words[bounds[k] : lu] for k, lu in enumerate(lus)]
    afters = [words[lu + 1 : (lus[k + 1] if k + 1 < len(lus) else n)] for k, lu in enumerate(lus)]
    bare = [_bare_condition(g) for g in gaps]
    replaces = [bool(set(gaps[k][-3:]) & REPLACEMENT_WORDS) or "instead" in afters[k] for k in range(len(lus))]
    for k, (lu, item) in enumerate(zip(lus, items)):
        new_sent = k > 0 and sent[lus[k - 1]] != sent[lu]
        if k + 1 < len(lus) and (after := bare[k + 1]) is not None:
            item.append("bare_next=" + after + ("|new" if sent[lus[k + 1]] != sent[lu] else "|same"))
            if set(gaps[k + 1]) & FAILURE_WORDS:
                item.append("bare_next=failure")
        if (before := bare[k]) is not None:
            item.append("bare_prev=" + before + ("|new" if new_sent else "|same"))
        head = df.ancestors[lu][0] if df.ancestors[lu] else lu
        if _has_phrase(words[max(bounds[k], lu - 6) : lu], ATTEMPT_PHRASES, tail=3) or df.lemmas[head] in ATTEMPT_WORDS:
            item.append("attempt")
        if replaces[k]:
            item.append("replaces")
        for j in range(k + 1, min(k + 3, len(lus))):
            if replaces[j] and any(w in CONDITION_MARKS for w in words[lu + 1 : lus[j]]):
                item.append("replaced_later" + ("|new" if sent[lus[j]] != sent[lu] else "|same"))
                # the replacement's condition is negated: this task is the positive branch, and the other way round
                negated = ("neg" in items[j] or "gap_neg" in items[j]) != ("cue=unless" in items[j])
                item.append("replaced_later=" + ("neg" if negated else "pos"))
                break
        if _has_phrase(gaps[k], BRANCH_END_PHRASES):
            item.append("ends_branch")
        if _has_phrase(afters[k], BRANCH_END_PHRASES):
            item.append("ends_branch_after")
        item.append("opens_sentence=" + ("yes" if new_sent or k == 0 else "no"))
        if k > 0:
            item.extend("-1:" + a for a in lead1[k - 1])


_GAP_WORDS = ALTERNATIVES | CONDITION_MARKS
"""Words between two tasks that the dependency CRF sees by name."""


def dependency_items(
    df: DocFeatures, lus: Sequence[int], task_types: Sequence[str], with_type: bool = True
) -> list[list[str]]:
    """Dependency-CRF items, one per task (lexical units ``lus`` in textual order).

    The seed's Table II features of the lexical unit (pos, dep, has_mark,
    advmod child, advcl child, conj length, task type) plus: negation in the
    clause, "otherwise"/"else" and condition words between the previous task
    and this one, hedges ("might", "I think"), sentence position relative
    to the neighbouring tasks, the condition cue of the clause
    (:func:`~decomplex_bt.nlu.features.condition_cue`), the words around the lexical unit and the
    connective right before it. ``with_type=False`` is the paper's "-TF" model.
    """
    words, lemmas, deps, sent = df.words, df.lemmas, df.deps, df.sentence_of
    lu_set = set(lus)
    heads = [a[0] if a else i for i, a in enumerate(df.ancestors)]
    n = len(words)
    cond_words = [i for i, w in enumerate(words) if w in CONDITION_MARKS]
    sentences = list(zip(df.sentence_starts, df.sentence_ends))
    opens_cond = [bool(set(words[lo : min(lo + 3, hi)]) & CONDITION_MARKS) for lo, hi in sentences]
    hedged = [bool(set(words[lo:hi]) & HEDGES) for lo, hi in sentences]
    items = []
    # per task, what the passes after this loop read back of its item: its condition marks, whether
    # an alternative stands in its gap, and its mark=, neg and gap= attributes in their order
    cue_marks: list[set[str]] = []
    alternative_gap: list[bool] = []
    marks_of: list[list[str]] = []
    for k, lu in enumerate(lus):
        children = df.children[lu]
        head = heads[lu]
        prev_lu = lus[k - 1] if k > 0 else -1
        next_lu = lus[k + 1] if k + 1 < len(lus) else n
        item = ["p=" + df.pos[lu], "t=" + df.tags[lu], "d=" + deps[lu], "hp=" + df.pos[head]]
        marks = [words[c] for c in children if deps[c] == "mark"]
        # "if you can find and bring it": the mark hangs on the first conjunct
        if not marks and deps[lu] == "conj":
            marks = [words[c] for c in df.children[head] if deps[c] == "mark"]
            if marks:
                item.append("conj_mark")
        mark_attrs = ["mark=" + m for m in marks] or ["mark=none"]
        item += mark_attrs
        # "if you are able to find it": the mark sits on a verb above the lexical unit
        above = set(marks)
        for a in df.ancestors[lu][:3]:
            if a in lu_set:
                break
            for c in df.children[a]:
                if deps[c] == "mark":
                    item.append("anc_mark=" + words[c])
                    above.add(words[c])
        cue_marks.append(above & CONDITION_MARKS)
        sent_start, sent_end = sentences[sent[lu]]
        if any(lu < i < sent_end for i in cond_words):
            item.append("cond_after")
        if any(sent_start <= i < lu for i in cond_words):
            item.append("cond_before")
        item += ["advmod=" + words[c] for c in children if deps[c] == "advmod"]
        if any(deps[c] == "advcl" for c in children):
            item.append("has_advcl")
        item.append("conj_len=" + str(min(sum(1 for c in children if deps[c] == "conj"), 2)))
        if deps[lu] == "advcl":
            item.append("advcl_of=" + df.pos[head])
        clause = _clause(df, lu, max(prev_lu + 1, sent_start), next_lu)
        clause_words = {words[i] for i in clause} | {lemmas[i] for i in clause}
        if clause_words & ALTERNATIVES:
            item.append("alt_in_clause")
        negated = bool(clause_words & NEGATIONS) or any(deps[c] == "neg" for i in clause for c in df.children[i])
        if negated:
            item.append("neg")
        gap = set(words[prev_lu + 1 : lu])
        gap_attrs = ["gap=" + w for w in sorted(gap & _GAP_WORDS)]
        item += gap_attrs
        alternative_gap.append(bool(gap & ALTERNATIVES))
        marks_of.append([*mark_attrs, *(["neg"] if negated else []), *gap_attrs])
        if gap & NEGATIONS:
            item.append("gap_neg")
        if (clause_words | set(words[sent_start:lu])) & HEDGES:
            item.append("hedge")
        if lemmas[head] in ("think", "guess", "believe", "suppose", "reckon"):
            item.append("hedge_verb")
        same_prev = k > 0 and sent[prev_lu] == sent[lu]
        same_next = k + 1 < len(lus) and sent[next_lu] == sent[lu]
        item.append("sent_prev=" + ("same" if same_prev else ("new" if k else "first")))
        item.append("sent_next=" + ("same" if same_next else ("new" if k + 1 < len(lus) else "last")))
        # the next / previous sentence opens with a condition or is a guess ("It's probably
        # on the shelf"): this task may be the one it depends on
        k_sent = sent[lu]
        for rel, other in (("next", k_sent + 1), ("prev", k_sent - 1)):
            if 0 <= other < len(sentences):
                if opens_cond[other]:
                    item.append(rel + "_sent=cond")
                if hedged[other]:
                    item.append(rel + "_sent=hedge")
        if sent[lu] in df.questions:
            item.append("question")
        if df.tags[lu] in ("VBD", "VBN") and not any(deps[c] in ("aux", "auxpass") for c in children):
            item.append("past")
        if with_type:
            tt = task_types[k]
            item += ["tt=" + tt, "tt=" + tt + "|" + (marks[0] if marks else "none")]
            if k > 0:
                item.append("prev_tt=" + task_types[k - 1])
            if k + 1 < len(lus):
                item.append("next_tt=" + task_types[k + 1])
        items.append(item)
    # The branch a task would be in after the last condition: "if X is not on,
    # A; otherwise B, C" puts A in the negative and B, C in the positive one
    # ("otherwise" flips the polarity of the condition, "unless" is "if not").
    condition_negated: bool | None = None
    flipped = False
    for item, cues, alternative, own_marks in zip(items, cue_marks, alternative_gap, marks_of):
        if condition_negated is not None:
            flipped = flipped or alternative
            polarity = "neg" if condition_negated else "pos"
            item.append("last_cond=" + polarity)
            item.append("branch=" + ("neg" if condition_negated != flipped else "pos"))
        if cues:
            condition_negated = ("neg" in own_marks) != ("unless" in cues)
            flipped = False
    # neighbours' marks: whether a condition is next to this task
    for k, item in enumerate(items):
        if k > 0:
            item.extend("-1:" + a for a in marks_of[k - 1])
        if k + 1 < len(items):
            item.extend("1:" + a for a in marks_of[k + 1])
    _add_condition_cues(df, lus, items)
    _add_word_window(df, lus, items, with_lemma=with_type)
    _add_discourse(df, lus, items, _add_connective(df, lus, items))
    return items
