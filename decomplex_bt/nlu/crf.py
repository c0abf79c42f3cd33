"""A trained linear-chain CRF (a CRFsuite model file) and fast inference on it.

Training and the model files are CRFsuite's (python-crfsuite). For inference
the weights are read out of the model once and scored with numpy: the
argument stage evaluates many association hypotheses per task (slices of one
token sequence), and one pass over a sequence yields the best path and the
partition function of *every* prefix (or suffix) at once, which CRFsuite's
Tagger cannot do without re-tagging each slice. The scores are exactly
CRFsuite's: the sum of state-feature weights of an item's attributes plus the
transition weight from the previous label (CRFsuite's CRF1d has no start/end
transitions).
"""

from __future__ import annotations

from collections.abc import Sequence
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


class CRFModel:
    """A CRFsuite model's labels and weights, with Viterbi, marginals and slice scores."""

    def __init__(self, labels: Sequence[str], attributes: dict[str, int], state: np.ndarray, transition: np.ndarray):
        self.labels: tuple[str, ...] = tuple(labels)
        self.label_index = {label: i for i, label in enumerate(self.labels)}
        self.attributes = attributes
        # One extra all-zero row: every item points at it, so an item whose
        # attributes are all unknown still has a (zero) score row.
        self.state = np.vstack([state, np.zeros((1, len(self.labels)))])
        self.transition = transition
        self._exp_transition = np.exp(transition)
        self._pad = len(attributes)

    @classmethod
    def load(cls, path: str | Path) -> "CRFModel":
        """Read a CRFsuite model file (ModelError if it is missing or not a model)."""
        path = Path(path)
        if not path.is_file():
            raise ModelError(f"model file {path} not found; run `decomplex-bt train` or pass --models DIR")
        tagger = pycrfsuite.Tagger()
        try:
            tagger.open(str(path))
            info = tagger.info()
        except (OSError, ValueError, RuntimeError) as exc:
            raise ModelError(f"{path} is not a CRFsuite model ({exc}); retrain with `decomplex-bt train`") from exc
        finally:
            tagger.close()
        labels = sorted(info.labels, key=info.labels.get)
        label_index = {label: i for i, label in enumerate(labels)}
        attrs: dict[str, int] = {}
        rows: list[tuple[int, int, float]] = []
        for (attr, label), weight in info.state_features.items():
            a = attrs.setdefault(attr, len(attrs))
            rows.append((a, label_index[label], weight))
        state = np.zeros((len(attrs), len(labels)))
        for a, y, w in rows:
            state[a, y] = w
        transition = np.zeros((len(labels), len(labels)))
        for (src, dst), weight in info.transitions.items():
            transition[label_index[src], label_index[dst]] = weight
        return cls(labels, attrs, state, transition)

    # -- scoring ------------------------------------------------------------
    def emissions(self, xseq: ItemSeq) -> np.ndarray:
        """State scores, one row per item and one column per label."""
        get = self.attributes.get
        pad = self._pad
        flat: list[int] = []
        starts: list[int] = []
        for item in xseq:
            starts.append(len(flat))
            flat.append(pad)
            # unknown attributes map to the all-zero row
            flat.extend(map(get, item, repeat(pad, len(item))))
        if not starts:
            return np.zeros((0, len(self.labels)))
        return np.add.reduceat(self.state[flat], starts, axis=0)

    def viterbi(
        self, emissions: np.ndarray, enter_from: int | None = None, exit_to: int | None = None
    ) -> tuple[list[int], float]:
        """The best label path (label indices) and its score.

        ``enter_from`` / ``exit_to``: the label fixed just before the first /
        just after the last item (the sequence is a slice of a longer one).
        """
        n = len(emissions)
        if n == 0:
            return [], 0.0
        delta = emissions[0] if enter_from is None else emissions[0] + self.transition[enter_from]
        back = np.zeros((n, len(self.labels)), dtype=np.int64)
        for t in range(1, n):
            m = delta[:, None] + self.transition
            back[t] = m.argmax(axis=0)
            delta = m.max(axis=0) + emissions[t]
        if exit_to is not None:
            delta = delta + self.transition[:, exit_to]
        path = [int(delta.argmax())]
        for t in range(n - 1, 0, -1):
            path.append(int(back[t, path[-1]]))
        path.reverse()
        return path, float(delta.max())

    def free_then_fixed(
        self, emissions: np.ndarray, fixed: int, enter_from: int | None = None, fixed_after: bool = False
    ) -> np.ndarray:
        """out[s-1], s = 1..n: best score when items [0, s) are free and items [s, n) get label ``fixed``.

        ``fixed_after``: the sequence goes on past the slice with ``fixed`` labels.
        """
        n = len(emissions)
        deltas = np.empty_like(emissions)
        delta = emissions[0] if enter_from is None else emissions[0] + self.transition[enter_from]
        deltas[0] = delta
        for t in range(1, n):
            delta = (delta[:, None] + self.transition).max(axis=0) + emissions[t]
            deltas[t] = delta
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
        return out

    def fixed_then_free(
        self, emissions: np.ndarray, fixed: int, exit_to: int | None = None, fixed_before: bool = False
    ) -> np.ndarray:
        """out[s], s = 0..n-1: best score when items [0, s) get label ``fixed`` and items [s, n) are free.

        ``fixed_before``: the slice is preceded by items labelled ``fixed``.
        """
        n = len(emissions)
        phis = np.empty_like(emissions)
        phi = emissions[-1] if exit_to is None else emissions[-1] + self.transition[:, exit_to]
        phis[-1] = phi
        for t in range(n - 2, -1, -1):
            phi = (self.transition + phi[None, :]).max(axis=1) + emissions[t]
            phis[t] = phi
        stay = self.transition[fixed, fixed]
        head = np.cumsum(emissions[:, fixed]) + stay * np.arange(n)  # score of [0, s) all fixed, index s-1
        leave = self.transition[fixed]
        out = np.empty(n)
        out[1:] = head[: n - 1] + (leave[None, :] + phis[1:]).max(axis=1)
        if fixed_before:
            out[1:] += stay
            out[0] = (leave + phis[0]).max()
        else:
            out[0] = phis[0].max()
        return out

    # Forward/backward run in the probability domain, rescaled at every item
    # (rows of the emissions are shifted by their maximum first), which is
    # several times faster than log-sum-exp on these tiny matrices.
    def _scaled(self, emissions: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        shift = emissions.max(axis=1)
        return np.exp(emissions - shift[:, None]), shift

    def _forward(self, emissions: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Normalised forward vectors, the scales, and log Z of every prefix."""
        expe, shift = self._scaled(emissions)
        n = len(emissions)
        alpha = np.empty_like(expe)
        scale = np.empty(n)
        a = expe[0]
        for t in range(n):
            if t:
                a = (a @ self._exp_transition) * expe[t]
            c = a.sum()
            alpha[t] = a = a / c
            scale[t] = c
        return alpha, scale, np.cumsum(np.log(scale) + shift)

    def marginals(self, emissions: np.ndarray) -> np.ndarray:
        """P(label y at item t | the whole sequence), one row per item."""
        n = len(emissions)
        if n == 0:
            return np.zeros((0, len(self.labels)))
        alpha, scale, _ = self._forward(emissions)
        expe, _ = self._scaled(emissions)
        beta = np.ones_like(alpha)
        for t in range(n - 2, -1, -1):
            beta[t] = (self._exp_transition @ (expe[t + 1] * beta[t + 1])) / scale[t + 1]
        return alpha * beta

    def tag(self, emissions: np.ndarray) -> tuple[list[str], np.ndarray]:
        """The best labels and, for each item, the marginal probability of its chosen label."""
        path, _ = self.viterbi(emissions)
        marg = self.marginals(emissions)
        return [self.labels[y] for y in path], marg[np.arange(len(path)), path] if path else np.zeros(0)

    def sequence_logprob(self, emissions: np.ndarray, labels: Sequence[str]) -> float:
        """log P(labels | items): what CRFsuite's ``Tagger.probability`` returns, in log."""
        ys = [self.label_index[y] for y in labels]
        score = float(sum(emissions[t, y] for t, y in enumerate(ys)))
        score += float(sum(self.transition[a, b] for a, b in zip(ys, ys[1:])))
        return score - float(self._forward(emissions)[2][-1])
