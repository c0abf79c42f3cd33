"""Grounding: tie each task's arguments to world entities, asking when the instruction does not say.

An argument's ``value`` (its text after co-reference) is stripped of
determiners, possessives and prepositions ("to the kitchen" → "kitchen") and
matched by name, type or synonym; modifiers pick among matches ("the red
mug"), a place named in the phrase or in the task ("the mug on the desk",
"take the mug from the desk") narrows which object is meant, and the object
narrows which place is meant ("look for the pen on the table": the table in
the pen's room). "me"/"I" is the person ``user``. What stays unknown,
ambiguous or missing becomes a :class:`~decomplex_bt.planning.questions.Question`
for the Answerer; no answer raises :class:`GroundingError`. Nothing the
instruction says is dropped: two different arguments of one role that the
language stage did not split into tasks of their own are a question (which
one?), and a role the task type has no use for ("switch the lamp to me") is
a rejection that names the words (see :meth:`Grounder.usable_arguments`).
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

from decomplex_bt.contract.errors import GroundingError
from decomplex_bt.contract.extensions import TASK_TYPE_SPECS
from decomplex_bt.contract.interpretation import MOTION_ROLES, Argument, Task
from decomplex_bt.contract.motion import RelativeMotion, WhichWay, relative_motion
from decomplex_bt.contract.world import WorldModel, normalize, word_forms
from decomplex_bt.planning import state as st
from decomplex_bt.planning.phrases import (
    DETERMINERS,
    HERE_WORDS,
    PERSON_PRONOUNS,
    PREPOSITIONS,
    PRONOUNS,
    SELF_WORDS,
    Phrase,
    describes,
    is_pronoun,
    match_words,
    parse_phrase,
)
from decomplex_bt.planning.questions import Answerer, Question
from decomplex_bt.planning.wording import described, human

ON_WORDS = frozenset("on up start started running".split())
OFF_WORDS = frozenset("off down out stop stopped".split())
#: switching verbs that say the state by themselves ("start the kettle")
VERB_STATES = {"start": "on", "activate": "on", "boot": "on", "stop": "off", "deactivate": "off", "kill": "off"}

#: task types that need a theme, and the verb that asks for it
THEME_VERBS = {
    "bringing": "bring",
    "taking": "take",
    "placing": "put",
    "searching": "look for",
    "check_state": "check",
    "switching": "switch",
    "opening": "open",
    "closing": "close",
}

#: the roles each task type can use; an argument of another role would be ignored, so it is refused instead
USABLE_ROLES: dict[str, frozenset[str]] = {
    "motion": frozenset({"goal", "theme", "beneficiary", "location", "source", *MOTION_ROLES}),
    "bringing": frozenset({"theme", "beneficiary", "goal", "source", "location"}),
    "taking": frozenset({"theme", "source", "goal", "beneficiary", "location"}),
    "placing": frozenset({"theme", "goal", "source", "location"}),
    "searching": frozenset({"theme", "location", "source", "goal"}),
    "check_state": frozenset({"theme", "location", "state"}),
    "switching": frozenset({"theme", "state", "location"}),
    "opening": frozenset({"theme", "location"}),
    "closing": frozenset({"theme", "location"}),
}

#: roles whose value is an entity (``state`` stays a word)
ENTITY_ROLES = ("theme", "goal", "source", "beneficiary", "location")
PLACE_ROLES = ("source", "location")


@dataclass
class GroundedTask:
    """A task with its arguments tied to world entities (``roles``) and the words they came from.

    ``motion`` is what a relative motion ("back up a little") amounts to: a
    motion task with a direction, distance or angle and no place to go to.
    """

    task: Task
    roles: dict[str, str] = field(default_factory=dict)
    texts: dict[str, str] = field(default_factory=dict)
    motion: RelativeMotion | None = None

    @property
    def id(self) -> str:
        return self.task.id

    @property
    def type(self) -> str:
        return self.task.type


def usable_roles(task_type: str) -> frozenset[str] | None:
    """The roles a task type can use (an extension's type: the roles it declares); None: any."""
    spec = TASK_TYPE_SPECS.get(task_type)
    return frozenset(spec.roles) if spec is not None else USABLE_ROLES.get(task_type)


def entity_roles(task_type: str) -> tuple[str, ...]:
    """The roles of a task type whose value is an entity of the world, in the order they are chosen."""
    spec = TASK_TYPE_SPECS.get(task_type)
    return spec.entity_roles() if spec is not None else ENTITY_ROLES


_EXTENSION_KINDS = {"object": frozenset({"object"}), "place": frozenset({"room", "furniture"}),
                    "person": frozenset({"person"})}


def allowed_kinds(task_type: str, role: str) -> frozenset[str]:
    """The kinds of entity (room, furniture, object, person) a role of a task type can be."""
    spec = TASK_TYPE_SPECS.get(task_type)
    if spec is not None and role in spec.roles:
        return _EXTENSION_KINDS.get(spec.roles[role], frozenset())
    if role == "beneficiary":
        return frozenset({"person"})
    if role == "goal":
        return frozenset({"room", "furniture", "person"})
    if role in PLACE_ROLES:
        return frozenset({"room", "furniture"})
    if task_type == "motion":
        return frozenset({"room", "furniture", "person"})
    if task_type in ("opening", "closing"):
        return frozenset({"furniture"})
    if task_type == "check_state":
        return frozenset({"object", "furniture"})
    return frozenset({"object"})


class Grounder:
    """Grounds the tasks of one instruction against one world, remembering what it resolved.

    The same words ground to the same entity throughout the instruction ("the
    mug" in "bring me the mug if you find it on the kitchen table"), so the
    place named in the condition disambiguates the dependent task too.
    """

    def __init__(self, world: WorldModel, answerer: Answerer, instruction: str = "", among_others: bool = False) -> None:
        self.world = world
        self.among_others = among_others  # the instruction has more than one task
        self.answerer = answerer
        self.memory: dict[tuple[str, str], str] = {}
        self.mentioned: list[str] = []  # entities grounded so far, in order
        words = set(re.findall(r"[a-z]+", instruction.lower()))
        #: people the instruction names, for "her"/"him" that co-reference left unresolved
        self.named_people = [
            h.name for h in world.people.values()
            if h.name != "user" and any(word_forms(w) & words for w in (h.name, *h.synonyms))
        ]

    # ------------------------------------------------------------------ public

    def ground(self, task: Task, state: st.State, implied_theme: str | None = None) -> GroundedTask:
        """Resolve every argument of ``task`` in ``state``; ask for what is missing or ambiguous.

        ``implied_theme`` is what a task without a theme (or with an unresolved
        "it") is about: the theme of the conditional a branch task hangs under
        ("if you cannot, search the drawer" searches for the same thing).
        """
        gt = GroundedTask(task)
        candidates: dict[str, list[str]] = {}
        phrases: dict[str, Phrase] = {}
        grounded = entity_roles(task.type)
        for arg in self.usable_arguments(task):
            if arg.role in grounded and arg.role not in phrases:
                gt.texts[arg.role] = arg.value
                phrases[arg.role] = parse_phrase(arg.value)
                candidates[arg.role] = self._candidates(task, arg.role, phrases[arg.role], state)
            elif arg.role == "state" and "state" not in gt.roles:
                gt.texts["state"] = arg.value
                gt.roles["state"] = self._state_word(task, arg.value)
            elif arg.role in MOTION_ROLES and arg.role not in gt.texts:
                gt.texts[arg.role] = arg.value
            elif task.type in TASK_TYPE_SPECS and arg.role not in gt.texts:  # an extension's word ("water")
                gt.texts[arg.role] = arg.value
                gt.roles[arg.role] = " ".join(parse_phrase(arg.value).whole) or arg.value.strip().lower()
        unresolved = "theme" in candidates and not candidates["theme"] and is_pronoun(phrases["theme"])
        if ("theme" not in candidates or unresolved) and implied_theme and task.type in THEME_VERBS:
            fitting = self._fitting(task, "theme", [implied_theme], state)
            if fitting:
                gt.texts["theme"] = human(implied_theme)
                phrases["theme"] = parse_phrase(human(implied_theme))
                candidates["theme"] = fitting
        self._narrow(gt, candidates, phrases, state)
        if self._prefer(candidates, phrases, state):
            self._narrow(gt, candidates, phrases, state)
        for role in sorted(candidates, key=grounded.index):
            gt.roles[role] = self._choose(gt, role, phrases[role], candidates[role], state)
        self._fill_missing(gt, state)
        return gt

    def usable_arguments(self, task: Task) -> list[Argument]:
        """The task's arguments with one per role: a second, different one of a role is asked about
        (which one?), an argument of a role the task type cannot use is a GroundingError."""
        usable = usable_roles(task.type)
        verb = task.lexical_unit.text
        if usable is not None:
            for arg in task.arguments:
                # "switch on the lamp for me": doing it for the speaker is what every request means
                courtesy = arg.role == "beneficiary" and set(parse_phrase(arg.value).head) <= SELF_WORDS
                if arg.role not in usable and not courtesy:
                    raise GroundingError(
                        f'I cannot use "{arg.text}" ({arg.role}) in "{verb} ..." (task {task.id}): a {task.type} '
                        f"task has no {arg.role}; say what it is about as a request of its own")
        chosen: dict[str, Argument] = {}
        for arg in task.arguments:
            first = chosen.get(arg.role)
            if first is None:
                chosen[arg.role] = arg
            elif parse_phrase(arg.value).whole != parse_phrase(first.value).whole:
                options = [first.text, arg.text]
                text = f'"{verb}" takes one {arg.role} here: do you mean "{first.text}" or "{arg.text}"?'
                answer = self._ask(Question(task.id, arg.role, "which", text, options)).lower()
                picked = [a for a in (first, arg) if answer in (a.text.lower(), a.value.lower())
                          or answer == str(options.index(a.text) + 1)]
                if len(picked) != 1:
                    raise GroundingError(f'"{answer}" is neither "{first.text}" nor "{arg.text}" (task {task.id}: {text})')
                chosen[arg.role] = picked[0]
        return [a for a in task.arguments if chosen.get(a.role) is a and (usable is None or a.role in usable)]

    # ------------------------------------------------------------------ candidates

    def _candidates(self, task: Task, role: str, phrase: Phrase, state: st.State) -> list[str]:
        words = set(phrase.head)
        if words and words <= SELF_WORDS:
            return ["user"]
        if words and words <= HERE_WORDS:
            return ["user"] if role in ("goal", "theme") else []
        spoken = re.findall(r"[a-z]+", phrase.text.lower())
        if role in ("beneficiary", "goal") and spoken and spoken[-1] in PERSON_PRONOUNS:
            return self.named_people if len(self.named_people) == 1 else []
        if is_pronoun(phrase):
            held = state["robot"].get("holding")
            return [held] if role == "theme" and held and task.type in ("placing", "bringing") else []
        remembered = self.memory.get(_memory_key(role, task.type, phrase))
        if remembered is not None and not self.world.has(remembered):  # an unlisted thing searched for
            return [remembered] if task.type == "searching" and role == "theme" else []
        # "my desk" first as the world says it (a synonym of one desk), then as "desk"
        owned = self.world.entities_matching(" ".join(phrase.owned)) if phrase.owned else []
        matches = ([remembered] if remembered else owned or match_words(self.world, phrase.whole)
                   or match_words(self.world, phrase.head))
        return self._fitting(task, role, matches, state) or self._fitting(task, role, match_words(self.world, phrase.head), state)

    def _fitting(self, task: Task, role: str, matches: list[str], state: st.State) -> list[str]:
        """The matches that can play ``role`` in ``task`` (a switching theme must be switchable...)."""
        kinds = allowed_kinds(task.type, role)
        # a remembered name may be a thing the world file does not list (searched for by its words)
        listed = [c for c in matches if c in self.world.objects or c in self.world.places or c in self.world.people]
        found = [c for c in listed if self.world.kind_of(c) in kinds]
        if not found and role in ("goal", *PLACE_ROLES):
            # a place given by a thing in it: "put it next to the kettle" → where the kettle is
            spots = (st.place_of(state, c) for c in matches if c in self.world.objects)
            found = list(dict.fromkeys(p for p in spots if p is not None))
        if task.type == "switching" and role == "theme":
            found = [c for c in found if self.world.objects[c].switchable]
        if task.type in ("opening", "closing") and role == "theme":
            found = [c for c in found if self.world.places[c].openable]
        return found

    def _narrow(self, gt: GroundedTask, cands: dict[str, list[str]], phrases: dict[str, Phrase], state: st.State) -> None:
        """Let the theme and the places of a task tell each other apart (same place, else same room)."""
        theme = cands.get("theme")
        if theme is None or not all(c in self.world.objects for c in theme):
            return
        places: list[list[str]] = [cands[r] for r in PLACE_ROLES if r in cands]
        inner = phrases["theme"].place
        if inner:
            inner_places = [p for p in match_words(self.world, inner) if p in self.world.places]
            if inner_places:
                places.append(inner_places)
        for place_list in places:
            for level in (self._same_place, self._same_room):
                pairs = [(o, p) for o in theme for p in place_list if level(state, o, p)]
                if pairs:
                    if len(theme) > 1:
                        theme[:] = list(dict.fromkeys(o for o, _ in pairs))
                    if len(place_list) > 1:
                        place_list[:] = list(dict.fromkeys(p for _, p in pairs))
                    break

    def _prefer(self, cands: dict[str, list[str]], phrases: dict[str, Phrase], state: st.State) -> bool:
        """Where the words still fit several entities, keep the one the speaker most likely means.

        That is the one whose own name the words are ("the mug" when there are a
        `mug` and a `red_mug`: the world's author named it so people could say
        it), else the one this instruction already spoke of ("put it in the
        bedroom drawer and close the drawer"), else the one in the room the
        instruction has just sent the robot to ("go to the bedroom and open the
        drawer").
        """
        changed = False
        here = self._room_sent_to(state)
        for role, found in cands.items():
            if len(found) < 2:
                continue
            named = [c for c in found if c.replace("_", " ") == " ".join(phrases[role].whole)]
            spoken_of = [c for c in found if c in self.mentioned]
            in_room = [c for c in found if here is not None and self._room(state, c) == here]
            for preferred in (named, spoken_of, in_room):
                if len(preferred) == 1:
                    found[:] = preferred
                    changed = True
                    break
        return changed

    def _room_sent_to(self, state: st.State) -> str | None:
        """The room the robot is in when this instruction's words sent it there, else None."""
        at = state["robot"].get("at")
        if at not in self.world.places:
            return None
        room = self.world.room_of(at)
        return room if room in self.mentioned or at in self.mentioned else None

    def _room(self, state: st.State, entity: str) -> str | None:
        """The room an entity is in now (an object where it is believed to be)."""
        if entity in self.world.objects:
            where = st.place_of(state, entity) or self.world.location_of(entity)
            return self.world.room_of(where)
        return self.world.room_of(entity) if entity in self.world.places else None

    def _same_place(self, state: st.State, obj: str, place: str) -> bool:
        return st.place_of(state, obj) == place

    def _same_room(self, state: st.State, obj: str, place: str) -> bool:
        # where it is believed to be, else (held, or not found where expected) where the world
        # file puts it: most likely it is still somewhere in that room
        where = st.place_of(state, obj) or self.world.location_of(obj)
        return self.world.room_of(where) == self.world.room_of(place)

    # ------------------------------------------------------------------ choosing and asking

    def _choose(self, gt: GroundedTask, role: str, phrase: Phrase, cands: list[str], state: st.State) -> str:
        key = _memory_key(role, gt.type, phrase)
        if len(cands) == 1:
            choice = cands[0]
        elif len(cands) > 1 and phrase.indefinite:
            choice = cands[0]  # "a mug": any of them will do
        elif cands:
            options = [described(self.world, c, state) for c in cands]
            text = f"Which {phrase.noun} do you mean: {_either(options)}?"
            choice = self._ask_which(gt, role, text, cands, options)
        elif self._unlisted(gt, role, phrase):
            choice = unlisted_name(phrase)  # looked for all the same: the world file may not list it
        else:
            choice = self._ask_what(gt, role, self._unknown_text(gt, role, phrase), state)
        if not is_pronoun(phrase):  # "it" means something else in the next task
            self.memory[key] = choice
        if choice not in self.mentioned:
            self.mentioned.append(choice)
        return choice

    def _unlisted(self, gt: GroundedTask, role: str, phrase: Phrase) -> bool:
        """A searching task's theme that names nothing of the world (not a pronoun, no entity of
        any kind): the belief may be incomplete, so it is searched for by its words."""
        if gt.type != "searching" or role != "theme" or is_pronoun(phrase) or not phrase.head:
            return False
        return not (match_words(self.world, phrase.whole) or match_words(self.world, phrase.head))

    def _unknown_text(self, gt: GroundedTask, role: str, phrase: Phrase) -> str:
        if is_pronoun(phrase):
            return f'What do you mean by "{phrase.text}" in "{gt.task.lexical_unit.text} {phrase.text}"?'
        matches = match_words(self.world, phrase.whole) or match_words(self.world, phrase.head)
        if matches:
            return (
                f'I cannot use "{phrase.text}" as the {role} of "{gt.task.lexical_unit.text}" '
                f"(it is {_either([described(self.world, m) for m in matches])}). What do you mean?"
            )
        return f'I do not know "{phrase.text}" here. What do you mean?'

    def _ask(self, question: Question) -> str:
        answer = self.answerer.answer(question)
        if answer is None or not answer.strip():
            raise GroundingError(
                f"{question.text} — no answer (task {question.task_id}, {question.role}); "
                "say it more precisely, or answer the question when it is asked"
            )
        return answer.strip()

    def _ask_which(self, gt: GroundedTask, role: str, text: str, cands: list[str], options: list[str]) -> str:
        answer = self._ask(Question(gt.id, role, "which", text, list(cands)))
        lowered = answer.lower()
        for c, option in zip(cands, options):
            if lowered in (c, human(c), option.lower()):
                return c
        if lowered.isdigit() and 1 <= int(lowered) <= len(cands):
            return cands[int(lowered) - 1]
        picked = [c for c in match_words(self.world, parse_phrase(answer).whole) if c in cands]
        if len(picked) == 1:
            return picked[0]
        # "the red one on the desk": the candidate the answer's words describe best
        words = [w for w in re.findall(r"[a-z0-9]+", lowered) if w not in DETERMINERS and w not in PREPOSITIONS and w not in PRONOUNS]
        scores = [sum(1 for w in words if w in option.lower().split() or describes(self.world, c, w)) for c, option in zip(cands, options)]
        best = max(scores, default=0)
        if best > 0 and scores.count(best) == 1:
            return cands[scores.index(best)]
        raise GroundingError(f'"{answer}" is none of {_either(options)} (task {gt.id}, {role}: {text})')

    def _ask_what(self, gt: GroundedTask, role: str, text: str, state: st.State) -> str:
        answer = self._ask(Question(gt.id, role, "what", text, []))
        cands = self._candidates(gt.task, role, parse_phrase(answer), state)
        if len(cands) == 1:
            return cands[0]
        if len(cands) > 1:
            options = [described(self.world, c, state) for c in cands]
            return self._ask_which(gt, role, f'Which one do you mean by "{answer}": {_either(options)}?', cands, options)
        raise GroundingError(f'"{answer}" is still nothing I know (task {gt.id}, {role}: {text})')

    # ------------------------------------------------------------------ defaults and missing arguments

    def _fill_missing(self, gt: GroundedTask, state: st.State) -> None:
        roles, t = gt.roles, gt.type
        held = state["robot"].get("holding")
        if t == "motion" and self._relative(gt):
            return
        spec = TASK_TYPE_SPECS.get(t)
        if spec is not None:  # an extension's task type: its defaults, then ask for what it cannot do without
            for role, value in spec.defaults.items():
                roles.setdefault(role, value)
            for role in spec.required:
                if role not in roles:
                    roles[role] = self._ask_what(gt, role, f'What should "{gt.task.lexical_unit.text}" '
                                                 f"({spec.name}) have as its {role}?", state)
            return
        if t == "motion" and "goal" not in roles:
            for alt in ("theme", "beneficiary", "location"):
                if alt in roles:
                    roles["goal"] = roles.pop(alt)
                    break
            else:
                if gt.task.lexical_unit.text.lower() == "come":
                    roles["goal"] = "user"
                elif not self.among_others:
                    roles["goal"] = self._ask_what(gt, "goal", "Where should I go?", state)
                # else "go and see whether...", "go find grandma": the next task's plan moves
        if t in THEME_VERBS and "theme" not in roles:
            if held and t in ("placing", "bringing"):
                roles["theme"] = held
            else:
                roles["theme"] = self._ask_what(gt, "theme", f"What should I {THEME_VERBS[t]}?", state)
        if t == "bringing" and "beneficiary" not in roles and "goal" not in roles:
            roles["beneficiary"] = "user"  # bringing with no one named means "to me"
        if t == "placing" and "goal" not in roles:
            roles["goal"] = self._ask_what(gt, "goal", f"Where should I put the {human(roles['theme'])}?", state)
        if t == "switching" and roles.get("state") not in ("on", "off"):
            verb_state = VERB_STATES.get(gt.task.lexical_unit.text.lower())
            if verb_state:
                roles["state"] = verb_state
            else:
                text = f"Should I switch the {human(roles['theme'])} on or off?"
                answer = self._ask(Question(gt.id, "state", "which", text, ["on", "off"]))
                roles["state"] = self._state_word(gt.task, answer)
                if roles["state"] not in ("on", "off"):
                    raise GroundingError(f'"{answer}" is neither on nor off (task {gt.id}: {text})')
        if t == "check_state" and "state" not in roles and "location" not in roles:
            believed = st.place_of(state, roles["theme"]) if roles["theme"] in self.world.objects else None
            if believed:
                roles["location"] = believed  # "if there is any juice": is it where it should be?
            else:
                text = f"What should I check about the {human(roles['theme'])}?"
                answer = self._ask(Question(gt.id, "state", "what", text, []))
                roles["state"] = self._state_word(gt.task, answer)

    def _relative(self, gt: GroundedTask) -> bool:
        """A motion from where the robot stands ("turn left", "back up a little"): it has a direction,
        distance or angle and no place (a "for me" is only courtesy); its amounts go to ``gt.motion``.
        With a place the direction only describes the way there ("turn right at the end of the hall")."""
        if not any(r in gt.texts for r in MOTION_ROLES):
            return False
        if any(r in gt.roles for r in ("goal", "theme", "location", "source")):
            return False
        if gt.roles.get("beneficiary", "user") != "user":
            return False
        gt.roles.pop("beneficiary", None)
        verb = gt.task.lexical_unit.text
        try:
            try:
                gt.motion = relative_motion(verb, gt.texts.get("direction"), gt.texts.get("distance"),
                                            gt.texts.get("angle"))
            except WhichWay as exc:  # "turn 45 degrees": ask which way
                answer = self._ask(Question(gt.id, "direction", "which", str(exc), list(exc.ways))).lower()
                gt.texts["direction"] = answer
                gt.motion = relative_motion(verb, answer, gt.texts.get("distance"), gt.texts.get("angle"))
        except GroundingError as exc:
            if f"(task {gt.id}" in str(exc):
                raise
            raise GroundingError(f"{exc} (task {gt.id})") from None
        return True

    def _state_word(self, task: Task, text: str) -> str:
        words = [w for w in re.findall(r"[a-z]+", text.lower()) if w not in DETERMINERS and w not in ("is", "be", "not")]
        word = words[-1] if words else text.strip().lower()
        if task.type in ("switching", "check_state"):
            if word in ON_WORDS:
                return "on"
            if word in OFF_WORDS:
                return "off"
        if word == "shut":
            return "closed"
        return word


def unlisted_name(phrase: Phrase) -> str:
    """The name a thing the world file does not list is searched for by: its words, as a world
    name would be written ("blue umbrella" -> ``blue_umbrella``). The world's ``search`` answers
    not-found for a name it has no object of."""
    return normalize(" ".join(re.sub(r"[^a-z0-9]+", " ", w) for w in phrase.head)).strip("_") or "thing"


def role_class(role: str, task_type: str) -> str:
    """What kind of entity a role names, so the same words are remembered per kind."""
    if role == "beneficiary":
        return "person"
    if role in ("goal", *PLACE_ROLES) or (role == "theme" and task_type in ("motion", "opening", "closing")):
        return "place"
    return "thing"


def _memory_key(role: str, task_type: str, phrase: Phrase) -> tuple[str, str]:
    """What a grounding is remembered under: the kind of entity and the words ("my desk" apart from "desk")."""
    return role_class(role, task_type), " ".join(phrase.owned or phrase.whole)


def _either(options: list[str]) -> str:
    if len(options) <= 1:
        return "".join(options)
    return ", ".join(options[:-1]) + " or " + options[-1]
