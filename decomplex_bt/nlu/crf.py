"""A trained linear-chain CRF (a CRFsuite model file) and the inference the stages need.

Training and the model files are CRFsuite's (python-crfsuite). One labelling
of a whole sequence (task and dependency stages) is CRFsuite's own Viterbi and
marginals. The argument stage needs more: for every split point between two
tasks, the best labelling with the tokens on one side fixed to ``O``. For that
the weights are read out of the model once and scored with numpy; one pass
over a slice yields the constrained best score of *every* split at once. The
scores are exactly CRFsuite's: the sum of state-feature weights of an item's
attributes plus the transition weight from the previous label (CRFsuite's
CRF1d has no start/end transitions).
"""

from __future__ import annotations

import threading
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cached_property
from itertools import repeat
from pathlib import Path
from typing import Any

import numpy as np
import pycrfsuite

from decomplex_bt.errors import ModelError

ItemSeq = Sequence[Sequence[str]]
"""A sequence of items, each a list of attribute names (weight 1.0 each)."""

Edged = tuple[np.ndarray, int | None]
"""Emissions of a sequence and the label fixed next to it (before a forward pass, after a backward one), or None."""

SplitInput = tuple[np.ndarray, int | None, np.ndarray, int | None, int]
"""The arguments of :meth:`CRFModel.split_scores`: left, enter_from, right, exit_to, fixed."""


def train_crf(
    xseqs: Sequence[ItemSeq], yseqs: Sequence[Sequence[str]], path: str | Path, params: dict[str, Any]
) -> None:
    """Train a CRF with L-BFGS on ``xseqs``/``yseqs`` and write the CRFsuite model to ``path``.

    Deterministic: L-BFGS from zero weights, no shuffling.
    """
    if not xseqs:
        raise ModelError(f"no training sequences for {Path(path).name}; the corpus has no examples of this stage")
    trainer = pycrfsuite.Trainer(algorithm="lbfgs", verbose=False)
    for x, y in zip(xseqs, yseqs):
        trainer.append([list(item) for item in x], list(y))
    trainer.set_params(params)
    trainer.train(str(path))


@dataclass(frozen=True)
class _Weights:
    labels: tuple[str, ...]
    label_index: dict[str, int]
    attributes: dict[str, int]
    state: np.ndarray  # one row per attribute, plus an all-zero row for unknown ones
    transition: np.ndarray  # [from label, to label]


@dataclass(frozen=True)
class Prefixes:
    """A Viterbi forward pass over a sequence: the best path of any of its prefixes."""

    deltas: np.ndarray
    """Best score of items [0, t] ending in each label, one row per item t."""
    transition: np.ndarray

    def _last(self, end: int, exit_to: int | None) -> np.ndarray:
        final = self.deltas[end - 1]
        return final if exit_to is None else final + self.transition[:, exit_to]

    def score(self, end: int, exit_to: int | None = None) -> float:
        """Best score of items [0, end), followed by label ``exit_to`` if given."""
        return float(self._last(end, exit_to).max())

    def path(self, end: int, exit_to: int | None = None) -> list[int]:
        """Best label path of items [0, end), followed by label ``exit_to`` if given."""
        # back pointers of items 1 .. end-1, all in one numpy call: back[t-1][y] is the
        # best label of item t-1 before label y at item t (the first on ties)
        back = (self.deltas[: end - 1, :, None] + self.transition).argmax(axis=1).tolist()
        path = [int(self._last(end, exit_to).argmax())]
        for t in range(end - 2, -1, -1):
            path.append(back[t][path[-1]])
        path.reverse()
        return path


