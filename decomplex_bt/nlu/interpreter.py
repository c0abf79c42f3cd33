"""The Interpreter: one instruction text to an Interpretation (tasks, arguments, graph).

Loads the spaCy pipeline and the trained CRFs once; each instruction is parsed
once and the stages share that parse (:class:`DocFeatures`). The stages are
also exposed one by one (:meth:`Interpreter.tag_tasks`,
:meth:`Interpreter.tag_arguments`, :meth:`Interpreter.label_dependencies`) so
the evaluation can feed a stage gold input.

Before the parse, :meth:`Interpreter.interpret` and
:meth:`Interpreter.interpret_batch` repair the spelling of words nobody knows
(:mod:`decomplex_bt.nlu.spelling`; on by default, ``repair_spelling=False``
switches it off): the Interpretation is of the corrected text and lists the
corrections.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterable, Sequence
from pathlib import Path

from spacy.language import Language
from spacy.tokens import Doc

from decomplex_bt.contract.errors import InputError
from decomplex_bt.contract.interpretation import ControlFlowGraph, Interpretation, Task
from decomplex_bt.contract.limits import check_instruction_text  # the one input check of every entry point
from decomplex_bt.graph import build_graph
from decomplex_bt.nlu.argument_tagger import ArgumentTagger
from decomplex_bt.nlu.coordination import split_coordination
from decomplex_bt.nlu.coreference import resolve_references
from decomplex_bt.nlu.dependency_rules import repair_dependencies
from decomplex_bt.nlu.dependency_tagger import DependencyTagger
from decomplex_bt.nlu.features import DocFeatures, doc_features
from decomplex_bt.nlu.language import load_language, parsing_zone
from decomplex_bt.nlu.model_files import DEFAULT_MODELS_DIR
from decomplex_bt.nlu.spelling import RepairedText, SpellingRepair
from decomplex_bt.nlu.tagging import TaggingInput, with_tagged
from decomplex_bt.nlu.task_tagger import TaskTagger, mention_tasks
from decomplex_bt.nlu.variants import check_association, check_variant


class Interpreter:
    """The DeComplex language pipeline with its models loaded (``spelling`` None: no spelling repair)."""

    def __init__(
        self,
        nlp: Language,
        tasks: TaskTagger,
        arguments: ArgumentTagger,
        dependencies: DependencyTagger,
        merge: bool = True,
        spelling: SpellingRepair | None = None,
    ):
        self.nlp = nlp
        self.task_tagger = tasks
        self.argument_tagger = arguments
        self.dependency_tagger = dependencies
        self.merge = merge
        self.spelling = spelling

    @classmethod
    def load(
        cls,
        models_dir: str | Path | None = None,
        spacy_model: str | None = None,
        association: str = "max_joint",
        dependency_model: str = "full",
        merge: bool = True,
        repair_spelling: bool = True,
    ) -> Interpreter:
        """Load the spaCy model, the trained models (the shipped ones by default) and the spelling word list."""
        check_association(association)
        check_variant(dependency_model)
        root = Path(models_dir) if models_dir is not None else DEFAULT_MODELS_DIR
        return cls(
            nlp=load_language(spacy_model),
            tasks=TaskTagger.load(root),
            arguments=ArgumentTagger.load(root, association),
            dependencies=DependencyTagger.load(root, dependency_model),
            merge=merge,
            spelling=SpellingRepair.load() if repair_spelling else None,
        )

    # -- the stages ---------------------------------------------------------
    def features(self, doc: Doc) -> DocFeatures:
        """The shared per-token features of a parsed instruction."""
        return doc_features(doc)

    def tag_tasks(self, df: DocFeatures) -> list[Task]:
        """Stage 1: the tasks (type, lexical unit, sentence, type confidence), no arguments."""
        return mention_tasks(df, self.task_tagger.tag(df))

    def tag_tasks_batch(self, dfs: Sequence[DocFeatures]) -> list[list[Task]]:
        """:meth:`tag_tasks` of many instructions, tagged as one batch."""
        return [mention_tasks(df, mentions) for df, mentions in zip(dfs, self.task_tagger.tag_batch(dfs))]

    def tag_arguments(self, df: DocFeatures, tasks: Sequence[Task]) -> list[Task]:
        """Stage 2 (+3): ``tasks`` with their arguments tagged and pronouns resolved."""
        return self.tag_arguments_batch([df], [tasks])[0]

    def tag_arguments_batch(self, dfs: Sequence[DocFeatures], tasks: Sequence[Sequence[Task]]) -> list[list[Task]]:
        """:meth:`tag_arguments` of many instructions (``tasks[k]`` those of ``dfs[k]``), tagged as one batch."""
        found = self.argument_tagger.tag_batch([TaggingInput.of(df, ts) for df, ts in zip(dfs, tasks)])
        return [
            resolve_references(df, with_tagged(ts, arguments=arguments)) for df, ts, arguments in zip(dfs, tasks, found)
        ]

    def label_dependencies(self, df: DocFeatures, tasks: Sequence[Task]) -> list[Task]:
        """Stage 4: ``tasks`` with dependency labels and their confidences (the dependency rules applied)."""
        labelled = with_tagged(tasks, dependencies=self.dependency_tagger.label_batch([TaggingInput.of(df, tasks)])[0])
        return repair_dependencies(labelled, df.text)

    def graph(self, tasks: Sequence[Task], text: str | None = None) -> ControlFlowGraph:
        """Stage 5: the control flow graph of ``tasks`` in the instruction ``text`` (merging as configured)."""
        return build_graph(list(tasks), merge=self.merge, text=text)

    # -- whole instructions -------------------------------------------------
    def interpret_doc(self, text: str, doc: Doc) -> Interpretation:
        """Run every stage on an instruction already parsed by :attr:`nlp`."""
        return self.interpret_docs([text], [doc])[0]

    def interpret_docs(self, texts: Sequence[str], docs: Sequence[Doc]) -> list[Interpretation]:
        """Run every stage on instructions already parsed by :attr:`nlp`, one stage over all of them at a time.

        A stage's model and code stay warm in the CPU caches while it runs over
        the whole batch (measured a few per cent faster than doc after doc).
        """
        parsed = {k: self.features(doc) for k, (text, doc) in enumerate(zip(texts, docs)) if text.strip()}
        found: list[list[Task]] = [[] for _ in texts]
        for k, tasks in zip(parsed, self.tag_tasks_batch(list(parsed.values()))):
            found[k] = tasks
        tagged = [k for k, tasks in enumerate(found) if tasks]
        # stages 2 and 4 both need only each task's lexical unit and type: each task is copied once,
        # with its arguments and its dependency label (a dataclass copy costs as much as a tagging step)
        inputs = [TaggingInput.of(parsed[k], found[k]) for k in tagged]
        arguments = self.argument_tagger.tag_batch(inputs)
        dependencies = self.dependency_tagger.label_batch(inputs)
        for k, given, args, labels in zip(tagged, inputs, arguments, dependencies):
            labelled = repair_dependencies(with_tagged(found[k], arguments=args, dependencies=labels), texts[k])
            resolved = resolve_references(given.features, labelled)
            found[k] = split_coordination(resolved, given.features)  # one task per coordinated argument
        return [
            Interpretation(instruction=text, tasks=tasks, graph=self.graph(tasks, text)) if tasks
            else Interpretation(instruction=text)
            for text, tasks in zip(texts, found)
        ]

    def repair(self, text: str, names: Iterable[str] = ()) -> RepairedText:
        """``text`` with its spelling repaired against the word list and ``names`` (unchanged when repair is off)."""
        if self.spelling is None:
            return RepairedText(original=text, corrected=text)
        return self.spelling.repair(text, names)

    def interpret(self, text: str, names: Iterable[str] = ()) -> Interpretation:
        """The Interpretation of one instruction (InputError for unusable text).

        ``names``: words the world knows (:func:`decomplex_bt.nlu.spelling.world_words`),
        never corrected and proposed as corrections.
        """
        text = check_instruction_text(text)
        if not text.strip():
            return Interpretation(instruction=text)
        repaired = self.repair(text, names)
        with parsing_zone(self.nlp):  # nothing of the parse outlives it: the Interpretation is plain data
            interpretation = self.interpret_doc(repaired.corrected, self.nlp(repaired.corrected))
        return _with_corrections(interpretation, repaired)

    def interpret_batch(self, texts: Iterable[str], names: Iterable[str] = ()) -> list[Interpretation]:
        """Interpretations of many instructions, parsed together with ``nlp.pipe`` (order kept)."""
        checked = []
        for k, text in enumerate(texts, 1):
            try:
                checked.append(check_instruction_text(text))
            except InputError as exc:
                raise InputError(f"instruction {k}: {exc}") from None
        names = list(names)
        repaired = [self.repair(text, names) for text in checked]
        # One spaCy batch at a time, parsed whole before any of it is interpreted:
        # consuming nlp.pipe's docs one by one interleaves its last components with
        # the CRFs doc by doc, which thrashes the CPU caches (measured ~10-20% slower).
        size = self.nlp.batch_size
        out: list[Interpretation] = []
        for lo in range(0, len(repaired), size):
            chunk = [r.corrected for r in repaired[lo : lo + size]]
            with parsing_zone(self.nlp):
                docs = list(self.nlp.pipe(chunk))
                out.extend(self.interpret_docs(chunk, docs))
                del docs
        return [_with_corrections(interp, r) for interp, r in zip(out, repaired)]


def _with_corrections(interp: Interpretation, repaired: RepairedText) -> Interpretation:
    """``interp`` (of the corrected text) with the text as written and the corrections, when there were any."""
    if not repaired.changed:
        return interp
    return dataclasses.replace(interp, original_instruction=repaired.original, corrections=list(repaired.corrections))
