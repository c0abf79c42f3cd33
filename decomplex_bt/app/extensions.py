"""Extension packs: new task types and skills declared outside the package, loaded, installed and trained on.

A pack is a directory with an ``extension.yaml`` (docs/extensions.md has the
format and a full example) and, optionally, a Python module with the world's
simulation functions of its skills; a Python package can also offer packs
through the ``decomplex_bt.extensions`` entry point group (each entry point
names a function returning the pack's directory). :func:`load_pack` reads and
checks one into an :class:`ExtensionPack`; :func:`installed` adds everything it
declares for the duration of a ``with``: its task types
(:data:`~decomplex_bt.contract.extensions.TASK_TYPE_SPECS`), its skill rows
(:data:`~decomplex_bt.contract.skills.SKILLS`), their PDDL operators and
predicates (:func:`~decomplex_bt.planning.domain.extra_operators`) and their
simulation functions (:data:`~decomplex_bt.world.skills.SIMULATIONS`), so the
corpus check, the grounder, the planner, the tree compiler, the executor and
the PyBullet world all pick them up. :func:`train_with_packs` folds a pack's
example sentences into the corpus' training split, trains the models and
records the packs in the models' ``manifest.json`` (``extensions``);
:func:`packs_of_models` reads them back, so a model trained with a pack runs
with it.
"""

from __future__ import annotations

import hashlib
import importlib.util
import json
import re
from collections.abc import Callable, Iterator, Mapping, Sequence
from contextlib import ExitStack, contextmanager
from dataclasses import dataclass, field
from importlib.metadata import entry_points
from pathlib import Path
from types import ModuleType
from typing import Any

from ruamel.yaml import YAML
from ruamel.yaml.error import YAMLError

from decomplex_bt.contract.errors import CorpusError, DecomplexError, ModelError
from decomplex_bt.contract.extensions import TASK_TYPE_SPECS, TaskTypeSpec
from decomplex_bt.contract.skills import SKILLS, Effect, EffectKind, Param, Skill

PACK_FILE = "extension.yaml"
"""The declaration file of a pack, in the pack's directory."""

ENTRY_POINT_GROUP = "decomplex_bt.extensions"
"""The entry point group through which an installed Python package offers packs."""

MANIFEST_KEY = "extensions"
"""The key of ``manifest.json`` that lists the packs a model was trained with."""

_PACK_KEYS = {"name", "summary", "module", "examples", "task_types", "skills", "predicates"}
_TYPE_KEYS = {"summary", "verbs", "roles", "goal", "phrase", "states", "defaults", "required"}
_SKILL_KEYS = {"name", "summary", "params", "label", "question", "operator", "pddl_args", "simulation", "effects",
               "condition", "outcomes"}


class ExtensionError(DecomplexError):
    """An extension pack that cannot be read or installed; the message names the file and what to fix."""


@dataclass(frozen=True)
class ExtensionPack:
    """One pack as declared: its task types, its skill rows with their PDDL, its simulations and examples."""

    name: str
    directory: Path
    summary: str
    task_types: tuple[TaskTypeSpec, ...]
    skills: tuple[Skill, ...]
    operators: str
    predicates: str
    simulations: Mapping[str, Callable[..., Any]] = field(default_factory=dict)
    examples: Path | None = None

    @property
    def digest(self) -> str:
        """A short hash of the pack's files (declaration, module, examples): what a model was trained with."""
        h = hashlib.sha1()
        for path in sorted(p for p in self.directory.rglob("*") if p.is_file() and "__pycache__" not in p.parts):
            h.update(path.relative_to(self.directory).as_posix().encode())
            h.update(path.read_bytes())
        return h.hexdigest()[:16]

    def to_manifest(self) -> dict[str, Any]:
        """The pack's entry in a models' ``manifest.json``."""
        return {"name": self.name, "directory": str(self.directory.resolve()), "digest": self.digest,
                "task_types": [t.name for t in self.task_types], "skills": [s.name for s in self.skills]}


# ---------------------------------------------------------------------------- reading a pack