def _free_then_fixed_scores(
    emissions: np.ndarray, deltas: np.ndarray, transition: np.ndarray, fixed: int, fixed_after: bool
) -> list[float]:
    """:meth:`CRFModel.free_then_fixed` from the forward pass ``deltas`` over ``emissions``.

    With the sequence reversed and ``transition`` transposed, it is
    :meth:`CRFModel.fixed_then_free` from a backward pass (the same sums). The
    few sums per split are done on Python floats (the same IEEE arithmetic as
    numpy's, cheaper than numpy calls on arrays this small).
    """
    n = len(emissions)
    stay = float(transition[fixed, fixed])
    # best score of items [0, s) followed by ``fixed``, s = 1 .. n
    into = np.maximum.reduce(deltas + transition[:, fixed], axis=1).tolist()
    column = emissions[:, fixed].tolist()
    out = [0.0] * n
    tail = 0.0
    for k, s in enumerate(range(n - 1, 0, -1)):
        # score of labelling items [s, n) with ``fixed`` (entered from it at s-1 excluded),
        # summed from the last item on
        tail = column[s] if k == 0 else tail + column[s]
        out[s - 1] = into[s - 1] + (tail + stay * k)
        if fixed_after:
            out[s - 1] += stay
    out[n - 1] = into[n - 1] if fixed_after else float(deltas[-1].max())
    return out


