"""The skill server SDK: serve a robot's skills over Zenoh from your own robot (docs/skill-server.md).

::

    from decomplex_bt.skillserver import SkillFailed, SkillServer

    with open_session(SessionOptions(connect=["tcp/127.0.0.1:7447"])) as session:
        server = SkillServer(session, robot="robot", state=my_world_state)

        @server.skill("navigate")
        def navigate(run, place):
            ...  # drive; look at run.cancelled on the way; raise SkillFailed("...") when it cannot

        with server:
            ...  # serve until stopped

The PyBullet world (:class:`decomplex_bt.skillserver.world.WorldServer`) is
built on this same API; ``examples/stub_robot.py`` is a robot of plain Python
dictionaries.
"""

from decomplex_bt.skillserver.server import (
    CANCELLED_MESSAGE,
    SHUTDOWN_MESSAGE,
    SkillFailed,
    SkillHandler,
    SkillRun,
    SkillServer,
    StateProvider,
)

__all__ = ["CANCELLED_MESSAGE", "SHUTDOWN_MESSAGE", "SkillFailed", "SkillHandler", "SkillRun", "SkillServer",
           "StateProvider"]
