"""``decomplex-bt serve --world WORLD.yaml``: the robot's instruction service over Zenoh."""

from __future__ import annotations

import argparse
import contextlib
import logging
import sys
import threading

from decomplex_bt.cli.options import (
    add_live_options,
    add_pipeline_options,
    configure_logging,
    foxglove_from_args,
    pipeline_config,
)
from decomplex_bt.cli.signals import interrupt_on_sigterm
from decomplex_bt.contract.errors import InputError
from decomplex_bt.contract.limits import WORLD_START_TIMEOUT_S
from decomplex_bt.recording.progress import log_status
from decomplex_bt.service.answerer import DEFAULT_QUESTION_TIMEOUT_S
from decomplex_bt.service.executor_service import DEFAULT_RUN_TIMEOUT_S, ExecutorService, ServiceOptions
from decomplex_bt.transport.session import DEFAULT_ENDPOINT, add_session_arguments, open_session, options_from_args

_DEFAULTS = ServiceOptions()
_log = logging.getLogger("decomplex_bt.serve")  # one line per status of every instruction


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``serve`` command."""
    p = sub.add_parser(
        "serve",
        help="serve instructions for a robot over Zenoh (runs until Ctrl-C / SIGTERM)",
        description="Subscribe to decomplex/<robot>/instruction, run each instruction in arrival order "
        "and publish its progress on decomplex/<robot>/status/<id>; serve decomplex/<robot>/interpret; "
        "ask questions on decomplex/<robot>/question/<id> and take answers on .../answer/<id>. "
        "By default the PyBullet world runs in this process; --no-world uses one already on the network.",
    )
    p.add_argument("--no-world", action="store_true",
                   help="do not start a world here: use the one serving decomplex/<robot>/world on the network")
    p.add_argument("--question-timeout", type=float, default=DEFAULT_QUESTION_TIMEOUT_S,
                   help=f"seconds to wait for an answer before rejecting the instruction "
                        f"(default {DEFAULT_QUESTION_TIMEOUT_S:g})")
    p.add_argument("--world-wait", type=float, default=_DEFAULTS.world_wait_s,
                   help=f"seconds to wait for a missing world before rejecting an instruction "
                        f"(default {_DEFAULTS.world_wait_s:g})")
    p.add_argument("--world-timeout", type=float, default=WORLD_START_TIMEOUT_S, metavar="S",
                   help=f"seconds the embedded world's scene may take to build (default {WORLD_START_TIMEOUT_S:g}); "
                        "a world of thousands of objects needs more")
    add_pipeline_options(p, "serve", run_timeout_default=DEFAULT_RUN_TIMEOUT_S)
    add_live_options(p, "serve")
    add_session_arguments(p, listen_default=[DEFAULT_ENDPOINT], owner=True)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    """Serve instructions until SIGINT or SIGTERM; exit code 0 on a clean shutdown."""
    if args.question_timeout <= 0 or args.world_wait <= 0 or args.world_timeout <= 0:
        raise InputError("--question-timeout, --world-wait and --world-timeout must be positive numbers of seconds")
    from decomplex_bt.app.pipeline import Pipeline

    pipeline = Pipeline(pipeline_config(args))
    options = ServiceOptions(question_timeout_s=args.question_timeout, world_wait_s=args.world_wait)
    world = pipeline.load_world(args.world)
    _ = pipeline.interpreter  # load the models before saying the robot is there
    session_options = options_from_args(args)
    if args.connect and args.listen is None and not args.zenoh_config:
        session_options.listen = []  # a service that connects to a router does not also take the default port
    configure_logging(args)
    with interrupt_on_sigterm(), open_session(session_options) as session, contextlib.ExitStack() as stack:
        foxglove = stack.enter_context(foxglove_from_args(args))
        if foxglove is not None:
            pipeline.observers.append(foxglove)
        if not args.no_world:
            from decomplex_bt.skillserver.world import WorldServer

            # local_only: the embedded world's skills answer the executor on this session, nobody else
            stack.enter_context(WorldServer(session, world, robot=pipeline.config.robot,
                                            start_timeout_s=args.world_timeout, local_only=True))
        stack.enter_context(ExecutorService(session, world, pipeline, options=options,
                                            on_status=lambda status: log_status(status, _log)))
        where = ", ".join(session_options.listen or session_options.connect) or str(session_options.config_file)
        credential = session_options.resolved_credential()
        guard = (f"credential {credential.path}" if credential is not None
                 else "security as configured" if session_options.config_file else "INSECURE")
        print(f"serving robot {pipeline.config.robot!r} in world {world.name!r} on {where} ({guard}); "
              "Ctrl-C to stop", flush=True)
        try:
            threading.Event().wait()
        except KeyboardInterrupt:
            print("stopping", file=sys.stderr)
    return 0
