"""The task CRF's items (stage 1): a token's own attributes, its neighbours' within two, and for a verb its clause.

Built from the shared :class:`~decomplex_bt.nlu.features.DocFeatures`: what
each token shows its neighbours, the opener of a verb's clause
(:func:`~decomplex_bt.nlu.features.condition_cue`) with the hedges, condition
words and question marks of its sentence, and the prepositions and adverbs a
verb governs.
"""

from __future__ import annotations

from decomplex_bt.nlu.features import NEIGHBOUR_OFFSETS, DocFeatures, condition_cue
from decomplex_bt.nlu.lexicon import CONDITION_MARKS, HEDGES, verb_classes

_PAD_VIEW: dict[int, tuple[str, ...]] = {off: (f"{off}:pad",) for off in NEIGHBOUR_OFFSETS}
"""What the task CRF sees of a neighbour beyond the edge of the text."""


def _clause_view(words: list[str], i: int, sentence_start: int, sentence: set[str]) -> list[str]:
    """What a verb's clause and sentence say about it being a condition or a plain statement.

    A copula is a check_state task in "provided the kids are in bed" or "the
    keys might be in the hall" but not in "the keys are in the hall"; the cue
    opening the clause (:func:`~decomplex_bt.nlu.features.condition_cue`) and the hedges, condition words
    and question marks of the sentence tell these apart.
    """
    cue = condition_cue(words, sentence_start, i)
    view = ["clause_cue=" + (cue or "none")]
    if sentence & HEDGES:
        view.append("sent_hedge")
    if sentence & CONDITION_MARKS:
        view.append("sent_cond")
    if "?" in sentence:
        view.append("sent_question")
    return view


_OBJECT_CLASSES = ("lex:appliance", "lex:openable", "lex:person", "lex:object", "lex:place")
"""The lexicon classes of a verb's object, most telling first (a fridge is an appliance before a place)."""


def _object_class(df: DocFeatures, child: int) -> str:
    """What kind of thing a verb's object is by the lexicon: appliance, openable, person, object, place, pron or other."""
    if df.pos[child] == "PRON":
        return "pron"
    return next((c[4:] for c in _OBJECT_CLASSES if c in df.own[child]), "other")


def _verb_view(df: DocFeatures, i: int) -> list[str]:
    """The prepositions and adverbs a verb governs, and the kind of thing its object is.

    "take the basket to the laundry room" is bringing but "take the basket out"
    is taking: the destination ("to", "into") tells the two apart. "put the
    kettle on" (an appliance) is switching, "put the cup on" placing; "get a
    minute" (no thing) is no taking.
    """
    view = []
    for child in df.children[i]:
        dep = df.deps[child]
        if dep == "prep":
            view.append("cprep=" + df.words[child])
        elif dep == "advmod":
            view.append("cadv=" + df.words[child])
        elif dep == "dobj":
            view.append("cobj=" + _object_class(df, child))
    return view


_PRONOUN_OBJECTS = frozenset({"it", "them", "one", "that", "this", "these", "those"})


def _class_view(df: DocFeatures, i: int, verbs: list[int]) -> list[str]:
    """A verb's lexicon classes with its particle, and the classes of the verbs around it in its sentence.

    Back-off past word identity: "power down" and "shut off" show
    ``vprt=switching|down`` whatever the verb; "grab the cup and bring it"
    shows ``nv=bringing`` and ``nv_pron`` on "grab" (taking, the bring carries
    it on), where a "grab the cup" alone is bringing. An infinitive shows the
    subject of the verb it complements (``hsubj=noun``: "the dog needs to go out"
    is no command).
    """
    view: list[str] = []
    own = verb_classes(df.lemmas[i])
    for child in df.children[i]:
        if df.deps[child] == "prt":
            view.extend(f"vprt={c}|{df.words[child]}" for c in own or ("none",))
    k = verbs.index(i) if df.pos[i] == "VERB" else -1
    if k >= 0 and k + 1 < len(verbs):
        j = verbs[k + 1]
        view.extend("nv=" + c for c in verb_classes(df.lemmas[j]) or ("none",))
        if any(df.deps[c] == "dobj" and df.words[c] in _PRONOUN_OBJECTS for c in df.children[j]):
            view.append("nv_pron")
    elif k >= 0:
        view.append("nv=last")
    if k > 0:
        view.extend("pv=" + c for c in verb_classes(df.lemmas[verbs[k - 1]]) or ("none",))
    if df.deps[i] == "xcomp" and df.ancestors[i]:
        # "the dog needs to go out", "Anna wants to borrow it": whose wish the verb is
        head = df.ancestors[i][0]
        view.extend("h" + a for a in df.own[head] if a.startswith("subj="))
    return view


_NOT_TASK_WORDS = frozenset({"NOUN", "PROPN", "DET", "PRON", "NUM", "PUNCT"})
"""Parts of speech that are never a verbless command's task word (its theme, goal, ...)."""


def task_items(df: DocFeatures) -> list[list[str]]:
    """Items of the task CRF, one per token: own attributes plus the neighbours' (prefixed by offset).

    A verbless sentence ("lamp off", "remote to the sofa") marks each of its
    tokens ``noverb``, and its other words (not nouns, pronouns, determiners)
    also with their lemma (``noverb|l=to``: the CRF has no conjunctions of its
    own): its task word is a particle or a preposition. A verb or
    an auxiliary of a task class makes a sentence not verbless: in "is the
    porch light on" the copula is the (check_state) task, and "on" no switching;
    a modal alone ("could you lamp off") does not.
    """
    n = len(df.words)
    views = df.views
    bounds = list(zip(df.sentence_starts, df.sentence_ends))
    sentence_words = [set(df.words[lo:hi]) for lo, hi in bounds]
    sentence_verbs = [[i for i in range(lo, hi) if df.pos[i] == "VERB"] for lo, hi in bounds]
    verbless = [
        not any(verb_classes(df.lemmas[i]) for i in range(lo, hi) if df.pos[i] in ("VERB", "AUX")) for lo, hi in bounds
    ]
    items = []
    for i in range(n):
        item = df.own[i].copy()
        for off in NEIGHBOUR_OFFSETS:
            j = i + off
            item += views[j][off] if 0 <= j < n else _PAD_VIEW[off]
        sentence = df.sentence_of[i]
        if df.pos[i] in ("AUX", "VERB"):
            item.extend(_clause_view(df.words, i, df.sentence_starts[sentence], sentence_words[sentence]))
            item.extend(_verb_view(df, i))
            item.extend(_class_view(df, i, sentence_verbs[sentence]))
        if verbless[sentence]:
            item.append("noverb")
            if df.pos[i] not in _NOT_TASK_WORDS:
                item.append("noverb|l=" + df.lemmas[i])
        items.append(item)
    return items


_IDENTITY_KEYS = ("w=", "l=", "suf=")


def without_word_identity(df: DocFeatures, items: list[list[str]]) -> list[list[str]]:
    """``items`` with the word, lemma and suffix of every verb and auxiliary removed.

    A training copy of this kind makes the CRF learn task words from their
    lexicon class and syntax too, not only from their identity (with L1
    regularisation a class feature that always co-occurs with a known word
    gets no weight), so verbs the corpus lacks ("unlock", "snatch") are found.
    """
    return [
        [a for a in item if not a.startswith(_IDENTITY_KEYS)] if df.pos[i] in ("VERB", "AUX") else item
        for i, item in enumerate(items)
    ]

