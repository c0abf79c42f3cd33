"""Spelling repair before the parse: "plese brng me the watter bottle" → "please bring me the water bottle".

The CRFs lean on word identity, so a typo in a verb or a noun ("brng",
"kitchn") hides the task or the argument. :class:`SpellingRepair` looks at
each word of the instruction that nobody knows and, when a known word is one
or two edits away, puts that word in its place, keeping the case and every
character around it. What it changed comes back as :class:`RepairedText`:
both texts and one :class:`Correction` per word, with offsets in both texts
and a confidence; planning asks the user about a correction whose confidence
is low (:mod:`decomplex_bt.planning.confirmation`).

What counts as known:

- the robot's word list, :data:`WORDS_FILE` (package data): every word of the
  training corpus, the lexicon's words (:mod:`decomplex_bt.nlu.lexicon`) and
  spaCy's English function words, with their corpus counts and the corpus'
  word pairs (counts of two words in a row). It is written at build time by
  :func:`write_word_list` (``python -m decomplex_bt.corpus.words``): the running
  robot reads the file and never imports the corpus;
- a general English dictionary (the one symspellpy ships, 82,765 words): a real
  English word the corpus never showed ("credenza", "reboot") is left alone;
- the names, types and synonyms of the world's places, objects and people
  (:func:`world_words`), when they are given.

Only words of the robot's list (and the world's words) are proposed as
corrections. A word is never touched when it is known, shorter than
:data:`MIN_LENGTH` letters, written with a digit, an apostrophe or a hyphen
attached, in mixed case ("iPhone"), or capitalised in the middle of a
sentence (a name). Words of up to seven letters may be one edit away (an
insertion, deletion, substitution or swap of two neighbours), longer ones two.
The result is deterministic: ties are broken by the candidate's spelling.

Confidence of a correction = closeness x share. Closeness is ``1 - edits /
letters`` of the word written; share is the candidate's weight over the sum
of the weights of every candidate as close, where a weight is the word's
corpus count times one plus the counts of it after the previous word and
before the next one ("trun on": "turn on" is common, "run on" is not).
"""

from __future__ import annotations

import re
from collections import Counter
from collections.abc import Iterable
from dataclasses import dataclass, field, replace
from functools import lru_cache
from importlib import resources
from pathlib import Path

from symspellpy import SymSpell, Verbosity

from decomplex_bt.contract.errors import ModelError
from decomplex_bt.contract.interpretation import Correction, Span, Task
from decomplex_bt.contract.world import WorldModel

WORDS_FILE = Path(__file__).resolve().parent.parent / "models" / "words.txt"
"""The robot's word list (package data): ``word<TAB>count`` lines, then ``word word<TAB>count`` pairs."""

MIN_LENGTH = 4
"""Words shorter than this are corrected only by swapping two neighbouring letters ("teh" → "the"):
three letters are too few to tell any other typo from another word; two or fewer are never touched."""

MIN_SWAP_LENGTH = 3
"""Words of this many letters (up to :data:`MIN_LENGTH`) may be corrected by a swap of two neighbours."""

LONG_WORD = 8
"""Words of at least this many letters may be two edits away from their correction (shorter ones: one)."""

WORLD_WORD_COUNT = 50
"""A world's name, type or synonym weighs as if the corpus showed it this many more times."""

MIN_PAIR_COUNT = 2
"""Word pairs seen fewer times than this in the corpus are left out of the word list (keeps it small)."""

TYPO_MAX_COUNT = 10
"""A corpus word seen at most this often may be one of the corpus' own typos (:func:`corpus_typos`)."""

TYPO_RATIO = 10
"""... when a word one edit away is seen this many times as often."""

ENGLISH_DICTIONARY = "frequency_dictionary_en_82_765.txt"
"""The general English word list shipped inside the symspellpy package (known words, never proposed)."""

_WORD = re.compile(r"[A-Za-z]+")
"""A word of the text as the repair sees it (the word list is built with the same pattern)."""

_ATTACHED = re.compile(r"[\d_\-]|['’][A-Za-z]")
"""What, right after a word, makes it part of something else ("2nd", "t-shirt", "kitchn's", "don't")."""

_ATTACHED_BEFORE = re.compile(r"(?:[\d_\-]|[A-Za-z]['’])$")
"""What, right before a word, makes it part of something else ("4kitchn", "x-ray", "o'clock")."""

_SENTENCE_START = re.compile(r"(?:^|[.!?;:]\s*|\n\s*)[\"'“‘(\[]*$")
"""What stands before a word that starts a sentence (a capital there is no sign of a name)."""

