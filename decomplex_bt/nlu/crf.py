"""A trained linear-chain CRF (a CRFsuite model file) and the inference the stages need.

Training and the model files are CRFsuite's (python-crfsuite). One labelling
of a whole sequence with the marginal of each label (task and dependency
stages) is CRFsuite's own Viterbi and forward-backward for a single sequence,
and the same computed with numpy for a batch of them (CRFsuite's conversion
of the attribute strings costs more than the numpy passes over a whole batch).
The argument stage needs more: for every split point between two
tasks, the best labelling with the tokens on one side fixed to ``O``. For that
the weights are read out of the model file once and scored with numpy; one
pass over a slice yields the constrained best score of *every* split at once.
The scores are CRFsuite's, but for the order of the sums (a difference in the
last bits): the sum of state-feature weights of an item's attributes plus the
transition weight from the previous label (CRFsuite's CRF1d has no start/end
transitions).
"""

from __future__ import annotations

import struct
import threading
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cached_property
from itertools import accumulate, chain, repeat
from pathlib import Path
from typing import Any, Self

import numpy as np
import pycrfsuite

from decomplex_bt.contract.errors import ModelError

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
    state: np.ndarray  # [label, attribute], plus an all-zero column for unknown attributes
    transition: np.ndarray  # [from label, to label]


_FEATURE = np.dtype([("type", "<u4"), ("source", "<u4"), ("target", "<u4"), ("weight", "<f8")])
"""A feature record of a CRFsuite model file (20 bytes, packed): type 0 is attribute -> label, 1 label -> label."""


def _quarks(data: bytes, at: int) -> list[str]:
    """The strings of the CQDB chunk at offset ``at`` of a model file, by id (read through its backward links)."""
    count, links_at = struct.unpack_from("<II", data, at + 16)
    strings = []
    for link in struct.unpack_from(f"<{count}I", data, at + links_at):
        # a record: id, size of the key (its NUL included), the key
        (size,) = struct.unpack_from("<I", data, at + link + 4)
        strings.append(data[at + link + 8 : at + link + 7 + size].decode("utf-8"))
    return strings


def _read_weights(data: bytes, path: Path) -> _Weights:
    """The labels, attributes and exact weights in the bytes of the CRFsuite CRF1d model file ``path``.

    The layout is CRFsuite's ``crf1d_model.c`` and ``cqdb.c`` (little-endian).
    """
    if data[:4] != b"lCRF" or data[8:12] != b"FOMC":
        raise ModelError(f"{path} is not a CRFsuite CRF1d model; retrain with `decomplex-bt train`")
    # the header after magic, size, type and version
    _, n_labels, _, features_at, labels_at, attributes_at = struct.unpack_from("<6I", data, 16)
    labels = tuple(_quarks(data, labels_at))
    (n_features,) = struct.unpack_from("<I", data, features_at + 8)
    features = np.frombuffer(data, dtype=_FEATURE, count=n_features, offset=features_at + 12)
    state_features = features[features["type"] == 0]
    # only the attributes with a weight get a row; any other one scores zero, as an unknown one
    used = np.unique(state_features["source"])
    names = _quarks(data, attributes_at)
    row = np.zeros(len(names), dtype=np.intp)
    row[used] = np.arange(len(used))
    state = np.zeros((n_labels, len(used) + 1))  # the last column, all zero, for unknown attributes
    state[state_features["target"], row[state_features["source"]]] = state_features["weight"]
    transition = np.zeros((n_labels, n_labels))
    moves = features[features["type"] == 1]
    transition[moves["source"], moves["target"]] = moves["weight"]
    return _Weights(
        labels, {label: i for i, label in enumerate(labels)}, {names[a]: i for i, a in enumerate(used.tolist())},
        state, transition,
    )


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
        # best label of item t-1 before label y at item t (the first on ties); the labels
        # before on the last axis, laid out contiguous (an argmax along it is twice as fast)
        paths = np.add(self.deltas[: end - 1, None, :], self.transition.T, order="C")  # [item, after, before]
        back = paths.argmax(axis=2).tolist()
        path = [int(self._last(end, exit_to).argmax())]
        for t in range(end - 2, -1, -1):
            path.append(back[t][path[-1]])
        path.reverse()
        return path


