"""The robot's simulated world: a headless PyBullet scene that serves the robot's skills over Zenoh.

The world *file* (what is where, what can be opened or switched) is part of
the contract layer, :mod:`decomplex_bt.contract.world`: planning, the
behaviour-tree compiler and this simulation all read it.
"""
