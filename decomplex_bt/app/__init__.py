"""The application: the one pipeline from text to a finished run, and the robot a stand-alone run uses.

:mod:`.pipeline` holds :class:`~.pipeline.Pipeline` (interpret → plan →
compile → execute), its :class:`~.pipeline.PipelineConfig` and the
:class:`~.pipeline.RunReport`; :mod:`.robot` the :class:`~.robot.EmbeddedRobot`
(the simulated world on loopback). The command line and the instruction
service both go through these.
"""
