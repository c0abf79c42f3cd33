"""The words of an argument: determiners, prepositions and pronouns stripped, heads matched to entities.

"the red mug on the desk" has the head "red mug" and names the place
"desk"; "my glasses" is "glasses"; "to the kitchen" is "kitchen". A head
names entities by name, type or synonym, its longest matching tail
filtered by the words before it ("red" picks the red mug).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from decomplex_bt.contract.world import WorldModel, word_forms

DETERMINERS = frozenset(
    "the a an some any this that these those my your his her our their its another other".split()
)
INDEFINITE = frozenset("a an some any another".split())
#: determiners that say whose a thing is: a world may name "my desk" as a synonym of one desk
POSSESSIVE_DETERMINERS = frozenset("my your his her our their".split())
PREPOSITIONS = frozenset(
    "to on onto in into inside from at off out of near by under over towards toward for with up down top back".split()
)
#: prepositions that introduce a place inside a noun phrase: "the mug on the desk"
PLACE_PREPOSITIONS = frozenset("on onto in into inside from at near by under".split())
SELF_WORDS = frozenset("me i myself us we".split())
HERE_WORDS = frozenset({"here"})
PRONOUNS = frozenset("it them they one ones that this those these there something".split())
PERSON_PRONOUNS = frozenset("her him she he them".split())


@dataclass(frozen=True)
class Phrase:
    """An argument's words: ``head`` names the thing, ``place`` a place named inside the phrase."""

    text: str
    head: tuple[str, ...]
    whole: tuple[str, ...]  # head with possessives kept ("maria's office")
    place: tuple[str, ...] = ()
    indefinite: bool = False
    owned: tuple[str, ...] = ()  # whole with its possessive determiner ("my desk"), when it has one

    @property
    def noun(self) -> str:
        return self.head[-1] if self.head else self.text


def parse_phrase(text: str) -> Phrase:
    """Split "the red mug on the desk" into head ("red", "mug") and place ("desk")."""
    words = re.findall(r"[a-z0-9']+", text.lower())
    indefinite = False
    i = 0
    while i < len(words) and (words[i] in DETERMINERS or words[i] in PREPOSITIONS or words[i].endswith("'s")):
        indefinite = indefinite or words[i] in INDEFINITE
        i += 1
    whole_start = i
    while whole_start > 0 and words[whole_start - 1].endswith("'s"):
        whole_start -= 1
    rest, place = words[i:], []
    for j, w in enumerate(rest):
        if j > 0 and w in PLACE_PREPOSITIONS:
            rest, place = rest[:j], _strip_leading(rest[j + 1 :])
            break
    whole = tuple(w for w in words[whole_start : i + len(rest)] if w not in DETERMINERS)
    owner = words[whole_start - 1] if whole_start > 0 and words[whole_start - 1] in POSSESSIVE_DETERMINERS else None
    return Phrase(text=text, head=tuple(rest), whole=whole, place=tuple(place), indefinite=indefinite,
                  owned=(owner, *whole) if owner and whole else ())


def _strip_leading(words: list[str]) -> list[str]:
    k = 0
    while k < len(words) and (words[k] in DETERMINERS or words[k] in PREPOSITIONS or words[k].endswith("'s")):
        k += 1
    return words[k:]


def describes(world: WorldModel, name: str, modifier: str) -> bool:
    """Whether a modifier word ("red") fits an entity's name, type, synonyms or states."""
    words: list[str] = [name]
    if name in world.objects:
        o = world.objects[name]
        words += [o.type, *o.synonyms, *o.states]
    elif name in world.places:
        p = world.places[name]
        words += [p.type, *p.synonyms]
        if p.room:
            words.append(p.room)
    tokens = {t for w in words for t in re.split(r"[\s_\-]+", w.lower())}
    return bool(word_forms(modifier) & tokens)


def match_words(world: WorldModel, words: tuple[str, ...]) -> list[str]:
    """Entities a run of words names: the whole run, else its longest matching tail filtered by the rest."""
    if not words:
        return []
    found = world.entities_matching(" ".join(words))
    if found:
        return found
    for k in range(1, len(words)):
        found = world.entities_matching(" ".join(words[k:]))
        if found:
            fitting = [c for c in found if all(describes(world, c, m) for m in words[:k])]
            return fitting or found
    return []


def is_pronoun(phrase: Phrase) -> bool:
    """An argument that is only a pronoun (co-reference left it unresolved) or nothing at all."""
    return not phrase.head or (len(phrase.head) == 1 and phrase.head[0] in PRONOUNS)