_LOOK_BACK = 40
"""How many characters before a word :data:`_SENTENCE_START` looks at (``^`` still means the text's start)."""


@dataclass(frozen=True)
class RepairedText:
    """What :meth:`SpellingRepair.repair` did to one text: both texts and each correction, in text order."""

    original: str
    corrected: str
    corrections: tuple[Correction, ...] = ()

    @property
    def changed(self) -> bool:
        """True when at least one word was corrected."""
        return bool(self.corrections)

    def to_corrected(self, offset: int) -> int:
        """The offset in the corrected text of the character at ``offset`` in the original one.

        An offset inside a corrected word maps to the same distance into its
        correction (clipped to it); an end offset maps past it.
        """
        shift = 0
        for c in self.corrections:
            if offset < c.start:
                break
            if offset < c.end:
                return c.corrected_start + min(offset - c.start, len(c.corrected))
            shift = c.corrected_end - c.end
        return offset + shift

    def to_original(self, offset: int) -> int:
        """The offset in the original text of the character at ``offset`` in the corrected one."""
        shift = 0
        for c in self.corrections:
            if offset < c.corrected_start:
                break
            if offset < c.corrected_end:
                return c.start + min(offset - c.corrected_start, len(c.original))
            shift = c.end - c.corrected_end
        return offset + shift

    def moved_tasks(self, tasks: Iterable[Task]) -> list[Task]:
        """``tasks`` annotated on the original text, with every span moved into the corrected text.

        The evaluation scores a repaired instruction this way: the gold
        annotation follows the corrections, the predictions stay as parsed.
        """
        if not self.changed:
            return list(tasks)

        def span(start: int, end: int) -> Span:
            a, b = self.to_corrected(start), self.to_corrected(end)
            return Span(self.corrected[a:b], a, b)

        out = []
        for task in tasks:
            arguments = []
            for arg in task.arguments:
                moved = span(arg.start, arg.end)
                arguments.append(replace(arg, text=moved.text, start=moved.start, end=moved.end))
            out.append(replace(task, lexical_unit=span(task.lexical_unit.start, task.lexical_unit.end), arguments=arguments))
        return out


def _words(text: str) -> list[str]:
    return [w.lower() for w in _WORD.findall(text)]


def count_words(texts: Iterable[str], extra: Iterable[str] = ()) -> tuple[Counter[str], Counter[tuple[str, str]]]:
    """The word and word-pair counts of ``texts`` (lower case); each word of ``extra`` counts once more."""
    words: Counter[str] = Counter()
    pairs: Counter[tuple[str, str]] = Counter()
    for text in texts:
        seen = _words(text)
        words.update(seen)
        pairs.update(zip(seen, seen[1:]))
    for word in extra:
        for w in _words(word):
            words[w] += 1
    return words, pairs


def lexicon_words() -> set[str]:
    """Every word the lexicon lists, spaCy's English function words and the contractions its tokenizer
    splits when written without the apostrophe ("theyre", "dont"): known without the corpus."""
    from spacy.lang.en.stop_words import STOP_WORDS
    from spacy.lang.en.tokenizer_exceptions import TOKENIZER_EXCEPTIONS

    from decomplex_bt.graph import CONDITION_PHRASES
    from decomplex_bt.nlu import lexicon

    out: set[str] = set(STOP_WORDS) | {w for w in TOKENIZER_EXCEPTIONS if w.isalpha() and w.islower()}
    for verbs in lexicon.TASK_VERBS.values():
        out |= verbs
    for name in dir(lexicon):
        value = getattr(lexicon, name)
        if name.isupper() and isinstance(value, frozenset):
            out |= value
    for phrase in CONDITION_PHRASES:
        out.update(phrase)
    return {w for word in out for w in _words(word)}


def corpus_typos(words: Counter[str], known: frozenset[str] | set[str]) -> set[str]:
    """The words of a corpus that look like its own typos (the corpus keeps a few on purpose: "teh tv").

    One is in neither ``known`` (the English dictionary and the lexicon) nor
    shorter than :data:`MIN_SWAP_LENGTH`, seen at most :data:`TYPO_MAX_COUNT`
    times, and one edit from a word seen :data:`TYPO_RATIO` times as often.
    """
    index = _index(dict(words))
    out = set()
    for word, count in words.items():
        if word in known or len(word) < MIN_SWAP_LENGTH or count > TYPO_MAX_COUNT:
            continue
        near = index.lookup(word, Verbosity.ALL, max_edit_distance=1, transfer_casing=False)
        if any(s.term != word and words[s.term] >= TYPO_RATIO * count for s in near):
            out.add(word)
    return out


