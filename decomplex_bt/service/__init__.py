"""The robot's side over Zenoh: the instruction service and its client.

:class:`~decomplex_bt.service.executor_service.ExecutorService` takes
instructions on ``decomplex/<robot>/instruction``, runs them one after another
through the :class:`~decomplex_bt.app.pipeline.Pipeline` it is given (``serve``
builds it) and reports each on ``decomplex/<robot>/status/<id>``;
:mod:`~decomplex_bt.service.client` is what ``decomplex-bt send`` uses. The
messages are described in docs/zenoh.md.
"""
