"""Tree snapshots: every node with kind, status, parent, children and blackboard keys; published on change only."""

from __future__ import annotations

import json
import threading

from decomplex_bt.bt.compiler import compile_plan
from decomplex_bt.bt.snapshot import SnapshotPublisher, tree_snapshot
from decomplex_bt.contract.keys import RobotKeys
from decomplex_bt.contract.plan import ExecutionPlan
from decomplex_bt.contract.sink import MemorySink
from decomplex_bt.transport.ports import free_port
from decomplex_bt.transport.session import SessionOptions, open_session


def test_snapshot_lists_nodes_parents_first_with_kinds_and_keys(pen_plan):
    root = compile_plan(pen_plan).root
    snap = tree_snapshot(root, tick=3)
    nodes = {n["id"]: n for n in snap["nodes"]}
    assert snap["tick"] == 3 and snap["status"] == "invalid"
    assert snap["nodes"][0]["parent"] is None and snap["nodes"][0]["name"] == root.name
    assert len(nodes) == len(list(root.iterate()))
    seen: set[str] = set()
    for node in snap["nodes"]:  # parents come before their children; children point back
        assert node["parent"] is None or node["parent"] in seen
        seen.add(node["id"])
        for child in node["children"]:
            assert nodes[child]["parent"] == node["id"]
    by_name = {n["name"]: n for n in snap["nodes"]}
    assert by_name["then or else"]["kind"] == "selector"
    assert by_name["then"]["kind"] == "sequence"
    assert by_name["found"]["kind"] == "condition"
    assert by_name["Pick pen"]["kind"] == "action"
    assert by_name["Pick pen"]["action"] == {"action": "pick", "args": ["pen", "desk"]}
    key = by_name["Search desk for pen"]["writes"]
    assert len(key) == 1 and key[0].endswith("/outcome/t1")
    assert by_name["found"]["reads"] == key and by_name["not found"]["reads"] == key
    json.dumps(snap)  # JSON-able as it is


def test_publisher_sends_only_changed_snapshots_over_zenoh():
    keys = RobotKeys(f"snap{free_port()}")
    port = free_port()
    received: list[dict] = []
    got = threading.Event()

    def on_sample(sample) -> None:
        received.append(json.loads(sample.payload.to_bytes()))
        got.set()

    with open_session(SessionOptions(listen=[f"tcp/127.0.0.1:{port}"])) as viewer, \
            open_session(SessionOptions(connect=[f"tcp/127.0.0.1:{port}"])) as executor:
        subscriber = viewer.declare_subscriber(keys.bt_snapshot, on_sample)
        try:
            tree = compile_plan(ExecutionPlan("nothing to do", "apartment", []))
            # wait until the subscription has reached the publisher's side: a fresh publisher
            # sends its first snapshot, marked as a probe, until one arrives
            for attempt in range(600):
                SnapshotPublisher(keys, session=executor, extra={"probe": attempt})(tree.root, 0)
                if got.wait(0.1):
                    break
            assert got.is_set(), "the viewer never heard the executor"
            sink = MemorySink()
            publish = SnapshotPublisher(keys, session=executor, sink=sink)
            assert publish(tree.root, 0) is True  # the first is always sent
            assert publish(tree.root, 1) is False  # unchanged: nothing sent
            tree.setup()
            tree.tick()
            assert publish(tree.root, 2) is True
            assert publish(tree.root, 3) is False
            for _ in range(3000):  # until the success snapshot arrives (a deadline against a hang)
                if any(s.get("tick") == 2 for s in received):
                    break
                threading.Event().wait(0.02)
        finally:
            subscriber.undeclare()
    assert publish.published == 2
    assert [s["status"] for s in received if "probe" not in s] == ["invalid", "success"]
    assert [m["tick"] for m in sink.on(keys.bt_snapshot)] == [0, 2]