def write_word_list(texts: Iterable[str], path: str | Path = WORDS_FILE) -> Path:
    """Write the robot's word list: the words of ``texts`` (the training corpus) and the lexicon's.

    The corpus' own typos (:func:`corpus_typos`) are left out, so that they
    are corrected too. Called at build time (``python -m
    decomplex_bt.corpus.words``); the output is the same bytes for the same texts.
    """
    lexicon = lexicon_words()
    words, pairs = count_words(texts, sorted(lexicon))
    typos = corpus_typos(words, english_words() | lexicon)
    words = Counter({w: n for w, n in words.items() if w not in typos})
    pairs = Counter({(a, b): n for (a, b), n in pairs.items() if a not in typos and b not in typos})
    lines = ["# the robot's word list for spelling repair (decomplex_bt.nlu.spelling): word<TAB>count, then pairs"]
    lines += [f"{w}\t{n}" for w, n in sorted(words.items())]
    lines += [f"{a} {b}\t{n}" for (a, b), n in sorted(pairs.items()) if n >= MIN_PAIR_COUNT]
    out = Path(path)
    out.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return out


def read_word_list(path: str | Path = WORDS_FILE) -> tuple[dict[str, int], dict[tuple[str, str], int]]:
    """The word and pair counts of a word list written by :func:`write_word_list`."""
    words: dict[str, int] = {}
    pairs: dict[tuple[str, str], int] = {}
    try:
        lines = Path(path).read_text(encoding="utf-8").splitlines()
    except OSError as exc:
        raise ModelError(f"cannot read the spelling word list {path}: {exc.strerror}; "
                         "rebuild it with `python -m decomplex_bt.corpus.words`") from None
    for lineno, line in enumerate(lines, 1):
        if not line or line.startswith("#"):
            continue
        key, _, count = line.partition("\t")
        if not count.isdigit():
            raise ModelError(f"{path}:{lineno}: malformed word list line {line!r}; "
                             "rebuild it with `python -m decomplex_bt.corpus.words`")
        first, _, second = key.partition(" ")
        if second:
            pairs[(first, second)] = int(count)
        else:
            words[first] = int(count)
    return words, pairs


@lru_cache(maxsize=1)
def english_words() -> frozenset[str]:
    """The general English dictionary's words (lower case): known, so never corrected."""
    text = (resources.files("symspellpy") / ENGLISH_DICTIONARY).read_text(encoding="utf-8")
    return frozenset(line.split(" ", 1)[0].lower() for line in text.splitlines() if line)


@lru_cache(maxsize=8)
def _name_words(names: tuple[str, ...]) -> frozenset[str]:
    """The lower-case words of ``names`` (worked out once for each of the last few worlds' names)."""
    return frozenset(w for name in names for w in _words(name.replace("_", " ")))


def world_words(world: WorldModel) -> list[str]:
    """The words of a world's names, types and synonyms ("coffee_table" gives "coffee" and "table")."""
    names: list[str] = []
    for place in world.places.values():
        names += [place.name, place.type, *place.synonyms]
    for thing in world.objects.values():
        names += [thing.name, thing.type, *thing.synonyms]
    for person in world.people.values():
        names += [person.name, *person.synonyms]
    return sorted({w for name in names for w in _words(name.replace("_", " "))})


def _max_edits(word: str) -> int:
    return 2 if len(word) >= LONG_WORD else 1


def _is_swap(written: str, word: str) -> bool:
    """True when ``word`` is ``written`` with two neighbouring letters swapped."""
    if len(written) != len(word):
        return False
    differ = [i for i, (a, b) in enumerate(zip(written, word)) if a != b]
    return len(differ) == 2 and differ[1] == differ[0] + 1 and written[differ[0]] == word[differ[1]] and written[differ[1]] == word[differ[0]]


def _same_case(written: str, word: str) -> str:
    """``word`` in the case ``written`` was in (lower, Title or UPPER)."""
    if written.isupper() and len(written) > 1:
        return word.upper()
    if written[0].isupper():
        return word[0].upper() + word[1:]
    return word


def _index(words: dict[str, int]) -> SymSpell:
    index = SymSpell(max_dictionary_edit_distance=2, prefix_length=7)
    for word, count in sorted(words.items()):
        index.create_dictionary_entry(word, max(count, 1))
    return index


