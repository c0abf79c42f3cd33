"""Task types added by an extension pack: what every layer needs to know about one, in one row.

The nine built-in task types (:data:`~decomplex_bt.contract.interpretation.TASK_TYPES`)
are written into the planner's goal templates. An extension pack (docs/extensions.md)
declares more: a :class:`TaskTypeSpec` says which argument roles the type has and
what kind of thing each names, the PDDL goal a task of the type asks for (templates
over its grounded roles), which goal predicates are a state the world reports (so
the run checks them on the world), and how a plan names the task. The pack's
loader (:mod:`decomplex_bt.app.extensions`) adds its types to :data:`TASK_TYPE_SPECS`
for a while with :meth:`TaskTypeSpecs.extend`, next to its skills in
:meth:`~decomplex_bt.contract.skills.SkillTable.extend`; the corpus check, the
grounder, the planner and the goal check read them from there.
"""

from __future__ import annotations

import re
import threading
from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from dataclasses import dataclass, field

from decomplex_bt.contract.errors import DecomplexError
from decomplex_bt.contract.interpretation import CORE_ROLES, MOTION_ROLES, TASK_TYPES

ROLE_KINDS: tuple[str, ...] = ("object", "place", "person", "word")
"""What an extension role can name: a world object, a place (room or furniture), a person, or a plain word."""

_FACT = re.compile(r"^\(\s*([a-z][a-z0-9_-]*)((?:\s+\{?[a-z_][a-z0-9_]*\}?)*)\s*\)$")


@dataclass(frozen=True)
class TaskTypeSpec:
    """One task type of an extension: its roles, its goal, the states its goal asks of the world, its wording.

    ``roles`` maps each role to the kind of thing it names (:data:`ROLE_KINDS`);
    ``defaults`` fills a role the instruction leaves out (``theme: water``:
    "pour me a glass" is water); ``required`` are the roles a task cannot do
    without (the grounder asks for them). ``goal`` are PDDL facts with
    ``{role}`` fields ("(filled {container})", "(has {beneficiary} {container})"),
    each left out when the task has no such role; ``states``
    maps a goal predicate to the state word the world reports for its first
    argument ("filled" -> "full"), so the run checks that the glass is full.
    ``phrase`` names a planned task; a part in brackets is left out when a role
    in it is missing ("pour {theme} into {container}[ for {beneficiary}]").
    """

    name: str
    summary: str
    verbs: tuple[str, ...]
    roles: Mapping[str, str]
    goal: tuple[str, ...]
    phrase: str
    states: Mapping[str, str] = field(default_factory=dict)
    defaults: Mapping[str, str] = field(default_factory=dict)
    required: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if not re.fullmatch(r"[a-z][a-z_]*", self.name):
            raise DecomplexError(f"the task type name {self.name!r} must be lower-case letters and underscores")
        for role, kind in self.roles.items():
            if kind not in ROLE_KINDS:
                raise DecomplexError(f"task type {self.name}: role {role!r} names a {kind!r}; say one of "
                                     f"{', '.join(ROLE_KINDS)}")
        for template in self.goal:
            parsed = _FACT.match(template.strip())
            if parsed is None:
                raise DecomplexError(f"task type {self.name}: the goal {template!r} is not a PDDL fact like "
                                     "(filled {container})")
            for name in re.findall(r"\{([a-z_][a-z0-9_]*)\}", template):
                if name not in self.roles:
                    raise DecomplexError(f"task type {self.name}: the goal {template!r} uses {{{name}}}, "
                                         f"which is none of its roles ({', '.join(self.roles)})")

    def describe(self, words: Mapping[str, str]) -> str:
        """The task's phrase with its roles' words; a bracketed part with a role that has no words is dropped."""
        def part(match: re.Match[str]) -> str:
            inner = match.group(1)
            names = re.findall(r"\{([a-z_][a-z0-9_]*)\}", inner)
            return inner if all(n in words for n in names) else ""

        text = re.sub(r"\[([^\]]*)\]", part, self.phrase)
        return re.sub(r"\{([a-z_][a-z0-9_]*)\}", lambda m: words.get(m.group(1), "something"), text)

    def entity_roles(self) -> tuple[str, ...]:
        """The roles that name a thing of the world (not a plain word)."""
        return tuple(r for r, kind in self.roles.items() if kind != "word")

    def goal_facts(self, roles: Mapping[str, str]) -> list[tuple[str, ...]]:
        """The PDDL goal of a task with these grounded roles: each template's fields filled in; a template
        with a role the task does not have is left out ("pour a glass of water": nobody to hand it to)."""
        facts = []
        for template in self.goal:
            words = template.strip()[1:-1].split()
            if all(w[1:-1] in roles for w in words if w.startswith("{")):
                facts.append(tuple(roles[w[1:-1]] if w.startswith("{") else w for w in words))
        return facts


class TaskTypeSpecs(Mapping[str, TaskTypeSpec]):
    """The extension task types by name; :meth:`extend` adds some for the duration of a ``with``."""

    def __init__(self) -> None:
        self._specs: dict[str, TaskTypeSpec] = {}
        self._lock = threading.Lock()

    def __getitem__(self, name: str) -> TaskTypeSpec:
        return self._specs[name]

    def __iter__(self) -> Iterator[str]:
        return iter(list(self._specs))

    def __len__(self) -> int:
        return len(self._specs)

    @contextmanager
    def extend(self, *specs: TaskTypeSpec) -> Iterator[TaskTypeSpecs]:
        """Add ``specs`` inside the ``with`` block (an extension pack while it is installed); removed after."""
        with self._lock:
            for spec in specs:
                if spec.name in TASK_TYPES or spec.name in self._specs:
                    raise DecomplexError(f"the task type {spec.name!r} exists already")
            self._specs.update({s.name: s for s in specs})
        try:
            yield self
        finally:
            with self._lock:
                for spec in specs:
                    self._specs.pop(spec.name, None)


#: the task types extension packs added; read it, never copy it
TASK_TYPE_SPECS = TaskTypeSpecs()


def task_types() -> tuple[str, ...]:
    """Every task type there is now: the built-in nine, then those of the installed extension packs."""
    return TASK_TYPES + tuple(TASK_TYPE_SPECS)


def extension_roles() -> tuple[str, ...]:
    """The argument roles the installed extension packs add to the built-in ones."""
    known = set(CORE_ROLES) | set(MOTION_ROLES)
    return tuple(dict.fromkeys(r for s in TASK_TYPE_SPECS.values() for r in s.roles if r not in known))


__all__ = ["ROLE_KINDS", "TASK_TYPE_SPECS", "TaskTypeSpec", "TaskTypeSpecs", "extension_roles", "task_types"]