def _read_yaml(path: Path) -> Any:
    yaml = YAML(typ="safe", pure=True)
    try:
        with path.open(encoding="utf-8") as fh:
            return yaml.load(fh)
    except OSError as exc:
        raise ExtensionError(f"cannot read the extension pack file {path}: {exc.strerror or exc}") from None
    except YAMLError as exc:
        raise ExtensionError(f"{path}: not valid YAML ({exc})".replace("\n", " ")) from None


def _mapping(value: Any, where: str, keys: set[str] | None = None) -> dict[str, Any]:
    if not isinstance(value, dict):
        raise ExtensionError(f"{where} must be a mapping")
    if keys is not None and (unknown := set(value) - keys):
        raise ExtensionError(f"{where}: unknown keys {', '.join(sorted(map(str, unknown)))} "
                             f"(known: {', '.join(sorted(keys))})")
    return value


def _strings(value: Any, where: str) -> tuple[str, ...]:
    if value is None:
        return ()
    if isinstance(value, str):
        return (value,)
    if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
        raise ExtensionError(f"{where} must be a list of strings")
    return tuple(value)


def _module(directory: Path, name: str | None, where: str) -> ModuleType | None:
    """The pack's Python module (its simulation functions), imported from its file."""
    if not name:
        return None
    path = (directory / name).resolve()
    if not path.is_file():
        raise ExtensionError(f"{where}: module file {path} not found")
    spec = importlib.util.spec_from_file_location(f"decomplex_bt_extension_{path.stem}", path)
    if spec is None or spec.loader is None:
        raise ExtensionError(f"{where}: cannot import {path}")
    module = importlib.util.module_from_spec(spec)
    try:
        spec.loader.exec_module(module)
    except Exception as exc:  # the integrator's code: report it as the pack's problem
        raise ExtensionError(f"{where}: importing {path} failed: {type(exc).__name__}: {exc}") from None
    return module


def _task_type(name: str, d: Any, where: str) -> TaskTypeSpec:
    d = _mapping(d, f"{where}: task type {name!r}", _TYPE_KEYS)
    roles = _mapping(d.get("roles") or {}, f"{where}: task type {name!r}: roles")
    try:
        return TaskTypeSpec(
            name=name, summary=str(d.get("summary") or ""), verbs=_strings(d.get("verbs"), f"{where}: {name}: verbs"),
            roles={str(r): str(k) for r, k in roles.items()}, goal=_strings(d.get("goal"), f"{where}: {name}: goal"),
            phrase=str(d.get("phrase") or f"{name} {{{next(iter(roles), 'theme')}}}"),
            states={str(k): str(v) for k, v in _mapping(d.get("states") or {}, f"{where}: {name}: states").items()},
            defaults={str(k): str(v) for k, v in _mapping(d.get("defaults") or {}, f"{where}: {name}: defaults").items()},
            required=_strings(d.get("required"), f"{where}: {name}: required"),
        )
    except ExtensionError:
        raise
    except DecomplexError as exc:
        raise ExtensionError(f"{where}: {exc}") from None


def _skill(d: Any, where: str, module: ModuleType | None) -> tuple[Skill, str, Callable[..., Any] | None]:
    d = _mapping(d, f"{where}: a skill", _SKILL_KEYS)
    name = str(d.get("name") or "")
    if not re.fullmatch(r"[a-z][a-z_]*", name):
        raise ExtensionError(f"{where}: skill name {name!r} must be lower-case letters and underscores")
    here = f"{where}: skill {name!r}"
    params = []
    for p in d.get("params") or []:
        p = _mapping(p, f"{here}: a param", {"name", "type"})
        params.append(Param(str(p.get("name")), str(p.get("type") or "word")))
    operator = str(d.get("operator") or "").strip()
    pddl_args = d.get("pddl_args")
    if operator and not re.match(rf"\(:action\s+{re.escape(name)}\s", operator):
        raise ExtensionError(f"{here}: the operator must be '(:action {name} ...)'")
    if operator and pddl_args is None:
        pddl_args = list(range(len(params)))
    effects = []
    for e in d.get("effects") or []:
        e = _mapping(e, f"{here}: an effect", {"kind", "args", "value"})
        try:
            effects.append(Effect(EffectKind(str(e.get("kind"))), _strings(e.get("args"), f"{here}: effect args"),
                                  e.get("value")))
        except ValueError:
            raise ExtensionError(f"{here}: effect kind {e.get('kind')!r} is none of "
                                 f"{', '.join(k.value for k in EffectKind)}") from None
    row = Skill(name, tuple(params), str(d.get("summary") or ""),
                pddl_args=tuple(int(i) for i in pddl_args) if operator else None,
                label=str(d.get("label") or name.replace("_", " ").capitalize()),
                question=d.get("question"), condition=bool(d.get("condition", False)),
                outcomes=tuple(_strings(d.get("outcomes"), f"{here}: outcomes") or ("yes", "no")),  # type: ignore[arg-type]
                effects=tuple(effects))
    simulate = None
    function = d.get("simulation")
    if function:
        simulate = getattr(module, str(function), None) if module is not None else None
        if not callable(simulate):
            raise ExtensionError(f"{here}: the simulation function {function!r} is not in the pack's module")
    return row, operator, simulate


