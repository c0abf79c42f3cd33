"""World model: loading, validation messages, lookups and the initial state."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from decomplex_bt.contract.errors import WorldError
from decomplex_bt.contract.world import generate_world, load_world, resolve_world_path, world_from_dict, world_from_yaml

BROKEN = Path(__file__).resolve().parents[1] / "data" / "worlds"


def test_bare_name_resolves_to_the_repository_world() -> None:
    path = resolve_world_path("apartment")
    assert path.name == "apartment.yaml" and path.is_file()

def test_unknown_world_names_where_it_looked() -> None:
    with pytest.raises(WorldError, match="nowhere_world.*not found"):
        resolve_world_path("nowhere_world")

def test_on_key_is_read_as_a_string() -> None:
    world = load_world(BROKEN / "on_key_string.yaml")
    assert world.objects["mug"].on == "table"
    assert world.name == "yes"  # YAML 1.1 would have made this True
    assert world.initial_state()["objects"]["mug"] == {"on": "table"}

@pytest.mark.parametrize(
    ("file", "entry", "what"),
    [
        ("on_not_surface.yaml", r"objects\[0\] \(milk\)", "'on: fridge' is not a surface"),
        ("unknown_key.yaml", r"places\[1\] \(table\)", "unknown key.*colour"),
        ("missing_name.yaml", r"objects\[0\]", "missing 'name'"),
        ("duplicate_name.yaml", r"objects\[0\] \(table\)", "duplicate name 'table'"),
        ("on_and_in.yaml", r"objects\[0\] \(mug\)", "not both"),
        ("in_not_container.yaml", r"objects\[0\] \(mug\)", "neither a room nor a container"),
        ("bad_yaml.yaml", "", "not valid YAML"),
    ],
)
def test_broken_world_names_file_entry_and_problem(file: str, entry: str, what: str) -> None:
    with pytest.raises(WorldError) as info:
        load_world(BROKEN / file)
    message = str(info.value)
    assert file in message

    assert re.search(entry, message), message
    assert re.search(what, message), message

def test_lookups(apartment) -> None:
    assert sorted(apartment.entities_matching("mug")) == ["mug", "red_mug"]
    assert apartment.entities_matching("cups") == ["mug"]
    assert apartment.entities_matching("living room") == ["living_room"]
    assert apartment.entities_matching("Lounge") == ["living_room"]
    assert apartment.entities_matching("spectacles") == ["glasses"]
    assert apartment.entities_matching("glasses") == ["glasses"]
    assert sorted(apartment.entities_matching("drawer")) == ["bedroom_drawer", "kitchen_drawer"]
    assert apartment.entities_matching("grandma") == ["grandma"]
    assert apartment.entities_matching("spaceship") == []
    assert apartment.room_of("pen") == "bedroom"
    assert apartment.room_of("grandma") == "living_room"
    assert apartment.room_of("kitchen") == "kitchen"
    assert apartment.location_of("milk") == "fridge"
    assert apartment.location_of("tv") == "living_room"

def test_initial_state_is_contract_final_state_form(apartment) -> None:
    state = apartment.initial_state()
    assert state["robot"] == {"at": "living_room", "holding": None}
    assert state["objects"]["milk"] == {"in": "fridge"}
    assert state["objects"]["tv"] == {"in": "living_room", "powered": False}
    assert state["objects"]["kettle"] == {"on": "counter", "powered": False}
    assert state["places"]["fridge"] == {"open": False}
    assert "kitchen_table" not in state["places"]

def test_moved_apartment_moves_what_matters() -> None:
    moved = load_world("apartment_moved")
    assert moved.location_of("mug") == "cupboard"
    assert moved.location_of("remote") != "coffee_table"
    assert moved.room_of("phone") == "bedroom"

def test_office_world_loads() -> None:
    office = load_world("office")
    assert office.objects["printer"].switchable
    assert office.places["office_fridge"].openable
    assert "user" in office.people

def test_round_trip_through_to_dict(apartment) -> None:
    again = world_from_dict(apartment.to_dict())
    assert again.initial_state() == apartment.initial_state()
    assert again.entities_matching("remote control") == ["remote"]

def test_generated_world_is_large_and_deterministic(apartment) -> None:
    big = generate_world(20, 200, seed=3, base=apartment)
    assert len(big.objects) == len(apartment.objects) + 200
    assert len(big.rooms()) == 25
    assert generate_world(20, 200, seed=3, base=apartment).initial_state() == big.initial_state()
    # generated things do not make the apartment's words ambiguous
    assert sorted(big.entities_matching("mug")) == ["mug", "red_mug"]


CONTRACT_EXAMPLE = """
name: apartment
robot: {at: living_room}
people:
  - {name: user, at: living_room}
places:
  - {name: kitchen, type: room}
  - {name: living_room, type: room}
  - {name: bedroom, type: room}
  - {name: counter, type: counter, in: kitchen, surface: true}
  - {name: table, type: table, in: kitchen, surface: true}
  - {name: drawer, type: drawer, in: bedroom, container: true, openable: true, open: false}
objects:
  - {name: pen, type: pen, on: table}
  - {name: mug, type: mug, in: drawer}
  - {name: coffee, type: coffee, on: counter, states: [hot]}
  - {name: tv, type: tv, in: living_room, switchable: true, powered: false}
synonyms:
  mug: [cup]
"""


def test_contract_example_with_top_level_synonyms() -> None:
    world = world_from_yaml(CONTRACT_EXAMPLE)
    assert world.entities_matching("cup") == ["mug"]
    assert world.objects["mug"].inside == "drawer" and world.objects["mug"].room == "bedroom"
    assert world.objects["coffee"].states == ("hot",)
    assert world.places["drawer"].open is False


def test_synonyms_of_an_unknown_entity_are_an_error() -> None:
    with pytest.raises(WorldError, match=r"synonyms \(spoon\): 'spoon' is not a place, object or person"):
        world_from_yaml(CONTRACT_EXAMPLE + "  spoon: [teaspoon]\n", source="example.yaml")


def _laughs(levels: int) -> str:
    """A world whose synonyms are a "billion laughs": each level an alias list of ten of the one below."""
    lines = ["name: laughs", "robot: {at: hall}", "places:", "  - {name: hall, type: room}",
             "objects:", "  - {name: ball, type: ball, in: hall}", "anchors:", '  - &l0 "ha"']
    for level in range(1, levels + 1):
        lines.append(f"  - &l{level} [" + ", ".join([f"*l{level - 1}"] * 10) + "]")
    lines += ["synonyms:", f"  ball: *l{levels}"]
    return "\n".join(lines) + "\n"


@pytest.mark.parametrize("levels", [1, 10])
def test_yaml_aliases_are_refused_before_anything_is_expanded(levels: int) -> None:
    with pytest.raises(WorldError, match=r"line 8: YAML anchor &l0 is not allowed in a world file") as caught:
        world_from_yaml(_laughs(levels), "laughs.yaml")
    assert len(str(caught.value)) < 200


def test_a_long_wrong_value_is_shown_cut_short() -> None:
    text = "name: w\nrobot: {at: hall}\nplaces:\n  - {name: hall, type: room, open: '" + "x" * 5000 + "'}\n"
    with pytest.raises(WorldError) as caught:
        world_from_yaml(text, "long.yaml")
    message = str(caught.value)
    assert "'open'" in message or "open" in message
    assert len(message) < 300 and "xxx..." in message
