"""Stage 2, argument identification: a CRF labels BIO roles for one task at a time.

Which tokens a task may take its arguments from is its *association*. Every
task owns a contiguous region of tokens around its lexical unit; the regions
of neighbouring tasks meet at a split point somewhere between their lexical
units (tokens before the first task belong to it, tokens after the last to
the last). Three variants decide the split points:

- ``none``: no association at all; one labelling over the whole text without
  the task-association feature, shared by every task (the paper's ablation);
- ``naive``: a token between two tasks goes to the task whose clause it is in
  (the nearest of the two lexical units above it in the parse), else to the
  nearest task;
- ``max_joint`` (the seed's method): the CRF labels each task over the whole
  text with the task-association feature g; every split point between task
  i and task i+1 is a hypothesis (the tokens outside a task's region are
  fixed to O for it), and the one maximising P(labels of task i) · P(labels
  of task i+1) is kept.

The naive and max_joint models share the features; the naive one is trained
on the parse-based regions, the max_joint one on whole texts.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from spacy.tokens import Doc

from decomplex_bt.contract.interpretation import Argument, Task
from decomplex_bt.nlu.argument_features import association_features, base_items
from decomplex_bt.nlu.crf import CRFModel, Edged, Prefixes, VariantTagger
from decomplex_bt.nlu.features import DocFeatures, token_span
from decomplex_bt.nlu.model_files import argument_model_file
from decomplex_bt.nlu.tagging import TaggingInput
from decomplex_bt.nlu.variants import check_association

OUTSIDE = "O"


# -- gold labels and regions -------------------------------------------------
def argument_token_spans(doc: Doc, task: Task) -> list[tuple[str, int, int]]:
    """(role, first token, end token) of each gold argument of ``task``."""
    out = []
    for arg in task.arguments:
        span = token_span(doc, arg.start, arg.end)
        if span is not None:
            out.append((arg.role, span[0], span[1]))
    return out


def bio_labels(n: int, spans: Sequence[tuple[str, int, int]], lo: int = 0, hi: int | None = None) -> list[str]:
    """BIO labels for tokens [lo, hi) from (role, start, end) spans; spans crossing the edge are cut."""
    hi = n if hi is None else hi
    labels = [OUTSIDE] * (hi - lo)
    for role, start, end in spans:
        first = True
        for i in range(max(start, lo), min(end, hi)):
            labels[i - lo] = ("B-" if first else "I-") + role
            first = False
    return labels


_CLITICS = frozenset({"'s", "'re", "'m", "'ve", "'ll", "'d", "n't", "\u2019s", "\u2019re", "\u2019m", "\u2019ve", "\u2019ll", "\u2019d"})
"""Clitics of the word before them: no argument opens with one ("there's milk": the theme is "milk")."""


def arguments_from_labels(df: DocFeatures, labels: Sequence[str], lo: int = 0) -> list[Argument]:
    """Arguments from BIO labels of tokens starting at ``lo`` (an I- without B- opens a span; a leading clitic is left out)."""
    args: list[Argument] = []
    current: tuple[str, int, int] | None = None

    def close() -> None:
        if current is not None:
            role, s, e = current
            while s < e and df.words[s] in _CLITICS:
                s += 1
            if s == e:
                return
            text = df.span_text(s, e)
            args.append(Argument(role=role, text=text, start=df.token_starts[s], end=df.token_ends[e - 1]))

    for k, label in enumerate(labels):
        i = lo + k
        if label == OUTSIDE:
            close()
            current = None
            continue
        prefix, role = label.split("-", 1)
        if prefix == "I" and current is not None and current[0] == role and current[2] == i:
            current = (role, current[1], i + 1)
        else:
            close()
            current = (role, i, i + 1)
    close()
    return args


def regions_from_splits(lus: Sequence[int], splits: Sequence[int], n: int) -> list[tuple[int, int]]:
    """Token range of each task, given the split point (first token of task j+1) of each gap j."""
    bounds = [0, *splits, n]
    return [(bounds[k], bounds[k + 1]) for k in range(len(lus))]


def naive_splits(df: DocFeatures, lus: Sequence[int]) -> list[int]:
    """Split points by the parse: a gap token goes to the task whose lexical unit governs it."""
    lu_set = set(lus)
    splits = []
    for j in range(len(lus) - 1):
        left, right = lus[j], lus[j + 1]
        split = right
        for i in range(left + 1, right):
            governor = next((a for a in df.ancestors[i] if a in lu_set), None)
            if governor is None or governor not in (left, right):
                goes_right = (right - i) < (i - left)
            else:
                goes_right = governor == right
            if goes_right:
                split = i
                break
        splits.append(split)
    return splits


def _window_emissions(
    model: CRFModel, instructions: Sequence[TaggingInput], windows: Sequence[Sequence[tuple[int, int]]]
) -> list[list[np.ndarray]]:
    """The emissions of each task's window (base items plus the task's g), for a batch in one call.

    Every item's score is its own sum, so scoring the base items and all
    windows' g of all instructions together gives the same numbers as one
    call each (numpy's per-call overhead is most of the cost on one).
    """
    items: list[list[str]] = []
    for (df, lus, types), window in zip(instructions, windows):
        if lus:
            items += base_items(df)
            for (lo, hi), lu, tt in zip(window, lus, types):
                items += association_features(df, lu, tt, lus, lo, hi)
    scores = model.emissions(items)
    out: list[list[np.ndarray]] = []
    at = 0
    for (df, lus, _), window in zip(instructions, windows):
        if not lus:
            out.append([])
            continue
        base, at = at, at + len(df.words)
        own = []
        for lo, hi in window:
            own.append(scores[base + lo : base + hi] + scores[at : at + hi - lo])
            at += hi - lo
        out.append(own)
    return out


def _best_split(
    scored: tuple[list[float], Prefixes, list[float]], lo: int, left: int, right: int, provisional: int, outside: int
) -> tuple[int, list[int]]:
    """The split of the gap between lexical units ``left`` and ``right`` and the left task's labels up to it.

    ``scored``: :meth:`CRFModel.split_scores` of the gap, its left task starting at ``lo``.
    """
    free_left, prefixes, free_right = scored
    # the candidate splits s = left + 1 .. right
    joint = [a + b for a, b in zip(free_left[left - lo : right - lo], free_right[: right - left])]
    # Splits that only move O-labelled tokens from one task to the other tie;
    # of those, keep the (first) one nearest the parse-based split.
    top = max(joint) - 1e-6
    best = [s for s, score in enumerate(joint, left + 1) if score >= top]
    split = min(best, key=lambda s: abs(s - provisional))
    return split, prefixes.path(split - lo, outside)


class ArgumentTagger(VariantTagger):
    """The trained argument CRF of one association variant (:attr:`variant`: none, naive or max_joint)."""

    check = staticmethod(check_association)
    model_file = staticmethod(argument_model_file)

    def tag(self, df: DocFeatures, lus: Sequence[int], types: Sequence[str]) -> list[list[Argument]]:
        """The arguments of each task (lexical-unit token ``lus[k]``, type ``types[k]``)."""
        return self.tag_batch([TaggingInput(df, lus, types)])[0]

    def tag_batch(self, instructions: Sequence[TaggingInput]) -> list[list[list[Argument]]]:
        """:meth:`tag` of each (features, lexical units, types), the Viterbi passes of all run together.

        The passes over the tiny arrays of one instruction cost mostly numpy's
        per-call overhead: side by side, one loop serves a whole batch.
        """
        model = self.model
        if self.variant == "none":
            return [self._tag_unassociated(df, lus) for df, lus, _ in instructions]
        # Task k's arguments can only come from between its neighbours' lexical
        # units: its window. Emissions are linear in the attributes, so the
        # task-independent part is scored once for the whole text.
        windows = [
            [(lus[k - 1] + 1 if k else 0, lus[k + 1] if k + 1 < len(lus) else len(df.words)) for k in range(len(lus))]
            for df, lus, _ in instructions
        ]
        emissions = _window_emissions(model, instructions, windows)
        splits = [naive_splits(df, lus) for df, lus, _ in instructions]
        paths: list[list[list[int] | None]] = [[None] * len(lus) for _, lus, _ in instructions]
        if self.variant == "max_joint":
            sizes = [len(df.words) for df, _, _ in instructions]
            splits, paths = self.max_joint_splits(emissions, [lus for _, lus, _ in instructions], splits, sizes)
        outside = model.label_index[OUTSIDE]
        # the labels of each task still without a path, in one batch of Viterbi passes
        regions = [regions_from_splits(lus, sp, len(df.words)) for (df, lus, _), sp in zip(instructions, splits)]
        # max_joint labels each task over the whole text: the tokens of other tasks' regions are fixed to O
        fixed_around = self.variant == "max_joint"
        pending = []
        for (df, _, _), region, window, e, path in zip(instructions, regions, windows, emissions, paths):
            n = len(df.words)
            for k, ((lo, hi), (wlo, _)) in enumerate(zip(region, window)):
                if path[k] is None:
                    enter = outside if fixed_around and lo > 0 else None
                    leave = outside if fixed_around and hi < n else None
                    pending.append((e[k][lo - wlo : hi - wlo], enter, leave))
        found = iter(model.viterbi_batch(pending) if pending else [])
        labels = model.labels
        return [
            [
                arguments_from_labels(df, [labels[y] for y in (p if p is not None else next(found)[0])], lo)
                for (lo, _), p in zip(region, path)
            ]
            for (df, _, _), region, path in zip(instructions, regions, paths)
        ]

    def _tag_unassociated(self, df: DocFeatures, lus: Sequence[int]) -> list[list[Argument]]:
        """Association ``none``: one labelling over the whole text, shared by every task."""
        if not lus:
            return []
        labels, _ = self.model.tag(base_items(df))
        shared = arguments_from_labels(df, labels)
        return [list(shared) for _ in lus]

    def max_joint_splits(
        self,
        emissions: Sequence[list[np.ndarray]],
        lus: Sequence[Sequence[int]],
        provisional: Sequence[list[int]],
        sizes: Sequence[int],
    ) -> tuple[list[list[int]], list[list[list[int] | None]]]:
        """Choose each gap's split by the joint probability of the two tasks' label sequences.

        One entry per instruction (``sizes``: its number of tokens); the same
        gap of every instruction is scored in one batch of passes. The model
        labels each task over the whole text (with the task's g
        feature); a split s between task j and task j+1 fixes the gap tokens
        from s on to O for task j and those before s to O for task j+1. The
        input is the same for every hypothesis, so each task's partition
        function is constant and the joint probability is maximised by the
        sum of the two constrained best-path scores. Gaps are decided left to
        right: task j's tokens before the previous split are fixed to O, task
        j+1's after the provisional (parse-based) split of the next gap too.
        ``emissions[k]`` covers task k's window, from just after the previous
        lexical unit to just before the next one; the O labels beyond it add
        the same score to every hypothesis and are left out. Returns the
        splits and, for every task but the last, its best labels in its region
        (read off the same forward pass); on fewer than :attr:`ALL_STARTS_BELOW`
        instructions the last task's too (:meth:`_max_joint_all_starts`).
        """
        if len(lus) < self.ALL_STARTS_BELOW:
            return self._max_joint_all_starts(emissions, lus, provisional, sizes)
        model = self.model
        outside = model.label_index[OUTSIDE]
        splits = [list(p) for p in provisional]
        paths: list[list[list[int] | None]] = [[None] * len(t) for t in lus]
        starts = [0] * len(lus)  # the first token of each instruction's current left task
        for j in range(max((len(t) - 1 for t in lus), default=0)):
            batch = [d for d in range(len(lus)) if j < len(lus[d]) - 1]
            inputs = []
            for d in batch:
                lo, n, e = starts[d], sizes[d], emissions[d]
                left, right = lus[d][j], lus[d][j + 1]
                left_window = lus[d][j - 1] + 1 if j else 0
                hi = splits[d][j + 1] if j + 1 < len(splits[d]) else n
                # left task: items [lo, right), free up to s, O from s on; index s - lo - 1
                # right task: items [left + 1, hi), O before s, free from s on; index s - left - 1
                inputs.append((
                    e[j][lo - left_window : right - left_window], outside if lo > 0 else None,
                    e[j + 1][: hi - left - 1], outside if hi < n else None, outside,
                ))
            for d, scored in zip(batch, model.split_scores_batch(inputs)):
                split, paths[d][j] = _best_split(scored, starts[d], lus[d][j], lus[d][j + 1], provisional[d][j], outside)
                splits[d][j] = starts[d] = split
        return splits, paths

    ALL_STARTS_BELOW = 8
    """:meth:`max_joint_splits` on fewer instructions than this runs its passes in one batch (see :meth:`_max_joint_all_starts`)."""

    def _max_joint_all_starts(
        self,
        emissions: Sequence[list[np.ndarray]],
        lus: Sequence[Sequence[int]],
        provisional: Sequence[list[int]],
        sizes: Sequence[int],
    ) -> tuple[list[list[int]], list[list[list[int] | None]]]:
        """:meth:`max_joint_splits` with every pass it may need run in one batch, the last task's labels too.

        Gap by gap, each gap's passes wait for the previous split (where its
        left task starts); on a few instructions the passes are too small for
        numpy to pay (its per-call overhead is most of the cost). Here the
        left task's forward pass is run from *every* start the previous gap
        may choose, and all gaps' backward passes (which do not depend on
        the previous split), side by side in one batch; then the gaps are
        decided left to right as there, from the same passes (a pass's sums
        are its own, whatever runs beside it): the same splits and labels.
        The last task's labels are read off its forward pass from its start.
        """
        model = self.model
        outside = model.label_index[OUTSIDE]
        forwards: list[Edged] = []
        backwards: list[Edged] = []
        forward_of: dict[tuple[int, int, int], int] = {}  # (instruction, task, first token) -> its forward pass
        back_of: dict[tuple[int, int], int] = {}  # (instruction, gap) -> the backward pass of the gap's right task
        for d, (task_lus, n, e) in enumerate(zip(lus, sizes, emissions)):
            for k in range(len(task_lus)):
                window = task_lus[k - 1] + 1 if k else 0
                end = task_lus[k + 1] if k + 1 < len(task_lus) else n  # the next lexical unit, or the text's end
                for lo in range(window, task_lus[k] + 1) if k else (0,):
                    forward_of[d, k, lo] = len(forwards)
                    forwards.append((e[k][lo - window : end - window], outside if lo > 0 else None))
            for j in range(len(task_lus) - 1):
                hi = provisional[d][j + 1] if j + 1 < len(provisional[d]) else n
                back_of[d, j] = len(backwards)
                backwards.append((e[j + 1][: hi - task_lus[j] - 1], outside if hi < n else None))
        deltas, phis = model.passes(forwards, backwards)
        splits = [list(p) for p in provisional]
        paths: list[list[list[int] | None]] = [[None] * len(t) for t in lus]
        for d, task_lus in enumerate(lus):
            if not task_lus:
                continue
            lo = 0  # where the current left task starts
            for j in range(len(task_lus) - 1):
                f, b = forward_of[d, j, lo], back_of[d, j]
                scored = model.split_scores_of(forwards[f][0], deltas[f], backwards[b][0], phis[b], outside)
                split, paths[d][j] = _best_split(scored, lo, task_lus[j], task_lus[j + 1], provisional[d][j], outside)
                splits[d][j] = lo = split
            # the last task's region runs to the end of the text: nothing fixed after it
            last = forward_of[d, len(task_lus) - 1, lo]
            paths[d][-1] = Prefixes(deltas[last], model.transition).path(len(forwards[last][0]))
        return splits, paths
