"""``decomplex-bt world``: run a world's simulation and skill server as its own process."""

from __future__ import annotations

import signal
import threading

from decomplex_bt.contract.errors import InputError
from decomplex_bt.contract.keys import DEFAULT_ROBOT, RobotKeys, valid_robot_name
from decomplex_bt.transport.session import add_session_arguments, open_session, options_from_args

DEFAULT_WORLD_ENDPOINT = "tcp/127.0.0.1:7448"


def register(subparsers) -> None:
    """Add the ``world`` sub-command."""
    parser = subparsers.add_parser("world", help="run a headless PyBullet world serving skills over Zenoh",
                                   description="Simulate WORLD headless in PyBullet and serve the robot's skills, "
                                               "its state and a liveliness token over Zenoh until SIGINT/SIGTERM.")
    parser.add_argument("--world", "-w", required=True, metavar="WORLD", help="world YAML file, or a name under worlds/")
    parser.add_argument("--robot", default=DEFAULT_ROBOT, help=f"robot name in the Zenoh keys (default: {DEFAULT_ROBOT})")
    parser.add_argument("--speed", type=float, default=1.0, help="how fast the simulated robot works (default: 1.0)")
    parser.add_argument("--pace", type=float, default=None, metavar="X",
                        help="at most X simulated seconds per wall second (default: as fast as possible)")
    parser.add_argument("--state-rate", type=float, default=5.0, metavar="HZ", help="state publication rate (default: 5)")
    add_session_arguments(parser, listen_default=[DEFAULT_WORLD_ENDPOINT])
    parser.set_defaults(func=run)


def run(args) -> int:
    """Serve the world until SIGINT or SIGTERM; exit code 0 on a clean shutdown."""
    from decomplex_bt.contract.world import load_world
    from decomplex_bt.skillserver.world import WorldServer

    if not valid_robot_name(args.robot):
        raise InputError(f"robot name {args.robot!r} cannot be part of a Zenoh key (use letters, digits, _ and -)")
    if args.speed <= 0 or args.state_rate <= 0 or (args.pace is not None and args.pace <= 0):
        raise InputError("--speed, --pace and --state-rate must be positive")
    world = load_world(args.world)
    options = options_from_args(args)
    if args.connect and args.listen is None:
        options.listen = []  # a world that connects somewhere does not also take the default port
    stop = threading.Event()
    previous = {sig: signal.signal(sig, lambda *_: stop.set()) for sig in (signal.SIGINT, signal.SIGTERM)}
    try:
        with open_session(options) as session, WorldServer(session, world, robot=args.robot, state_rate_hz=args.state_rate,
                                                            speed=args.speed, pace=args.pace):
            where = ", ".join(options.listen) or (f"config {options.config_file}" if options.config_file else ", ".join(options.connect))
            print(f"world {world.name} ready on {RobotKeys(args.robot).prefix}/world ({where})", flush=True)
            while not stop.wait(0.5):
                pass
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)
    return 0
