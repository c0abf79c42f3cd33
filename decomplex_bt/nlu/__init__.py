"""The DeComplex language pipeline: one instruction text to tasks, arguments and dependencies.

All stages share one spaCy parse (:mod:`~decomplex_bt.nlu.language`, the one
loader every part that parses text uses) and the per-document features read
off it (:mod:`~decomplex_bt.nlu.features`, :mod:`~decomplex_bt.nlu.lexicon`);
each stage builds its own CRF items from them:

1. :mod:`~decomplex_bt.nlu.task_tagger` (items: :mod:`~decomplex_bt.nlu.task_features`):
   a CRF labels each token with a task type or O;
2. :mod:`~decomplex_bt.nlu.argument_tagger` (items: :mod:`~decomplex_bt.nlu.argument_features`):
   a CRF labels BIO roles per task, with the task-association feature and the
   max-joint-probability choice of association;
3. :mod:`~decomplex_bt.nlu.coreference`: pronouns take their antecedent's text;
4. :mod:`~decomplex_bt.nlu.dependency_tagger` (items: :mod:`~decomplex_bt.nlu.dependency_features`):
   a CRF over the tasks labels conditional / dependent_positive /
   dependent_negative / sequential;
5. :func:`decomplex_bt.graph.build_graph` orders them into the control flow graph.

:mod:`~decomplex_bt.nlu.tagging` hands the tasks to stages 2 and 4 and their
output back onto the tasks. :class:`~decomplex_bt.nlu.interpreter.Interpreter`
runs them all with the models of :mod:`~decomplex_bt.nlu.model_files`; it
imports neither the trainer nor the corpus. Offline,
:mod:`~decomplex_bt.nlu.training` trains the CRFs (CRFsuite files, scored with
:mod:`~decomplex_bt.nlu.crf`) and :mod:`~decomplex_bt.nlu.evaluation` prints the
seed paper's tables, both from annotated instructions
(:mod:`~decomplex_bt.nlu.annotation`) such as the corpus' examples.
"""
