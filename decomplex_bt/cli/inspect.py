"""``decomplex-bt inspect FILE.mcap``: summarise a recorded run."""

from __future__ import annotations

import argparse
import json

from decomplex_bt.recording.inspect import format_summary, plot_scene, plot_timeline, replay_tree, summarize
from decomplex_bt.recording.reader import read_recording


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "inspect",
        help="summarise a recording (instruction, outcome, tasks, actions, questions, channels)",
        description="Summarise an MCAP recording made by `run` or `serve`. Recordings cut short "
        "(the process was killed) are read without their summary.",
    )
    p.add_argument("file", metavar="FILE.mcap", help="the recording")
    p.add_argument("--tree", action="store_true", help="replay the behaviour tree's status over time as text")
    p.add_argument("--topic", metavar="TOPIC",
                   help="print one channel's messages as JSON lines (a full topic or its ending, e.g. bt/snapshot)")
    p.add_argument("--plot", metavar="FILE.png", help="draw a timeline of the run's actions into a PNG")
    p.add_argument("--scene", metavar="FILE.png",
                   help="draw the recorded 3D scene (as Foxglove's 3D panel shows it) into a PNG")
    p.add_argument("--at", type=float, metavar="S", default=None,
                   help="with --scene: the moment to draw, in seconds since the recording's start (default: its end)")
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    recording = read_recording(args.file)
    if args.topic:
        for msg in recording.messages:
            if msg.topic == args.topic or msg.topic.endswith("/" + args.topic.lstrip("/")):
                print(json.dumps({"topic": msg.topic, "log_time_ns": msg.log_time_ns, "data": msg.data}))
        return 0
    if args.tree:
        print(replay_tree(recording))
        return 0
    if args.scene:
        print(f"scene written to {plot_scene(recording, args.scene, at_s=args.at)}")
        return 0
    summary = summarize(recording)
    print(format_summary(summary))
    if args.plot:
        print(f"timeline written to {plot_timeline(summary, args.plot)}")
    return 0