class CRFModel:
    """A CRFsuite model: whole-sequence tagging by CRFsuite, constrained scoring with numpy.

    :meth:`tag` runs CRFsuite's own Viterbi and marginals (fastest for one
    labelling of a whole sequence). The numpy side (:meth:`emissions`,
    :meth:`viterbi`, :meth:`free_then_fixed`, :meth:`fixed_then_free` and both
    of those at once, :meth:`split_scores`) reads the weights out of the model
    on first use.
    """

    def __init__(self, path: Path, tagger: pycrfsuite.Tagger):
        self.path = path
        self._tagger = tagger
        self._lock = threading.Lock()  # a CRFsuite tagger holds the current sequence

    @classmethod
    def load(cls, path: str | Path) -> "CRFModel":
        """Open a CRFsuite model file (ModelError if it is missing or not a model)."""
        path = Path(path)
        if not path.is_file():
            raise ModelError(f"model file {path} not found; run `decomplex-bt train` or pass --models DIR")
        tagger = pycrfsuite.Tagger()
        try:
            tagger.open(str(path))
        except (OSError, ValueError, RuntimeError) as exc:
            raise ModelError(f"{path} is not a CRFsuite model ({exc}); retrain with `decomplex-bt train`") from exc
        return cls(path, tagger)

    def tag(self, xseq: ItemSeq) -> tuple[list[str], list[float]]:
        """The best labels of a sequence and the marginal probability of each chosen label."""
        if not xseq:
            return [], []
        with self._lock:
            self._tagger.set(xseq)
            labels = self._tagger.tag()
            return labels, [self._tagger.marginal(y, t) for t, y in enumerate(labels)]

    @cached_property
    def _weights(self) -> _Weights:
        with self._lock:
            info = self._tagger.info()
        labels = tuple(sorted(info.labels, key=info.labels.get))
        label_index = {label: i for i, label in enumerate(labels)}
        attrs: dict[str, int] = {}
        rows: list[tuple[int, int, float]] = []
        for (attr, label), weight in info.state_features.items():
            rows.append((attrs.setdefault(attr, len(attrs)), label_index[label], weight))
        state = np.zeros((len(attrs) + 1, len(labels)))
        for a, y, w in rows:
            state[a, y] = w
        transition = np.zeros((len(labels), len(labels)))
        for (src, dst), weight in info.transitions.items():
            transition[label_index[src], label_index[dst]] = weight
        return _Weights(labels, label_index, attrs, state, transition)

    @property
    def labels(self) -> tuple[str, ...]:
        """The labels, in the order of the columns of :meth:`emissions`."""
        return self._weights.labels

    @property
    def label_index(self) -> dict[str, int]:
        return self._weights.label_index

    @property
    def transition(self) -> np.ndarray:
        return self._weights.transition

    # -- scoring ------------------------------------------------------------
    def emissions(self, xseq: ItemSeq) -> np.ndarray:
        """State scores, one row per item and one column per label."""
        w = self._weights
        get = w.attributes.get
        pad = len(w.attributes)  # the all-zero row
        flat: list[int] = []
        starts: list[int] = []
        for item in xseq:
            starts.append(len(flat))
            flat.append(pad)
            # unknown attributes map to the all-zero row
            flat += map(get, item, repeat(pad))
        if not starts:
            return np.zeros((0, len(w.labels)))
        rows = w.state.take(np.fromiter(flat, dtype=np.intp, count=len(flat)), axis=0)
        return np.add.reduceat(rows, starts, axis=0)

    @cached_property
    def _both_ways(self) -> np.ndarray:
        """The transitions of a forward and of a backward pass, [pass, label before, label after]."""
        return np.stack([self.transition, self.transition.T])

    def _sweeps(
        self, forwards: Sequence[Edged], backwards: Sequence[Edged]
    ) -> tuple[list[np.ndarray], list[np.ndarray]]:
        """Max-product passes over many sequences at once: forward over ``forwards``, backward over ``backwards``.

        ``forwards``: (emissions, the label entered from or None);
        ``backwards``: (emissions, the label followed by or None). Returns the
        ``deltas`` of each forward pass (row t: best score of items [0, t]
        ending in each label, entered from the given label) and the ``phis`` of
        each backward pass (row t: best score of items [t, n) starting in each
        label, followed by the given label). All passes run side by side in one
        loop (a backward one as a forward pass over the reversed sequence with
        the transitions transposed; the same sums, so the same scores): the
        arrays are tiny and numpy's per-call overhead dominates. The passes are
        kept longest first, so that the steps past the end of most of them work on the longer ones only.
        """
        sequences = [e for e, _ in forwards] + [e[::-1] for e, _ in backwards]
        edges = [None if y is None else self.transition[y] for _, y in forwards]
        edges += [None if y is None else self.transition[:, y] for _, y in backwards]
        k = len(self.labels)
        sizes = [len(seq) for seq in sequences]
        order = sorted(range(len(sequences)), key=sizes.__getitem__, reverse=True)
        lengths = [sizes[p] for p in order]
        steps = lengths[0] if lengths else 0
        # (a, end): the steps up to ``end`` run the first ``a`` passes (in ``order``). A segment lasts
        # while at least half of its passes still run (a few passes are cheaper padded than sliced).
        segments, a = [], len(lengths)
        while a:
            end = lengths[(a - 1) // 2]
            segments.append((a, end))
            a = sum(1 for n in lengths[:a] if n > end)
        # pass q runs over sequences[order[q]] with transitions[q] ([label before, label after])
        transitions = self._both_ways[[0 if p < len(forwards) else 1 for p in order]]
        rows = np.zeros((steps, len(order), k))  # the emissions of each step, zeros past a sequence's end
        for q, p in enumerate(order):
            rows[: lengths[q], q] = sequences[p]
        scores = np.empty((steps, len(order), k))
        if steps:
            scores[0] = rows[0]
            for q, p in enumerate(order):
                if edges[p] is not None:
                    scores[0, q] += edges[p]
        m = np.empty((len(order), k, k))
        add, best = np.add, np.maximum.reduce
        start = 1
        for a, end in segments:
            # views of the segment's passes made once (numpy's indexing costs as much as the sums)
            running, within, scored, emitted = transitions[:a], m[:a], scores[:, :a], rows[:, :a]
            for t in range(start, end):
                add(scored[t - 1][:, :, None], running, out=within)  # [pass, label before, label after]
                best(within, axis=1, out=scored[t])
                scored[t] += emitted[t]
            start = max(start, end)
        passes_of: list[np.ndarray] = [np.empty(0)] * len(order)
        for q, p in enumerate(order):
            passes_of[p] = scores[: lengths[q], q]
        return passes_of[: len(forwards)], [phis[::-1] for phis in passes_of[len(forwards) :]]

    def viterbi(
        self, emissions: np.ndarray, enter_from: int | None = None, exit_to: int | None = None
    ) -> tuple[list[int], float]:
        """The best label path (label indices) and its score.

        ``enter_from`` / ``exit_to``: the label fixed just before the first /
        just after the last item (the sequence is a slice of a longer one).
        """
        return self.viterbi_batch([(emissions, enter_from, exit_to)])[0]

    def viterbi_batch(
        self, sequences: Sequence[tuple[np.ndarray, int | None, int | None]]
    ) -> list[tuple[list[int], float]]:
        """:meth:`viterbi` of each (emissions, enter_from, exit_to), all passes run together."""
        nonempty = [(e, enter_from) for e, enter_from, _ in sequences if len(e)]
        deltas = iter(self._sweeps(nonempty, [])[0])
        out: list[tuple[list[int], float]] = []
        for e, _, exit_to in sequences:
            if not len(e):
                out.append(([], 0.0))
                continue
            prefixes = Prefixes(next(deltas), self.transition)
            out.append((prefixes.path(len(e), exit_to), prefixes.score(len(e), exit_to)))
        return out

    def split_scores(
        self, left: np.ndarray, enter_from: int | None, right: np.ndarray, exit_to: int | None, fixed: int
    ) -> tuple[list[float], Prefixes, list[float]]:
        """Both sides of the split points between two sequences that overlap, in one pass each way.

        ``left``: ``free_then_fixed(left, fixed, enter_from, fixed_after=True)``;
        ``right``: ``fixed_then_free(right, fixed, exit_to, fixed_before=True)``.
        Returns the left scores, the left forward pass and the right scores.
        """
        return self.split_scores_batch([(left, enter_from, right, exit_to, fixed)])[0]

    def split_scores_batch(self, splits: Sequence[SplitInput]) -> list[tuple[list[float], Prefixes, list[float]]]:
        """:meth:`split_scores` of each (left, enter_from, right, exit_to, fixed), all passes run together."""
        deltas, phis = self._sweeps([(s[0], s[1]) for s in splits], [(s[2], s[3]) for s in splits])
        t = self.transition
        return [
            (
                _free_then_fixed_scores(left, d, t, fixed, True),
                Prefixes(d, t),
                _free_then_fixed_scores(right[::-1], phi[::-1], t.T, fixed, True)[::-1],
            )
            for (left, _, right, _, fixed), d, phi in zip(splits, deltas, phis)
        ]

    def free_then_fixed(
        self, emissions: np.ndarray, fixed: int, enter_from: int | None = None, fixed_after: bool = False
    ) -> tuple[np.ndarray, "Prefixes"]:
        """out[s-1], s = 1..n: best score when items [0, s) are free and items [s, n) get label ``fixed``.

        ``fixed_after``: the sequence goes on past the slice with ``fixed``
        labels. Also returns the forward pass, from which the best path of any
        free prefix can be read.
        """
        deltas = self._sweeps([(emissions, enter_from)], [])[0][0]
        scores = _free_then_fixed_scores(emissions, deltas, self.transition, fixed, fixed_after)
        return np.array(scores), Prefixes(deltas, self.transition)

    def fixed_then_free(
        self, emissions: np.ndarray, fixed: int, exit_to: int | None = None, fixed_before: bool = False
    ) -> np.ndarray:
        """out[s], s = 0..n-1: best score when items [0, s) get label ``fixed`` and items [s, n) are free.

        ``fixed_before``: the slice is preceded by items labelled ``fixed``.
        """
        phis = self._sweeps([], [(emissions, exit_to)])[1][0]
        scores = _free_then_fixed_scores(emissions[::-1], phis[::-1], self.transition.T, fixed, fixed_before)
        return np.array(scores[::-1])
