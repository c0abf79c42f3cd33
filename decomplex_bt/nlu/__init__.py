"""The DeComplex language pipeline: one instruction text to tasks, arguments and dependencies.

All stages share one spaCy parse (:mod:`~decomplex_bt.nlu.language`) and its
features (:mod:`~decomplex_bt.nlu.features`, :mod:`~decomplex_bt.nlu.lexicon`):

1. :mod:`~decomplex_bt.nlu.task_tagger`: a CRF labels each token with a task type or O;
2. :mod:`~decomplex_bt.nlu.argument_tagger`: a CRF labels BIO roles per task, with the
   task-association feature and the max-joint-probability choice of association;
3. :mod:`~decomplex_bt.nlu.coreference`: pronouns take their antecedent's text;
4. :mod:`~decomplex_bt.nlu.dependency_tagger`: a CRF over the tasks labels
   conditional / dependent_positive / dependent_negative / sequential;
5. :func:`decomplex_bt.graph.build_graph` orders them into the control flow graph.

:class:`~decomplex_bt.nlu.interpreter.Interpreter` runs them all;
:mod:`~decomplex_bt.nlu.training` trains the CRFs (CRFsuite files, scored with
:mod:`~decomplex_bt.nlu.crf`) and :mod:`~decomplex_bt.nlu.evaluation` prints the
seed paper's tables.
"""
