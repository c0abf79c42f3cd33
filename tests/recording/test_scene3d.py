"""The 3D scene in every recording: Foxglove's SceneUpdate / FrameTransform, drawn from the world's state.

The README's headline instruction is run end to end (language, plan, tree,
the PyBullet world over Zenoh, an MCAP file), and its recording is read back
with the mcap reader: the glasses must be seen moving from the nightstand to
the user, and every 3D message must decode through the Foxglove SDK's own
schemas (the protobuf descriptors the SDK ships for each well-known type).
"""

from __future__ import annotations

import datetime as dt
import json
import math
import re
from pathlib import Path
from typing import Any

import foxglove.messages
import jsonschema
import pytest
from google.protobuf import descriptor_pb2, descriptor_pool, json_format, message_factory
from mcap.reader import make_reader

from decomplex_bt.app.pipeline import Pipeline, PipelineConfig
from decomplex_bt.app.robot import EmbeddedRobot
from decomplex_bt.contract.keys import RobotKeys
from decomplex_bt.contract.world_state import StateReader, WorldState
from decomplex_bt.recording.reader import read_recording
from decomplex_bt.recording.scene3d import COLOURS, SceneBuilder
from decomplex_bt.recording.schemas import schema_for
from decomplex_bt.world.layout import plan_floor

README = Path(__file__).resolve().parents[2] / "README.md"
KEYS = RobotKeys()


def headline_instruction() -> str:
    """The instruction README.md's quickstart runs."""
    found = re.search(r'decomplex-bt run --world worlds/apartment\.yaml "([^"]+)"', README.read_text(encoding="utf-8"))
    assert found, "README.md's quickstart runs no instruction in the apartment"
    return found.group(1)


@pytest.fixture(scope="module")
def headline(tmp_path_factory: pytest.TempPathFactory, interpreter, apartment) -> Path:
    """The recording of the README's headline instruction, run with the world paced so states are sampled often."""
    folder = tmp_path_factory.mktemp("recordings")
    pipeline = Pipeline(PipelineConfig(recordings_dir=folder), interpreter=interpreter)
    with EmbeddedRobot(apartment, server_options={"pace": 40.0}) as robot, \
            pipeline.recording(apartment.name, "headline", path="headline.mcap") as recording:
        report = pipeline.run(headline_instruction(), world=apartment, session=robot.session, sink=recording.sink,
                              recording=recording.name)
    assert report.status == "success", report.error
    return folder / "headline.mcap"


def positions(path: Path, entity_id: str) -> list[tuple[float, float, float]]:
    """Where ``entity_id`` is drawn in each ``scene/objects`` SceneUpdate of a recording, in order."""
    out = []
    for message in read_recording(path).on("scene/objects"):
        for entity in message.data["entities"]:
            if entity["id"] == entity_id:
                p = entity["cubes"][0]["pose"]["position"]
                out.append((p["x"], p["y"], p["z"]))
    return out


def test_the_headline_recording_shows_the_glasses_move_from_the_nightstand_to_the_user(headline, apartment) -> None:
    plan = plan_floor(apartment)
    nightstand = plan.footprints["bedside_table"]  # "nightstand" is its synonym in the apartment
    user = plan.people["user"]
    seen = positions(headline, "object/glasses")
    assert len(seen) >= 3, seen  # on the nightstand, carried, handed over
    first, last = seen[0], seen[-1]
    assert nightstand.covers(first[0], first[1]) and first[2] >= nightstand.height - 0.05
    assert math.dist(last[:2], user) < 1.0, (last, user)
    assert any(not nightstand.covers(x, y) and math.dist((x, y), user) > 1.0 for x, y, _ in seen)  # on the way
    recording = read_recording(headline)
    wheres = [next(m["value"] for m in e["metadata"] if m["key"] == "where")
              for msg in recording.on("scene/objects") for e in msg.data["entities"] if e["id"] == "object/glasses"]
    assert wheres[0] == "on bedside_table" and "held by the robot" in wheres and wheres[-1] == "held by user"
    # the lamp, switched off by the last task, is drawn off in the last world scene
    lamp = next(e for e in recording.on("scene/world")[-1].data["entities"] if e["id"] == "place/lamp")
    assert lamp["texts"][0]["text"] == "lamp (off)" and lamp["cubes"][0]["color"]["r"] == COLOURS["off"][0]


