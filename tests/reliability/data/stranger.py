"""A stranger on the same machine: a plain Zenoh session without the robot's credential.

Usage: python stranger.py ENDPOINT VICTIM_ID. It tries every key the robot
reads or answers (skills, the world's cancel, instructions, cancels, statuses,
answers, interpret, the robot's presence) and prints one JSON line: what
answered it (nothing, when the robot is secure).
"""

import json
import sys
import time

import zenoh

endpoint, victim = sys.argv[1], sys.argv[2]
conf = zenoh.Config()
conf.insert_json5("mode", '"peer"')
conf.insert_json5("scouting/multicast/enabled", "false")
conf.insert_json5("connect/endpoints", json.dumps([endpoint]))
conf.insert_json5("listen/endpoints", '["tcp/127.0.0.1:0"]')
P = "decomplex/robot"
with zenoh.open(conf) as session:
    time.sleep(1.0)  # every chance for a (refused) link to come up
    for key, payload in [
        (f"{P}/instruction", json.dumps({"id": "stranger-1", "text": "turn on the tv"})),
        (f"{P}/instruction", json.dumps({"cancel": victim})),
        (f"{P}/cancel", json.dumps({"id": victim})),
        (f"{P}/status/{victim}", json.dumps({"id": victim, "state": "success", "forged": True})),
        (f"{P}/answer/{victim}", json.dumps({"question": "q1", "answer": "the radio"})),
        (f"{P}/world/skill/cancel", json.dumps({"request_id": "*"})),
    ]:
        session.put(key, payload, congestion_control=zenoh.CongestionControl.BLOCK)
    answered = {}
    for key, payload in [
        (f"{P}/world/skill/switch_on", json.dumps({"request_id": "s1", "args": ["radio"]})),
        (f"{P}/world/skill/navigate", json.dumps({"request_id": "s2", "args": ["bathroom"]})),
        (f"{P}/world/state", None),
        (f"{P}/interpret", "turn on the tv"),
        (f"{P}/status/{victim}", None),
    ]:
        replies = session.get(key, payload=payload, timeout=2.0)
        answered[key] = [r.ok.payload.to_string() for r in replies if r.ok is not None]
    alive = [r.ok is not None for r in session.liveliness().get(f"{P}/alive", timeout=2.0)]
    print(json.dumps({"answered": answered, "alive": sum(alive)}), flush=True)
