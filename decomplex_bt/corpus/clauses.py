"""Clause builders: one imperative per task type, in several verbs and phrasings, with argument slots.

:class:`Composer` draws every choice from one seeded random generator, so a
seed fixes the corpus. A builder returns a :class:`Clause` whose items carry
the task's lexical unit and arguments, and what it named (for "it", "them",
"there" later on).
"""

from __future__ import annotations

import random
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TypeVar

from decomplex_bt.corpus import vocabulary as V
from decomplex_bt.corpus.composition import Clause, Item, Mention, Piece, TaskSpec

T = TypeVar("T")


@dataclass
class Wrapper:
    """A politeness frame around an imperative: words before, verb form, sentence end."""

    before: tuple[str, ...]
    form: str = "base"
    end: str = "."
    after: tuple[str, ...] = ()


WRAPPERS: tuple[tuple[Wrapper, int], ...] = (
    (Wrapper(()), 30),
    (Wrapper(("please",)), 8),
    (Wrapper(("could", "you"), end="?"), 6),
    (Wrapper(("can", "you"), end="?"), 5),
    (Wrapper(("would", "you"), end="?"), 2),
    (Wrapper(("could", "you", "please"), end="?"), 3),
    (Wrapper(("can", "you", "please"), end="?"), 2),
    (Wrapper(("I'd", "like", "you", "to")), 3),
    (Wrapper(("I", "need", "you", "to")), 3),
    (Wrapper(("I", "want", "you", "to")), 2),
    (Wrapper(("would", "you", "mind"), form="ing", end="?"), 3),
    (Wrapper(("do", "me", "a", "favour", "and")), 1),
    (Wrapper(("hey", "robot", ",")), 2),
    (Wrapper(("robot", ",")), 1),
    (Wrapper(("I'd", "be", "grateful", "if", "you", "could")), 1),
    (Wrapper((), after=(",", "please")), 3),
    (Wrapper(("go", "ahead", "and")), 1),
    (Wrapper(("be", "a", "dear", "and")), 1),
    (Wrapper(("when", "you", "have", "a", "moment", ",")), 1),
    (Wrapper(("would", "you", "be", "so", "kind", "as", "to"), end="?"), 1),
    (Wrapper(("could", "I", "ask", "you", "to"), end="?"), 1),
    (Wrapper(("I'd", "appreciate", "it", "if", "you", "could")), 1),
    (Wrapper(("please", "could", "you"), end="?"), 1),
    (Wrapper(("hey", ",", "can", "you"), end="?"), 1),
    (Wrapper(("mind",), form="ing", end="?"), 1),
    (Wrapper(("can", "you", "do", "me", "a", "favour", "and"), end="?"), 1),
    (Wrapper(("can", "u"), end="?"), 1),
    (Wrapper(("pls",)), 1),
    (Wrapper((), after=(",", "thanks")), 1),
    (Wrapper(("please",), after=(",", "thank", "you")), 1),
    (Wrapper(("I", "would", "like", "you", "to")), 1),
    (Wrapper(("you", "need", "to")), 1),
    (Wrapper(("try", "and")), 1),
)


