"""The robot's simulated world: a headless PyBullet scene that simulates the robot's skills.

It knows nothing of Zenoh: :mod:`decomplex_bt.skillserver.world` serves it with
the skill server SDK.

The world *file* (what is where, what can be opened or switched) is part of
the contract layer, :mod:`decomplex_bt.contract.world`: planning, the
behaviour-tree compiler and this simulation all read it.
"""
