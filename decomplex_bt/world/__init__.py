"""The robot's world: the symbolic model read from YAML (:mod:`.model`) and its simulation."""

from decomplex_bt.world.model import (
    Person,
    Place,
    WorldModel,
    WorldObject,
    generate_world,
    load_world,
    resolve_world_path,
    world_from_dict,
    world_from_yaml,
)

__all__ = [
    "Person",
    "Place",
    "WorldModel",
    "WorldObject",
    "generate_world",
    "load_world",
    "resolve_world_path",
    "world_from_dict",
    "world_from_yaml",
]
