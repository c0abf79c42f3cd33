"""Stage 4, dependency resolution: a CRF over the sequence of tasks of one instruction.

Each task (one item per task, in textual order) is labelled conditional,
dependent_positive, dependent_negative or sequential from the features of its
lexical unit (:func:`decomplex_bt.nlu.dependency_features.dependency_items`). The
``full`` model sees the task types; the ``tf`` model is the paper's "-TF"
variant without them.
"""

from __future__ import annotations

from collections.abc import Sequence

from decomplex_bt.nlu.crf import VariantTagger
from decomplex_bt.nlu.dependency_features import dependency_items
from decomplex_bt.nlu.features import DocFeatures
from decomplex_bt.nlu.model_files import dependency_model_file
from decomplex_bt.nlu.tagging import TaggingInput
from decomplex_bt.nlu.variants import check_variant


class DependencyTagger(VariantTagger):
    """The trained dependency CRF of one variant (:attr:`variant`: ``full`` or ``tf``)."""

    check = staticmethod(check_variant)
    model_file = staticmethod(dependency_model_file)

    def label(self, df: DocFeatures, lus: Sequence[int], types: Sequence[str]) -> list[tuple[str, float]]:
        """(dependency label, its marginal probability) for each task."""
        return self.label_batch([TaggingInput(df, lus, types)])[0]

    def label_batch(self, instructions: Sequence[TaggingInput]) -> list[list[tuple[str, float]]]:
        """:meth:`label` of each (features, lexical units, types), the CRF run over all at once."""
        with_type = self.variant == "full"
        tagged = self.model.tag_batch(
            [dependency_items(df, lus, types, with_type=with_type) if lus else [] for df, lus, types in instructions]
        )
        return [list(zip(labels, confidence)) for labels, confidence in tagged]
