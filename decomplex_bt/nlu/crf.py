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
    back: np.ndarray
    transition: np.ndarray

    def _last(self, end: int, exit_to: int | None) -> np.ndarray:
        final = self.deltas[end - 1]
        return final if exit_to is None else final + self.transition[:, exit_to]

    def score(self, end: int, exit_to: int | None = None) -> float:
        """Best score of items [0, end), followed by label ``exit_to`` if given."""
        return float(self._last(end, exit_to).max())

    def path(self, end: int, exit_to: int | None = None) -> list[int]:
        """Best label path of items [0, end), followed by label ``exit_to`` if given."""
        path = [int(self._last(end, exit_to).argmax())]
        for t in range(end - 1, 0, -1):
            path.append(int(self.back[t, path[-1]]))
        path.reverse()
        return path


class CRFModel:
    """A CRFsuite model: whole-sequence tagging by CRFsuite, constrained scoring with numpy.

    :meth:`tag` runs CRFsuite's own Viterbi and marginals (fastest for one
    labelling of a whole sequence). The numpy side (:meth:`emissions`,
    :meth:`viterbi`, :meth:`free_then_fixed`, :meth:`fixed_then_free`) reads the
    weights out of the model on first use.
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
            flat.extend(map(get, item, repeat(pad, len(item))))
        if not starts:
            return np.zeros((0, len(w.labels)))
        return np.add.reduceat(w.state[flat], starts, axis=0)

    def _forward_max(self, emissions: np.ndarray, enter_from: int | None) -> tuple[np.ndarray, np.ndarray]:
        """Viterbi forward pass: best score of each prefix ending in each label, and back pointers."""
        n, k = emissions.shape
        transition = self.transition
        deltas = np.empty_like(emissions)
        back = np.zeros((n, k), dtype=np.int64)
        deltas[0] = emissions[0] if enter_from is None else emissions[0] + transition[enter_from]
        # in place, with the ufuncs themselves: the arrays are small, numpy's call overhead dominates
        m = np.empty((k, k))
        add, best = np.add, np.maximum.reduce
        for t in range(1, n):
            add(deltas[t - 1][:, None], transition, out=m)  # [from, to]
            m.argmax(axis=0, out=back[t])
            best(m, axis=0, out=deltas[t])
            deltas[t] += emissions[t]
        return deltas, back

    def viterbi(
        self, emissions: np.ndarray, enter_from: int | None = None, exit_to: int | None = None
    ) -> tuple[list[int], float]:
        """The best label path (label indices) and its score.

        ``enter_from`` / ``exit_to``: the label fixed just before the first /
        just after the last item (the sequence is a slice of a longer one).
        """
        if len(emissions) == 0:
            return [], 0.0
        prefixes = Prefixes(*self._forward_max(emissions, enter_from), self.transition)
        return prefixes.path(len(emissions), exit_to), prefixes.score(len(emissions), exit_to)

    def free_then_fixed(
        self, emissions: np.ndarray, fixed: int, enter_from: int | None = None, fixed_after: bool = False
    ) -> tuple[np.ndarray, "Prefixes"]:
        """out[s-1], s = 1..n: best score when items [0, s) are free and items [s, n) get label ``fixed``.

        ``fixed_after``: the sequence goes on past the slice with ``fixed``
        labels. Also returns the forward pass, from which the best path of any
        free prefix can be read.
        """
        n = len(emissions)
        deltas, back = self._forward_max(emissions, enter_from)
        stay = self.transition[fixed, fixed]
        # score of labelling items [s, n) with ``fixed`` (entered from it at s-1 excluded)
        tail = np.append(np.cumsum(emissions[::-1, fixed])[::-1] + stay * np.arange(n - 1, -1, -1), 0.0)
        into = self.transition[:, fixed]
        out = np.empty(n)
        out[: n - 1] = (deltas[:-1] + into[None, :]).max(axis=1) + tail[1:n]
        if fixed_after:
            out[: n - 1] += stay
            out[n - 1] = (deltas[-1] + into).max()
        else:
            out[n - 1] = deltas[-1].max()
        return out, Prefixes(deltas, back, self.transition)

    def fixed_then_free(
        self, emissions: np.ndarray, fixed: int, exit_to: int | None = None, fixed_before: bool = False
    ) -> np.ndarray:
        """out[s], s = 0..n-1: best score when items [0, s) get label ``fixed`` and items [s, n) are free.

        ``fixed_before``: the slice is preceded by items labelled ``fixed``.
        """
        n, k = emissions.shape
        transition = self.transition
        phis = np.empty_like(emissions)
        phis[-1] = emissions[-1] if exit_to is None else emissions[-1] + transition[:, exit_to]
        m = np.empty((k, k))
        add, best = np.add, np.maximum.reduce
        for t in range(n - 2, -1, -1):
            add(transition, phis[t + 1][None, :], out=m)  # [label at t, label at t + 1]
            best(m, axis=1, out=phis[t])
            phis[t] += emissions[t]
        stay = transition[fixed, fixed]
        head = np.cumsum(emissions[:, fixed]) + stay * np.arange(n)  # score of [0, s) all fixed, index s-1
        leave = transition[fixed]
        out = np.empty(n)
        out[1:] = head[: n - 1] + (leave[None, :] + phis[1:]).max(axis=1)
        if fixed_before:
            out[1:] += stay
            out[0] = (leave + phis[0]).max()
        else:
            out[0] = phis[0].max()
        return out