def load_pack(directory: str | Path) -> ExtensionPack:
    """Read and check the pack in ``directory`` (ExtensionError naming the file and the problem)."""
    root = Path(directory)
    path = root / PACK_FILE
    if not path.is_file():
        raise ExtensionError(f"{root} is no extension pack: it has no {PACK_FILE} (docs/extensions.md)")
    where = str(path)
    d = _mapping(_read_yaml(path), where, _PACK_KEYS)
    name = str(d.get("name") or root.name)
    module = _module(root, d.get("module"), where)
    types = tuple(_task_type(str(n), t, where) for n, t in _mapping(d.get("task_types") or {}, f"{where}: task_types").items())
    skills, operators, simulations = [], [], {}
    for entry in d.get("skills") or []:
        row, operator, simulate = _skill(entry, where, module)
        skills.append(row)
        if operator:
            operators.append(operator)
        if simulate is not None:
            simulations[row.name] = simulate
    examples = root / str(d["examples"]) if d.get("examples") else None
    if examples is not None and not examples.is_file():
        raise ExtensionError(f"{where}: the examples file {examples} is not there")
    return ExtensionPack(name, root, str(d.get("summary") or ""), types, tuple(skills), "\n\n".join(operators),
                         "\n    ".join(_strings(d.get("predicates"), f"{where}: predicates")), simulations, examples)


def entry_point_packs() -> list[ExtensionPack]:
    """The packs installed Python packages offer (entry point group ``decomplex_bt.extensions``)."""
    packs = []
    for ep in entry_points(group=ENTRY_POINT_GROUP):
        try:
            found = ep.load()
            directory = found() if callable(found) else found
        except Exception as exc:  # someone else's package
            raise ExtensionError(f"the extension entry point {ep.name!r} ({ep.value}) failed: {exc}") from None
        packs.append(load_pack(directory))
    return packs


# ---------------------------------------------------------------------------- installing


@contextmanager
def installed(*packs: ExtensionPack) -> Iterator[tuple[ExtensionPack, ...]]:
    """Everything the packs declare, added for the ``with`` block: task types, skill rows, PDDL, simulations."""
    from decomplex_bt.planning.domain import extra_operators
    from decomplex_bt.world.skills import SIMULATIONS

    with ExitStack() as stack:
        for pack in packs:
            stack.enter_context(TASK_TYPE_SPECS.extend(*pack.task_types))
            stack.enter_context(SKILLS.extend(*pack.skills))
            stack.enter_context(extra_operators(pack.operators, predicates=pack.predicates))
            taken = [name for name in pack.simulations if name in SIMULATIONS]
            if taken:
                raise ExtensionError(f"pack {pack.name!r}: the world already simulates {', '.join(taken)}")
            SIMULATIONS.update(pack.simulations)
            stack.callback(_forget, SIMULATIONS, tuple(pack.simulations))
        _check_domain(packs)
        yield packs


def _forget(simulations: dict[str, Any], names: tuple[str, ...]) -> None:
    for name in names:
        simulations.pop(name, None)


