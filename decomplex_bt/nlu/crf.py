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
        self, forward: np.ndarray | None, enter_from: int | None, backward: np.ndarray | None, exit_to: int | None
    ) -> tuple[np.ndarray, np.ndarray]:
        """Max-product passes over two sequences at once: forward over ``forward``, backward over ``backward``.

        Returns ``deltas`` (row t: best score of items [0, t] ending in each
        label, entered from ``enter_from`` if given) and ``phis`` (row t: best
        score of items [t, n) starting in each label, followed by ``exit_to``
        if given). The two passes run side by side in one loop (the backward one
        as a forward pass over the reversed sequence with the transitions
        transposed; the same sums, so the same scores): the arrays are tiny and
        numpy's per-call overhead dominates. A missing sequence gives an empty
        result.
        """
        # pass p runs over sequences[p], with transitions[p]: the forward one, the backward one or both
        first = 0 if forward is not None else 1
        last = 2 if backward is not None else 1
        sequences = [forward, None if backward is None else backward[::-1]][first:last]
        edges = [
            None if enter_from is None else self.transition[enter_from],
            None if exit_to is None else self.transition[:, exit_to],
        ][first:last]
        transitions = self._both_ways[first:last]
        passes, k = len(sequences), len(self.labels)
        lengths = [len(seq) for seq in sequences]
        steps = max(lengths, default=0)
        if passes == 1:
            rows = sequences[0][:, None, :]  # the emissions of each step
        else:
            rows = np.zeros((steps, passes, k))  # padded with zeros
            for p, seq in enumerate(sequences):
                rows[: lengths[p], p] = seq
        scores = np.empty((steps, passes, k))
        if steps:
            scores[0] = rows[0]
            for p, edge in enumerate(edges):
                if edge is not None:
                    scores[0, p] += edge
        m = np.empty((passes, k, k))
        add, best = np.add, np.maximum.reduce
        for t in range(1, steps):
            add(scores[t - 1][:, :, None], transitions, out=m)  # [pass, label before, label after]
            best(m, axis=1, out=scores[t])
            scores[t] += rows[t]
        empty = np.zeros((0, k))
        deltas = scores[: lengths[0], 0] if forward is not None else empty
        phis = scores[: lengths[-1], -1][::-1] if backward is not None else empty
        return deltas, phis

    def viterbi(
        self, emissions: np.ndarray, enter_from: int | None = None, exit_to: int | None = None
    ) -> tuple[list[int], float]:
        """The best label path (label indices) and its score.

        ``enter_from`` / ``exit_to``: the label fixed just before the first /
        just after the last item (the sequence is a slice of a longer one).
        """
        if len(emissions) == 0:
            return [], 0.0
        prefixes = Prefixes(self._sweeps(emissions, enter_from, None, None)[0], self.transition)
        return prefixes.path(len(emissions), exit_to), prefixes.score(len(emissions), exit_to)

    def split_scores(
        self, left: np.ndarray, enter_from: int | None, right: np.ndarray, exit_to: int | None, fixed: int
    ) -> tuple[list[float], Prefixes, list[float]]:
        """Both sides of the split points between two sequences that overlap, in one pass each way.

        ``left``: ``free_then_fixed(left, fixed, enter_from, fixed_after=True)``;
        ``right``: ``fixed_then_free(right, fixed, exit_to, fixed_before=True)``.
        Returns the left scores, the left forward pass and the right scores.
        """
        deltas, phis = self._sweeps(left, enter_from, right, exit_to)
        return (
            _free_then_fixed_scores(left, deltas, self.transition, fixed, True),
            Prefixes(deltas, self.transition),
            _free_then_fixed_scores(right[::-1], phis[::-1], self.transition.T, fixed, True)[::-1],
        )

    def free_then_fixed(
        self, emissions: np.ndarray, fixed: int, enter_from: int | None = None, fixed_after: bool = False
    ) -> tuple[np.ndarray, "Prefixes"]:
        """out[s-1], s = 1..n: best score when items [0, s) are free and items [s, n) get label ``fixed``.

        ``fixed_after``: the sequence goes on past the slice with ``fixed``
        labels. Also returns the forward pass, from which the best path of any
        free prefix can be read.
        """
        deltas = self._sweeps(emissions, enter_from, None, None)[0]
        scores = _free_then_fixed_scores(emissions, deltas, self.transition, fixed, fixed_after)
        return np.array(scores), Prefixes(deltas, self.transition)

    def fixed_then_free(
        self, emissions: np.ndarray, fixed: int, exit_to: int | None = None, fixed_before: bool = False
    ) -> np.ndarray:
        """out[s], s = 0..n-1: best score when items [0, s) get label ``fixed`` and items [s, n) are free.

        ``fixed_before``: the slice is preceded by items labelled ``fixed``.
        """
        phis = self._sweeps(None, None, emissions, exit_to)[1]
        scores = _free_then_fixed_scores(emissions[::-1], phis[::-1], self.transition.T, fixed, fixed_before)
        return np.array(scores[::-1])