def test_the_3d_channels_carry_foxglove_schema_names_and_encodings(headline) -> None:
    with headline.open("rb") as fh:
        summary = make_reader(fh).get_summary()
    assert summary is not None
    channels = {c.topic: c for c in summary.channels.values()}
    expected = {KEYS.scene_world: "foxglove.SceneUpdate", KEYS.scene_objects: "foxglove.SceneUpdate",
                KEYS.tf: "foxglove.FrameTransform", KEYS.log: "foxglove.Log"}
    for topic, name in expected.items():
        schema = summary.schemas[channels[topic].schema_id]
        assert (schema.name, schema.encoding, channels[topic].message_encoding) == (name, "jsonschema", "json")


def _sdk_message_class(sdk_type: Any) -> Any:
    """The protobuf message class of a Foxglove SDK type, built from the schema the SDK itself ships."""
    schema = sdk_type.get_schema()
    files = descriptor_pb2.FileDescriptorSet.FromString(schema.data)
    pool = descriptor_pool.DescriptorPool()
    for file in files.file:
        pool.Add(file)
    return message_factory.GetMessageClass(pool.FindMessageTypeByName(schema.name))


def _as_protobuf_json(value: Any, descriptor: Any) -> Any:
    """Foxglove's JSON form of a message in protobuf's JSON form: every key must be a field of the SDK's type;
    times are ``{sec, nsec}`` in Foxglove's JSON, RFC 3339 / "1.5s" strings in protobuf's."""
    if descriptor.full_name in ("google.protobuf.Timestamp", "google.protobuf.Duration"):
        assert set(value) == {"sec", "nsec"} and value["nsec"] < 1_000_000_000, value
        if descriptor.full_name == "google.protobuf.Duration":
            return f"{value['sec']}.{value['nsec']:09d}s"
        moment = dt.datetime.fromtimestamp(value["sec"], dt.UTC)
        return moment.strftime("%Y-%m-%dT%H:%M:%S") + f".{value['nsec']:09d}Z"
    out = {}
    for key, item in value.items():
        field = descriptor.fields_by_name.get(key)
        assert field is not None, f"{descriptor.full_name} has no field {key!r}"
        if field.message_type is not None:
            convert = lambda v, f=field: _as_protobuf_json(v, f.message_type)  # noqa: E731
            item = [convert(v) for v in item] if isinstance(item, list) else convert(item)
        out[key] = item
    return out


SDK_TYPES = {"foxglove.SceneUpdate": foxglove.messages.SceneUpdate,
             "foxglove.FrameTransform": foxglove.messages.FrameTransform,
             "foxglove.Log": foxglove.messages.Log}


def test_every_recorded_foxglove_message_decodes_through_the_sdk_schema(headline) -> None:
    recording = read_recording(headline)
    checked = dict.fromkeys(SDK_TYPES, 0)
    for message in recording.messages:
        name = schema_for(message.topic)["title"]
        if name not in SDK_TYPES:
            continue
        cls = _sdk_message_class(SDK_TYPES[name])
        decoded = json_format.ParseDict(_as_protobuf_json(message.data, cls.DESCRIPTOR), cls())  # strict: no unknown keys
        assert decoded.SerializeToString()
        jsonschema.validate(message.data, schema_for(message.topic))  # and the schema the recording carries
        checked[name] += 1
    assert all(checked.values()), checked


def _schema_fields_match(schema: dict[str, Any], descriptor: Any, where: str) -> None:
    for key, sub in schema.get("properties", {}).items():
        field = descriptor.fields_by_name.get(key)
        assert field is not None, f"{where}.{key} is not a field of the SDK's {descriptor.full_name}"
        item = sub.get("items", sub)
        if field.message_type is not None and "properties" in item and not field.message_type.full_name.startswith("google."):
            _schema_fields_match(item, field.message_type, f"{where}.{key}")