def _check_domain(packs: Sequence[ExtensionPack]) -> None:
    """ExtensionError unless the domain with the packs' operators parses and agrees with their rows."""
    from decomplex_bt.planning.domain import parsed_domain

    if not any(p.operators for p in packs):
        return
    try:
        operators = parsed_domain().actions
    except Exception as exc:  # pyperplan's parser raises plain errors
        names = ", ".join(p.name for p in packs)
        raise ExtensionError(f"the PDDL of pack(s) {names} does not parse with the domain: {exc}") from None
    for pack in packs:
        for row in pack.skills:
            if row.pddl_args is None:
                continue
            signature = operators[row.name].signature if row.name in operators else None
            if signature is None or any(i >= len(signature) for i in row.pddl_args):
                raise ExtensionError(f"pack {pack.name!r}: skill {row.name!r}: its pddl_args {list(row.pddl_args)} "
                                     "do not fit its operator's parameters")


# ---------------------------------------------------------------------------- training and models


def pack_examples(pack: ExtensionPack) -> list[Any]:
    """The pack's example sentences as corpus Examples (the pack must be installed: they use its types)."""
    from decomplex_bt.corpus.markup import check_files
    from decomplex_bt.nlu.language import load_language

    if pack.examples is None:
        return []
    examples, problems = check_files([pack.examples], load_language())
    if problems:
        raise CorpusError(f"{len(problems)} problems in the examples of pack {pack.name!r}:\n" + "\n".join(problems))
    for example in examples:
        example.source = f"extension:{pack.name}"
    return examples


def train_with_packs(examples: Sequence[Any], packs: Sequence[ExtensionPack], output_dir: str | Path | None,
                     spacy_model: str | None = None, augment_share: float | None = None) -> dict[str, Any]:
    """Train the models on ``examples`` plus every pack's examples; the manifest lists the packs.

    ``augment_share``: the share of examples that also train in a reworded copy
    (None: :data:`decomplex_bt.nlu.training.AUGMENT_SHARE`, the cross-validated one).
    """
    from decomplex_bt.nlu.model_files import DEFAULT_MODELS_DIR, MANIFEST_FILE
    from decomplex_bt.nlu.training import AUGMENT_SHARE, train_models

    if packs and output_dir is None:
        raise ExtensionError("train the models with an extension pack into a directory of their own (--output DIR): "
                             "the shipped models stay as they are")
    with installed(*packs):
        extra = [e for pack in packs for e in pack_examples(pack)]
        manifest = train_models([*examples, *extra], output_dir=output_dir, spacy_model=spacy_model,
                                augment_share=AUGMENT_SHARE if augment_share is None else augment_share)
    manifest[MANIFEST_KEY] = [p.to_manifest() for p in packs]
    manifest["extension_examples"] = len(extra)
    path = Path(output_dir if output_dir is not None else DEFAULT_MODELS_DIR) / MANIFEST_FILE
    path.write_text(json.dumps(manifest, indent=2) + "\n", encoding="utf-8")
    return manifest


def packs_of_models(models_dir: str | Path | None) -> list[ExtensionPack]:
    """The packs a models directory was trained with (its manifest's ``extensions``), loaded from where they were.

    ModelError when a pack is gone or has changed since (the model would not match it).
    """
    from decomplex_bt.nlu.model_files import DEFAULT_MODELS_DIR, MANIFEST_FILE

    path = Path(models_dir if models_dir is not None else DEFAULT_MODELS_DIR) / MANIFEST_FILE
    try:
        manifest = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return []  # no manifest: the model loader says what is wrong
    packs = []
    for entry in manifest.get(MANIFEST_KEY) or []:
        directory = Path(str(entry.get("directory", "")))
        try:
            pack = load_pack(directory)
        except ExtensionError as exc:
            raise ModelError(f"the models in {path.parent} were trained with the extension pack "
                             f"{entry.get('name')!r}, which cannot be loaded: {exc}") from None
        if entry.get("digest") and pack.digest != entry["digest"]:
            raise ModelError(f"the extension pack {pack.name!r} in {directory} changed since the models in "
                             f"{path.parent} were trained with it: train them again with --extra {directory}")
        packs.append(pack)
    return packs


__all__ = [
    "ENTRY_POINT_GROUP",
    "MANIFEST_KEY",
    "PACK_FILE",
    "ExtensionError",
    "ExtensionPack",
    "entry_point_packs",
    "installed",
    "load_pack",
    "pack_examples",
    "packs_of_models",
    "train_with_packs",
]