def _best_labels(deltas: np.ndarray, transition: np.ndarray, spans: Sequence[tuple[int, int]]) -> np.ndarray:
    """The best label of every row of ``deltas``: Viterbi forward passes end to end, pass k over rows ``spans[k]``.

    All paths are walked back together, item by item from their ends: the
    back pointer of only the label on the path, for every pass at once (a
    small numpy step per item of the longest pass, where :meth:`Prefixes.path`
    reads the back pointers of every label of every item). The first label
    on ties, as CRFsuite's Viterbi.
    """
    into = np.ascontiguousarray(transition.T)  # [label after, label before]
    # longest first, so that the passes still walking back are the first ``a``
    spans = sorted(spans, key=lambda span: span[0] - span[1])
    lengths = [hi - lo for lo, hi in spans]
    at = np.array([hi - 1 for _, hi in spans], dtype=np.intp)
    best = np.empty(len(deltas), dtype=np.intp)
    label = deltas[at].argmax(axis=1)
    best[at] = label
    a = len(spans)
    for step in range(1, lengths[0] if spans else 0):
        while lengths[a - 1] <= step:
            a -= 1
        at, label = at[:a] - 1, label[:a]
        label = (deltas[at] + into[label]).argmax(axis=1)
        best[at] = label
    return best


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
    """A CRFsuite model: whole-sequence tagging by CRFsuite or numpy, constrained scoring with numpy.

    :meth:`tag` runs CRFsuite's own Viterbi and marginals (fastest for one
    labelling of one sequence); :meth:`tag_numpy` gives the same for many
    sequences at once. The numpy side (:meth:`tag_numpy`, :meth:`emissions`,
    :meth:`viterbi`, :meth:`free_then_fixed`, :meth:`fixed_then_free` and both
    of those at once, :meth:`split_scores`) reads the weights out of the model
    file's bytes on first use.
    """

    def __init__(self, path: Path, tagger: pycrfsuite.Tagger, data: bytes):
        """``data``: the model file's bytes, which ``tagger`` was opened from.

        CRFsuite reads them in place, so they are kept; the numpy side reads
        its weights from the same bytes (the file may be retrained meanwhile).
        """
        self.path = path
        self._tagger = tagger
        self._data = data
        self._lock = threading.Lock()  # a CRFsuite tagger holds the current sequence

    @classmethod
    def load(cls, path: str | Path) -> CRFModel:
        """Open a CRFsuite model file (ModelError if it is missing or not a model)."""
        path = Path(path)
        if not path.is_file():
            raise ModelError(f"model file {path} not found; run `decomplex-bt train` or pass --models DIR")
        tagger = pycrfsuite.Tagger()
        try:
            data = path.read_bytes()
            tagger.open_inmemory(data)
        except (OSError, ValueError, RuntimeError) as exc:
            raise ModelError(f"{path} is not a CRFsuite model ({exc}); retrain with `decomplex-bt train`") from exc
        return cls(path, tagger, data)

    def tag(self, xseq: ItemSeq) -> tuple[list[str], list[float]]:
        """The best labels of a sequence and the marginal probability of each chosen label."""
        if not xseq:
            return [], []
        with self._lock:
            self._tagger.set(xseq)
            labels = self._tagger.tag()
            return labels, [self._tagger.marginal(y, t) for t, y in enumerate(labels)]

    NUMPY_FROM = 16
    """:meth:`tag_batch` tags this many sequences or more with numpy, fewer with CRFsuite one by one
    (numpy's per-call overhead outweighs CRFsuite's string conversion on small batches; measured)."""

    def tag_batch(self, xseqs: Sequence[ItemSeq]) -> list[tuple[list[str], list[float]]]:
        """:meth:`tag` of each sequence: by :meth:`tag_numpy` on a large enough batch, else by CRFsuite."""
        if len(xseqs) >= self.NUMPY_FROM:
            return self.tag_numpy(xseqs)
        return [self.tag(x) for x in xseqs]

    def tag_numpy(self, xseqs: Sequence[ItemSeq]) -> list[tuple[list[str], list[float]]]:
        """:meth:`tag` of each sequence, computed from the weights with numpy, all sequences together.

        The same labels as CRFsuite's Viterbi (the first label on ties, as
        CRFsuite's; the scores are CRFsuite's but for the order of the sums, so
        only a tie to the last bits could come out otherwise) and the same
        marginals to rounding (~1e-14; both rescale the forward-backward sums
        at every item). CRFsuite spends most of a call converting the attribute
        strings; here one dictionary pass scores them all, and one loop per
        kind of pass serves the whole batch.
        """
        sizes = [len(x) for x in xseqs]
        emissions = self.emissions([item for x in xseqs for item in x])
        if not len(emissions):
            return [([], []) for _ in xseqs]
        bounds = list(accumulate(sizes, initial=0))
        spans = [(lo, hi) for lo, hi in zip(bounds, bounds[1:]) if hi > lo]
        sequences: list[Edged] = [(emissions[lo:hi], None) for lo, hi in spans]
        # the Viterbi passes end to end, their rows those of ``emissions``
        best = _best_labels(np.concatenate(self._sweeps(sequences, [])[0]), self.transition, spans)
        forward, backward = self._sweeps(sequences, sequences, total=True)
        # P(label y at item t) is proportional to forward[t, y] * backward[t, y] / exp(emission[t, y]):
        # both passes count the item's own emission
        joint = np.concatenate(forward) * np.concatenate(backward) * np.exp(-emissions)
        marginals = (joint[np.arange(len(emissions)), best] / joint.sum(axis=1)).tolist()
        names = self.labels
        labels = [names[y] for y in best.tolist()]
        return [(labels[lo:hi], marginals[lo:hi]) for lo, hi in zip(bounds, bounds[1:])]

    @cached_property
    def _weights(self) -> _Weights:
        # read from the model's bytes, not from Tagger.info(): that parses CRFsuite's
        # text dump, whose weights are printed with six decimals
        return _read_weights(self._data, self.path)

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
        sizes = [len(item) for item in xseq]
        if not sizes:
            return np.zeros((0, len(w.labels)))
        pad = len(w.attributes)  # the all-zero column, also that of an unknown attribute
        total = sum(sizes)
        # one more all-zero column at the end: an empty last item still starts within the array
        found = chain(map(w.attributes.get, chain.from_iterable(xseq), repeat(pad)), (pad,))
        columns = np.fromiter(found, dtype=np.intp, count=total + 1)
        starts = np.fromiter(accumulate(sizes[:-1], initial=0), dtype=np.intp, count=len(sizes))
        # summed along the contiguous axis, a label's weights side by side (twice as fast as
        # down the columns of the transpose)
        scores = np.add.reduceat(w.state.take(columns, axis=1), starts, axis=1).T
        if 0 in sizes:
            # reduceat gives an empty item the weights of the next attribute
            scores[[i for i, size in enumerate(sizes) if not size]] = 0.0
        return scores

    @cached_property
    def _both_ways(self) -> np.ndarray:
        """The transitions of a forward and of a backward pass, [pass, label before, label after]."""
        return np.stack([self.transition, self.transition.T])

    @cached_property
    def _both_ways_exp(self) -> np.ndarray:
        """:attr:`_both_ways` exponentiated, for the sum-product passes."""
        return np.exp(self._both_ways)

    def _sweeps(
        self, forwards: Sequence[Edged], backwards: Sequence[Edged], total: bool = False
    ) -> tuple[list[np.ndarray], list[np.ndarray]]:
        """Max-product (or sum-product) passes over many sequences at once: forward over ``forwards``, backward over ``backwards``.

        ``forwards``: (emissions, the label entered from or None);
        ``backwards``: (emissions, the label followed by or None). Returns the
        ``deltas`` of each forward pass (row t: best score of items [0, t]
        ending in each label, entered from the given label) and the ``phis`` of
        each backward pass (row t: best score of items [t, n) starting in each
        label, followed by the given label). ``total``: sum-product instead
        (the forward-backward algorithm), in probabilities: row t holds, for
        each label, the sum of exp(score) over those paths, rescaled to sum to
        1 over the labels (as CRFsuite does, against overflow; only the ratios
        within a row count). All passes run side by side in one
        loop (a backward one as a forward pass over the reversed sequence with
        the transitions transposed; the same sums, so the same scores): the
        arrays are tiny and numpy's per-call overhead dominates. The passes are
        kept longest first, so that the steps past the end of most of them work on the longer ones only.
        """
        # in probabilities the scores multiply
        times = np.multiply if total else np.add
        weights = self._both_ways_exp if total else self._both_ways
        sequences = [e for e, _ in forwards] + [e[::-1] for e, _ in backwards]
        entered = [y for _, y in forwards] + [y for _, y in backwards]  # the label fixed at the start of each pass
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
        # pass q runs over sequences[order[q]] with the transitions of directions[q]
        directions = [0 if p < len(forwards) else 1 for p in order]
        rows = np.zeros((steps, len(order), k))  # the emissions of each step, zeros past a sequence's end
        scores = np.empty((steps, len(order), k))
        if steps:
            for q, p in enumerate(order):
                rows[: lengths[q], q] = sequences[p]
            if total:
                np.exp(rows, out=rows)
            scores[0] = rows[0]
            fixed = [(q, y) for q, p in enumerate(order) if (y := entered[p]) is not None]
            if fixed:
                # the first item of a pass entered from a fixed label: that label's transitions, all passes at once
                passes = [q for q, _ in fixed]
                edges = weights[[directions[q] for q in passes], [y for _, y in fixed]]
                scores[0, passes] = times(scores[0, passes], edges)
            if total:
                scores[0] /= scores[0].sum(axis=1, keepdims=True)
        if total:
            # in probabilities a step is a vector-matrix product: one matrix product of all passes
            # with both directions' transitions side by side, each pass keeping its own half
            side_by_side = np.concatenate(weights, axis=1)  # [label before, direction * k + label after]
            backward = np.array(directions, dtype=bool)[:, None]
            products = np.empty((len(order), 2 * k))
        else:
            # [label before, pass, label after]: the reduction over the labels before is then over
            # whole slabs, three times as fast as over the middle axis of [pass, before, after]
            transitions = np.ascontiguousarray(weights[directions].transpose(1, 0, 2))
            m = np.empty((k, len(order), k))
        start = 1
        for a, end in segments:
            # views of the segment's passes made once (numpy's indexing costs as much as the sums)
            scored, emitted = scores[:, :a], rows[:, :a]
            if total:
                product, own = products[:a], backward[:a]
                for t in range(start, end):
                    np.matmul(scored[t - 1], side_by_side, out=product)
                    np.copyto(scored[t], product[:, :k])
                    np.copyto(scored[t], product[:, k:], where=own)
                    scored[t] *= emitted[t]
                    scored[t] /= scored[t].sum(axis=1, keepdims=True)
            else:
                running, within = transitions[:, :a], m[:, :a]
                for t in range(start, end):
                    np.add(scored[t - 1].T[:, :, None], running, out=within)  # [label before, pass, label after]
                    np.maximum.reduce(within, axis=0, out=scored[t])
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
        deltas, phis = self.passes([(s[0], s[1]) for s in splits], [(s[2], s[3]) for s in splits])
        return [
            self.split_scores_of(left, d, right, phi, fixed)
            for (left, _, right, _, fixed), d, phi in zip(splits, deltas, phis)
        ]

    def passes(self, forwards: Sequence[Edged], backwards: Sequence[Edged]) -> tuple[list[np.ndarray], list[np.ndarray]]:
        """Viterbi (max-product) passes, all run together: forward over ``forwards``, backward over ``backwards``.

        ``forwards``: (emissions, the label entered from or None); returns each
        one's ``deltas`` (row t: best score of items [0, t] ending in each
        label). ``backwards``: (emissions, the label followed by or None);
        returns each one's ``phis`` (row t: best score of items [t, n)
        starting in each label). A pass comes out the same whatever else runs
        beside it (each one's sums are its own).
        """
        return self._sweeps(forwards, backwards)

    def split_scores_of(
        self, left: np.ndarray, deltas: np.ndarray, right: np.ndarray, phis: np.ndarray, fixed: int
    ) -> tuple[list[float], Prefixes, list[float]]:
        """:meth:`split_scores` from the forward pass ``deltas`` over ``left`` and the backward pass ``phis`` over ``right``."""
        t = self.transition
        return (
            _free_then_fixed_scores(left, deltas, t, fixed, True),
            Prefixes(deltas, t),
            _free_then_fixed_scores(right[::-1], phis[::-1], t.T, fixed, True)[::-1],
        )

    def free_then_fixed(
        self, emissions: np.ndarray, fixed: int, enter_from: int | None = None, fixed_after: bool = False
    ) -> tuple[np.ndarray, Prefixes]:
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


class VariantTagger:
    """A tagger over the trained CRF of one model variant (an argument association, a dependency model).

    A subclass names how a variant name is checked (InputError naming the
    choices) and which model file holds the variant.
    """

    @staticmethod
    def check(variant: str, /) -> str:
        """``variant`` itself, or InputError naming the choices."""
        raise NotImplementedError

    @staticmethod
    def model_file(variant: str, /) -> str:
        """The file name of ``variant``'s model."""
        raise NotImplementedError

    def __init__(self, model: CRFModel, variant: str):
        self.model = model
        self.variant = self.check(variant)

    @classmethod
    def load(cls, models_dir: Path, variant: str) -> Self:
        """The model of ``variant`` in ``models_dir`` (InputError for an unknown variant, ModelError for a bad file)."""
        return cls(CRFModel.load(models_dir / cls.model_file(cls.check(variant))), variant)