@pytest.mark.parametrize("name", sorted(SDK_TYPES))
def test_the_recorded_json_schemas_name_only_fields_of_the_sdk_types(name: str) -> None:
    topic = {"foxglove.SceneUpdate": KEYS.scene_world, "foxglove.FrameTransform": KEYS.tf,
             "foxglove.Log": KEYS.log}[name]
    schema = schema_for(topic)
    assert schema["title"] == name
    _schema_fields_match(schema, _sdk_message_class(SDK_TYPES[name]).DESCRIPTOR, name)


def test_opened_containers_and_powered_appliances_are_drawn_so(apartment) -> None:
    builder = SceneBuilder(apartment)
    closed = WorldState.from_dict({"robot": {"at": "kitchen", "pose": [1.0, 2.0, 0.5]}, "objects": {},
                                   "places": {"fridge": {"open": False}}})
    opened = WorldState.from_dict({"robot": {"at": "kitchen", "pose": [1.0, 2.0, 0.5]},
                                   "objects": {"radio": {"in": "kitchen", "powered": True, "pose": [0, 0, 0]}},
                                   "places": {"fridge": {"open": True}}})
    first = dict(builder.messages(closed, 1_000_000_000, KEYS))
    second = dict(builder.messages(opened, 2_000_000_000, KEYS))
    assert set(first) == {KEYS.scene_world, KEYS.scene_objects, KEYS.tf}
    assert KEYS.scene_world in second and KEYS.scene_objects not in second  # nothing moved
    by_id = {e["id"]: e for e in second[KEYS.scene_world]["entities"]}
    assert by_id["place/fridge"]["texts"][0]["text"] == "fridge (open)"
    assert by_id["place/fridge"]["cubes"][0]["color"]["a"] == COLOURS["open"][3]
    assert by_id["place/radio"]["texts"][0]["text"] == "radio (on)"
    # every world scene is whole: each room, piece of furniture, fixture and person, every time
    assert {e["id"] for e in second[KEYS.scene_world]["entities"]} == {e["id"] for e in first[KEYS.scene_world]["entities"]}
    transform = second[KEYS.tf]
    assert transform["translation"] == {"x": 1.0, "y": 2.0, "z": 0.0}
    assert math.isclose(2 * math.atan2(transform["rotation"]["z"], transform["rotation"]["w"]), 0.5, abs_tol=1e-5)
    assert json.dumps(second)  # plain JSON


def test_inspect_draws_the_recorded_scene_headless(headline, tmp_path: Path, capsys) -> None:
    from decomplex_bt.cli import main

    picture = tmp_path / "scene.png"
    assert main(["inspect", str(headline), "--scene", str(picture), "--at", "0.5"]) == 0
    assert picture.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and "scene written to" in capsys.readouterr().out
    older = Path(__file__).resolve().parents[2] / "recordings" / "examples" / "rejected.mcap"  # made before the scene
    assert main(["inspect", str(older), "--scene", str(tmp_path / "none.png")]) == 2
    assert "has no 3D scene" in capsys.readouterr().err


def test_every_scene_message_carries_the_json_of_what_it_holds_and_a_world_s_runs_share_its_template(
        headline, apartment) -> None:
    import orjson

    from decomplex_bt.contract.sink import EncodedMessage
    from decomplex_bt.recording.recorder import encode_message

    builder = SceneBuilder(apartment)
    assert SceneBuilder(apartment).template is builder.template  # the floor plan and fixed entities, made once
    reader = StateReader()
    scenes = 0
    for i, message in enumerate(read_recording(headline).on("world/state")):
        for topic, scene in builder.messages(reader.read(message.data), 1_000_000_000 + i, KEYS):
            if topic in (KEYS.scene_world, KEYS.scene_objects):
                assert isinstance(scene, EncodedMessage)
                assert encode_message(scene) == orjson.dumps(dict(scene))  # its JSON is the JSON of its content
                scenes += 1
    assert scenes >= 3
    # what the builder kept from state to state draws the same scene as a builder that starts afresh
    plan = plan_floor(apartment)
    for i, message in enumerate(read_recording(headline).on("world/state")):
        state = WorldState.from_dict(message.data)
        fresh = SceneBuilder(apartment, plan)  # a template of its own: nothing cached
        assert orjson.dumps(builder.world_scene(state, i)) == orjson.dumps(fresh.world_scene(state, i))
        assert orjson.dumps(builder.objects_scene(state, i)) == orjson.dumps(fresh.objects_scene(state, i))