class Composer:
    """Draws words and builds clauses from one random generator (so a seed fixes the corpus)."""

    def __init__(self, rng: random.Random) -> None:
        self.rng = rng
        #: whether a politeness frame may open the next clause (not after "..., and then")
        self.frames_allowed = True

    # ------------------------------------------------------------------ choices
    def chance(self, p: float) -> bool:
        """True with probability ``p``."""
        return self.rng.random() < p

    def pick(self, options: Sequence[T]) -> T:
        """One of ``options``, uniformly."""
        return self.rng.choice(list(options))

    def weighted(self, options: Sequence[tuple[T, int]]) -> T:
        """One of ``(option, weight)`` pairs, by weight."""
        return self.rng.choices([o for o, _ in options], weights=[w for _, w in options])[0]

    # ---------------------------------------------------------------- phrases
    def noun_phrase(self, thing: V.Thing, indefinite: bool | None = None, avoid: Sequence[str] = ()) -> tuple[str, bool]:
        """'the red mug', 'a pen', 'some milk', "Anna's phone": the text and whether it is indefinite."""
        adjectives = [a for a in thing.adjectives if a not in avoid]
        adjective = self.pick(adjectives) + " " if adjectives and self.chance(0.3) else ""
        if indefinite is None:
            indefinite = thing in V.OBJECTS and self.chance(0.25)
        if indefinite:
            if thing.mass or thing.plural:
                det = "some"
            else:
                det = "an" if (adjective or thing.noun)[0] in "aeiou" else "a"
        elif self.chance(0.18):
            det = self.pick(V.POSSESSORS)
        else:
            det = "the"
        return f"{det} {adjective}{thing.noun}", indefinite

    def place_phrase(self, place: V.Thing, prep: str | None = None) -> str:
        """'on the desk', 'in the top drawer', "in Tom's bedroom"."""
        adjective = self.pick(place.adjectives) + " " if place.adjectives and self.chance(0.25) else ""
        personal = place.noun.endswith(("bedroom", "desk", "office", "study", "wardrobe", "bed", "drawer", "guest room"))
        det = self.pick(("my", "Anna's", "Tom's", "our")) if personal and self.chance(0.15) else "the"
        return f"{prep or place.prep} {det} {adjective}{place.noun}"

    def any_place(self) -> V.Thing:
        """A surface, container or room to find or test something in."""
        return self.pick(self.weighted(((V.SURFACES, 5), (V.CONTAINERS, 3), (V.ROOMS, 3))))

    def place_for(self, thing: V.Thing | None, pool: Sequence[V.Thing] | None = None) -> V.Thing:
        """A place for ``thing``: mostly one where such a thing is kept (milk: the fridge), else any of ``pool``."""
        candidates = pool if pool is not None else V.SURFACES + V.CONTAINERS + V.ROOMS
        homes = [p for p in candidates if thing is not None and p.noun in V.HOMES.get(thing.noun, ())]
        if homes and self.chance(0.75):
            return self.pick(homes)
        return self.pick(pool) if pool is not None else self.any_place()

    def person(self) -> str:
        """Someone other than the user."""
        return self.pick(V.PEOPLE)

    def new_theme(self, spec: TaskSpec, things: Sequence[V.Thing], indefinite: bool | None = None) -> Mention:
        """A fresh noun phrase for one of ``things`` as the theme of ``spec``."""
        thing = self.pick(things)
        text, indef = self.noun_phrase(thing, indefinite)
        return Mention(thing, Piece(text, spec, "theme"), indef)

    # ---------------------------------------------------------------- pronouns
    @staticmethod
    def pronoun(m: Mention, spec: TaskSpec, role: str = "theme", one: bool = False, subject: bool = False) -> Piece:
        """A pro-form for ``m`` in ``role`` of ``spec``, resolved to the first mention."""
        if one and m.indefinite and not m.thing.plural and not m.thing.mass:
            word = "one"
        elif subject and m.thing.plural:
            word = "they"
        else:
            word = m.thing.pronoun
        return Piece(word, spec, role, antecedent=m.piece)

    @staticmethod
    def there(m: Mention, spec: TaskSpec, role: str = "location") -> Piece:
        """"there" for a place named before, resolved to that place phrase."""
        return Piece("there", spec, role, antecedent=m.piece)

    def theme_of(self, spec: TaskSpec, ref: Mention | None, things: Sequence[V.Thing]) -> tuple[Piece, Mention]:
        """The theme piece: a pronoun for ``ref`` if given, else a fresh noun phrase."""
        if ref is not None:
            return self.pronoun(ref, spec), ref
        m = self.new_theme(spec, things)
        return m.piece, m

    @staticmethod
    def lu(spec: TaskSpec, word: str) -> Piece:
        """The lexical unit of ``spec``."""
        return Piece(word, spec)

    def verb_word(self, v: V.Verb, form: str) -> str:
        """The verb in the form a frame asks for ("bring" or "bringing")."""
        return v.ing if form == "ing" else v.base

    # --------------------------------------------------------------- clauses
    def motion(self, spec: TaskSpec, form: str = "base") -> Clause:
        """"go to the kitchen", "turn left", "come back to me", "walk through the hall to the study"."""
        spec.type = "motion"
        if self.chance(0.08):
            turn = self.lu(spec, self.verb_word(self.pick((V.verb("turn"), V.verb("go", "going"))), form))
            return Clause([turn, Piece(self.pick(V.DIRECTIONS), spec, "direction")])
        v = self.pick(V.MOTION_VERBS)
        word = self.lu(spec, self.verb_word(v, form))
        if self.chance(0.08):
            come = self.lu(spec, self.verb_word(V.verb("come", "coming"), form))
            return Clause([come, "back", Piece("to me", spec, "goal")])
        room = self.pick(V.ROOMS)
        prep = "out to" if room.prep == "on" and v.base in ("go", "head", "walk") else "to"
        if prep == "to" and self.chance(0.2) and v.base in ("go", "walk", "come", "head", "move"):
            prep = "into"
        goal = Piece(self.place_phrase(room, prep), spec, "goal")
        extra: list[Item] = ["back"] if v.base in ("go", "come", "head") and self.chance(0.15) else []
        if not extra and self.chance(0.08):
            way = self.pick([r for r in V.ROOMS if r.noun in ("hallway", "hall", "living room", "kitchen", "garden") and r is not room])
            extra = [Piece(self.place_phrase(way, self.pick(("through", "via"))), spec, "path")]
        return Clause([word, *extra, goal, *self.manner(spec)], place=Mention(room, goal))

    def manner(self, spec: TaskSpec) -> list[Item]:
        """Now and then a manner adverb at the end of a clause ("carefully", "quickly")."""
        return [Piece(self.pick(V.MANNERS), spec, "manner")] if self.chance(0.04) else []

    def bringing(self, spec: TaskSpec, form: str = "base", ref: Mention | None = None) -> Clause:
        """"bring me the mug", "give it to Anna", "fetch the pen from the desk for me", "carry it to the kitchen"."""
        spec.type = "bringing"
        theme, m = self.theme_of(spec, ref, V.OBJECTS)
        # A thing referred back to was found or seen somewhere: no new source for it.
        style = self.pick(("me", "me", "to_person", "for_me", "to_place") + (("from",) if ref is None else ()))
        if style == "me" and ref is None:
            v = self.pick(V.BRINGING_VERBS + (V.verb("hand"), V.verb("pass"), V.verb("give", "giving")))
            ben = Piece(self.pick(("me", "me", "me", self.person())), spec, "beneficiary")
            return Clause([self.lu(spec, self.verb_word(v, form)), ben, theme], theme=m)
        if style in ("me", "to_person"):
            v = self.pick(V.GIVING_VERBS)
            ben = Piece("to " + self.pick(("me", "me", self.person())), spec, "beneficiary")
            over = ["over"] if v.base == "bring" and self.chance(0.2) else []
            return Clause([self.lu(spec, self.verb_word(v, form)), theme, *over, ben], theme=m)
        if style == "for_me":
            v = self.pick(V.BRINGING_VERBS)
            ben = Piece("for " + self.pick(("me", "me", self.person())), spec, "beneficiary")
            return Clause([self.lu(spec, self.verb_word(v, form)), theme, ben], theme=m)
        if style == "from":
            v = self.pick(V.BRINGING_VERBS)
            place = self.place_for(m.thing, V.SURFACES + V.CONTAINERS + V.ROOMS)
            src = Piece(self.place_phrase(place, "from"), spec, "source")
            items: list[Item] = [self.lu(spec, self.verb_word(v, form)), theme, src]
            if self.chance(0.4):
                items.append(Piece("for me", spec, "beneficiary"))
            return Clause(items, theme=m, place=Mention(place, src))
        v = self.pick(V.CARRYING_VERBS)
        place = self.pick(V.ROOMS + V.DESTINATIONS)
        goal = Piece(self.place_phrase(place, "to"), spec, "goal")
        return Clause([self.lu(spec, self.verb_word(v, form)), theme, goal], theme=m, place=Mention(place, goal))

    def taking(self, spec: TaskSpec, form: str = "base", ref: Mention | None = None) -> Clause:
        """"take the book", "pick it up", "grab the keys off the shelf"."""
        spec.type = "taking"
        v = self.pick(V.TAKING_VERBS)
        if v.base == "remove" and ref is not None:
            v = V.TAKING_VERBS[0]  # "remove" wants a source, and a thing referred back to has none
        theme, m = self.theme_of(spec, ref, V.OBJECTS)
        word = self.lu(spec, self.verb_word(v, form))
        items: list[Item]
        if v.particle:
            items = [word, theme, v.particle] if ref is not None or self.chance(0.3) else [word, v.particle, theme]
        else:
            items = [word, theme]
        place = None
        if v.base == "remove" or self.chance(0.45 if ref is None else 0.05):
            place_thing = self.place_for(m.thing, V.SURFACES + V.CONTAINERS)
            prep = "from" if place_thing.prep == "in" or self.chance(0.6) else "off"
            if place_thing.prep == "in" and self.chance(0.3):
                prep = "out of"
            src = Piece(self.place_phrase(place_thing, prep), spec, "source")
            items.append(src)
            place = Mention(place_thing, src)
        return Clause(items, theme=m, place=place)

    def placing(self, spec: TaskSpec, form: str = "base", ref: Mention | None = None, goal_ref: Mention | None = None) -> Clause:
        """"put the mug on the table", "leave it there", "drop the keys into the bowl"."""
        spec.type = "placing"
        theme, m = self.theme_of(spec, ref, V.OBJECTS)
        v = self.pick(V.PLACING_VERBS)
        if v.base == "hang" and m.thing.noun not in V.HANGABLE:
            v = V.PLACING_VERBS[0]
        items: list[Item] = [self.lu(spec, self.verb_word(v, form)), theme]
        if v.base in ("put", "place", "set") and self.chance(0.15):
            items.append("back")
        if goal_ref is not None:
            items.append(self.there(goal_ref, spec, "goal"))
            return Clause(items, theme=m)
        place = self.place_for(m.thing, V.SURFACES + V.CONTAINERS)
        prep = place.prep
        if v.base in ("put", "place", "drop") and self.chance(0.2):
            prep = "into" if place.prep == "in" else "onto"
        goal = Piece(self.place_phrase(place, prep), spec, "goal")
        items += [goal, *self.manner(spec)]
        return Clause(items, theme=m, place=Mention(place, goal))

    def searching(
        self,
        spec: TaskSpec,
        form: str = "base",
        ref: Mention | None = None,
        area: bool | None = None,
        place_ref: Mention | None = None,
        elsewhere: bool = False,
    ) -> Clause:
        """'find the keys', 'look for them in the bedroom', 'search the drawer'.

        ``elsewhere``: the search always names a place (a negative branch that
        searches again must say where).
        """
        spec.type = "searching"
        if area is None:
            area = ref is not None and self.chance(0.35)
        if area:
            v = self.pick(V.AREA_SEARCH_VERBS)
            place = self.pick(V.CONTAINERS + V.ROOMS + V.SURFACES)
            # "look in the drawer" keeps the preposition; "search the drawer" has none.
            text = self.place_phrase(place) if v.particle else self.place_phrase(place)[len(place.prep) + 1 :]
            loc = Piece(text, spec, "location")
            items: list[Item] = [self.lu(spec, self.verb_word(v, form)), loc]
            if v.base == "check" or (v.base == "search" and self.chance(0.3)):
                if ref is not None:
                    items += ["for", self.pronoun(ref, spec)]
            return Clause(items, place=Mention(place, loc))
        v = self.pick(V.SEARCHING_VERBS)
        theme, m = self.theme_of(spec, ref, V.OBJECTS)
        pre = ["try", "to"] if v.base == "find" and form == "base" and self.chance(0.25) else []
        items = [*pre, self.lu(spec, self.verb_word(v, form)), *([v.particle] if v.particle else []), theme]
        where: Mention | None = None
        if place_ref is not None:
            items.append(self.there(place_ref, spec))
        elif elsewhere or self.chance(0.55):
            place_thing = self.place_for(m.thing)
            loc = Piece(self.place_phrase(place_thing), spec, "location")
            items.append(loc)
            where = Mention(place_thing, loc)
        return Clause(items, theme=m, place=where)

    def switching(self, spec: TaskSpec, form: str = "base", ref: Mention | None = None, state: str | None = None) -> Clause:
        """"turn on the tv", "switch it off", "start the dishwasher" (the particle is the state)."""
        spec.type = "switching"
        if state is None and ref is None and self.chance(0.12):
            theme, m = self.theme_of(spec, None, [a for a in V.APPLIANCES if a.noun in V.STARTABLE])
            v = self.pick(V.START_STOP_VERBS)
            return Clause([self.lu(spec, self.verb_word(v, form)), theme], theme=m)
        theme, m = self.theme_of(spec, ref, V.APPLIANCES)
        v = self.pick(V.SWITCHING_VERBS)
        st = Piece(state or self.pick(("on", "off")), spec, "state")
        word = self.lu(spec, self.verb_word(v, form))
        if ref is not None or self.chance(0.4):
            items: list[Item] = [word, theme, st]
        else:
            items = [word, st, theme]
        return Clause(items, theme=m)

    def opening(self, spec: TaskSpec, form: str = "base", ref: Mention | None = None) -> Clause:
        """"open the window", "open the door for Anna"."""
        spec.type = "opening"
        theme, m = self.theme_of(spec, ref, V.OPENABLES)
        items: list[Item] = [self.lu(spec, self.verb_word(V.OPENING_VERBS[0], form)), theme]
        if ref is None and self.chance(0.1):
            items.append(Piece("for " + self.pick(("me", self.person())), spec, "beneficiary"))
        return Clause(items, theme=m)

    def closing(self, spec: TaskSpec, form: str = "base", ref: Mention | None = None) -> Clause:
        """"close the fridge", "shut it again"."""
        spec.type = "closing"
        theme, m = self.theme_of(spec, ref, V.OPENABLES)
        items: list[Item] = [self.lu(spec, self.verb_word(self.pick(V.CLOSING_VERBS), form)), theme]
        if ref is not None and self.chance(0.3):
            items.append("again")
        return Clause(items, theme=m)

    def action(self, spec: TaskSpec, form: str = "base") -> Clause:
        """Any imperative task clause, types drawn with the mix of everyday requests."""
        builder = self.weighted(
            (
                (self.motion, 4),
                (self.bringing, 6),
                (self.taking, 4),
                (self.placing, 4),
                (self.searching, 3),
                (self.switching, 5),
                (self.opening, 3),
                (self.closing, 3),
            )
        )
        return builder(spec, form)

    def action_on(self, spec: TaskSpec, m: Mention, form: str = "base") -> Clause:
        """A task that acts on something named before ("it", "them"), chosen to suit what it is."""
        thing = m.thing
        if thing in V.APPLIANCES:
            return self.switching(spec, form, ref=m)
        if thing in V.OPENABLES and thing not in V.OBJECTS:
            return self.pick((self.opening, self.closing))(spec, form, ref=m)
        return self.weighted(((self.bringing, 6), (self.taking, 2), (self.placing, 3)))(spec, form, ref=m)