@dataclass
class SpellingRepair:
    """The spelling repair stage: instruction text (and optionally the world's words) in, :class:`RepairedText` out."""

    words: dict[str, int]
    pairs: dict[tuple[str, str], int] = field(default_factory=dict)
    english: frozenset[str] = frozenset()

    def __post_init__(self) -> None:
        self._symspell = _index(self.words)
        self._with_names: dict[frozenset[str], tuple[dict[str, int], SymSpell]] = {}

    @classmethod
    def load(cls, path: str | Path = WORDS_FILE) -> SpellingRepair:
        """The repair over the shipped word list (or the one at ``path``) and the English dictionary."""
        words, pairs = read_word_list(path)
        return cls(words=words, pairs=pairs, english=english_words())

    def _lists(self, names: frozenset[str]) -> tuple[dict[str, int], SymSpell]:
        """The word counts and index with a world's words added (kept for the last few worlds)."""
        if not names:
            return self.words, self._symspell
        if names not in self._with_names:
            counts = dict(self.words)
            for name in names:
                counts[name] = counts.get(name, 0) + WORLD_WORD_COUNT
            if len(self._with_names) >= 8:
                self._with_names.pop(next(iter(self._with_names)))
            self._with_names[names] = (counts, _index(counts))
        return self._with_names[names]

    def _weight(self, counts: dict[str, int], word: str, before: str | None, after: str | None) -> float:
        context = 1 + (self.pairs.get((before, word), 0) if before else 0) + (self.pairs.get((word, after), 0) if after else 0)
        return counts.get(word, 1) * context

    def _best(
        self, word: str, counts: dict[str, int], index: SymSpell, before: str | None, after: str | None
    ) -> tuple[str, float] | None:
        """The correction of an unknown lower-case ``word`` and its confidence, or None when nothing is close."""
        found = index.lookup(word, Verbosity.ALL, max_edit_distance=_max_edits(word), transfer_casing=False)
        if len(word) < MIN_LENGTH:
            found = [s for s in found if _is_swap(word, s.term)]
        if not found:
            return None
        nearest = min(s.distance for s in found)
        close = sorted(
            ((self._weight(counts, s.term, before, after), s.term) for s in found if s.distance == nearest),
            key=lambda item: (-item[0], item[1]),
        )
        weight, best = close[0]
        share = weight / sum(w for w, _ in close)
        return best, round((1 - nearest / len(word)) * share, 4)

    def repair(self, text: str, names: Iterable[str] = ()) -> RepairedText:
        """``text`` with its unknown words corrected (case and everything else kept); see the module doc."""
        known_names = _name_words(tuple(names))
        counts, index = self._lists(known_names)
        matches = list(_WORD.finditer(text))
        lowered = [m[0].lower() for m in matches]
        corrections: list[Correction] = []
        pieces: list[str] = []
        pos = shift = 0
        for k, m in enumerate(matches):
            written = m[0]
            if not self._candidate(text, m, lowered[k], known_names):
                continue
            before = lowered[k - 1] if k else None
            after = lowered[k + 1] if k + 1 < len(matches) else None
            best = self._best(lowered[k], counts, index, before, after)
            if best is None:
                continue
            word, confidence = best
            lowered[k] = word  # the next word's context is the corrected one
            corrected = _same_case(written, word)
            start, end = m.span()
            corrections.append(Correction(
                original=written, corrected=corrected, start=start, end=end,
                corrected_start=start + shift, corrected_end=start + shift + len(corrected), confidence=confidence,
            ))
            pieces += [text[pos:start], corrected]
            pos = end
            shift += len(corrected) - len(written)
        if not corrections:
            return RepairedText(original=text, corrected=text)
        pieces.append(text[pos:])
        return RepairedText(original=text, corrected="".join(pieces), corrections=tuple(corrections))

    def _candidate(self, text: str, m: re.Match[str], word: str, names: frozenset[str]) -> bool:
        """True when the word at ``m`` may be corrected (see the module doc for what is left alone)."""
        written = m[0]
        if len(written) < MIN_SWAP_LENGTH or word in names or word in self.words or word in self.english:
            return False
        start, end = m.span()
        if _ATTACHED_BEFORE.search(text, max(0, start - 2), start) or _ATTACHED.match(text, end):
            return False
        if not (written.islower() or written.isupper() or written[1:].islower()):
            return False  # mixed case: a product or a name
        if written[0].isupper() and not written.isupper() and not _SENTENCE_START.search(text, max(0, start - _LOOK_BACK), start):
            return False  # capitalised mid-sentence: a name
        return True

