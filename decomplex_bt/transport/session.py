"""Opening Zenoh sessions the way decomplex_bt's commands need them.

The default is an embedded peer session on loopback with multicast scouting
off (explicit endpoints are what works reliably on one machine, and a robot's
executor should not announce itself on every network it is plugged into). A
standard Zenoh JSON5 file given with ``--zenoh-config`` replaces the default
wholesale, so a deployment can use a router, TLS and access control; the
``--listen/-l`` and ``--connect/-e`` flags (zenoh-python's example
convention) are applied on top of either.
"""

from __future__ import annotations

import json
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path

import zenoh

from decomplex_bt.contract.errors import TransportError

DEFAULT_ENDPOINT = "tcp/127.0.0.1:7447"
#: where a session listens when no endpoint is given: loopback, a port the kernel picks
LOOPBACK_ANY_PORT = "tcp/127.0.0.1:0"


@dataclass
class SessionOptions:
    """How to open a session: mode, endpoints and an optional config file."""

    mode: str = "peer"
    listen: Sequence[str] = field(default_factory=list)
    connect: Sequence[str] = field(default_factory=list)
    config_file: str | Path | None = None
    multicast_scouting: bool = False

    def to_config(self) -> zenoh.Config:
        """The zenoh.Config these options describe (raises TransportError on a bad file)."""
        try:
            if self.config_file is not None:
                path = Path(self.config_file)
                if not path.is_file():
                    raise TransportError(f"Zenoh config file {path} does not exist")
                conf = zenoh.Config.from_file(str(path))
            else:
                conf = zenoh.Config()
                conf.insert_json5("mode", json.dumps(self.mode))
                conf.insert_json5("scouting/multicast/enabled", json.dumps(self.multicast_scouting))
            if self.listen:
                conf.insert_json5("listen/endpoints", json.dumps(list(self.listen)))
            elif self.config_file is None:
                # Zenoh's own default makes a peer listen on tcp/[::]:0, every interface:
                # a session that was only told where to connect listens on loopback only.
                conf.insert_json5("listen/endpoints", json.dumps([LOOPBACK_ANY_PORT]))
            if self.connect:
                conf.insert_json5("connect/endpoints", json.dumps(list(self.connect)))
        except TransportError:
            raise
        except Exception as exc:  # zenoh raises ZError with the parser's message
            raise TransportError(f"invalid Zenoh configuration: {exc}") from exc
        return conf


def add_session_arguments(parser, *, listen_default: Sequence[str] = (), connect_default: Sequence[str] = ()) -> None:
    """Add zenoh-python's usual flags (``-m``, ``-e``, ``-l``, ``-c``) to an argparse parser."""
    parser.add_argument("--mode", "-m", choices=["peer", "client", "router"], default="peer",
                        help="Zenoh session mode (default: peer)")
    parser.add_argument("--connect", "-e", action="append", default=None, metavar="ENDPOINT",
                        help=f"endpoint to connect to, repeatable (default: {', '.join(connect_default) or 'none'})")
    parser.add_argument("--listen", "-l", action="append", default=None, metavar="ENDPOINT",
                        help=f"endpoint to listen on, repeatable (default: {', '.join(listen_default) or 'none'})")
    parser.add_argument("--zenoh-config", "--config", "-c", dest="zenoh_config", default=None, metavar="FILE",
                        help="a Zenoh JSON5 config file; replaces the loopback default")
    parser.set_defaults(_listen_default=list(listen_default), _connect_default=list(connect_default))


def options_from_args(args) -> SessionOptions:
    """SessionOptions from the flags added by :func:`add_session_arguments`."""
    listen = args.listen if args.listen is not None else ([] if args.zenoh_config else args._listen_default)
    connect = args.connect if args.connect is not None else ([] if args.zenoh_config else args._connect_default)
    return SessionOptions(mode=args.mode, listen=listen, connect=connect, config_file=args.zenoh_config)


@contextmanager
def open_session(options: SessionOptions | None = None) -> Iterator[zenoh.Session]:
    """A Zenoh session that is always closed, even when the body raises."""
    options = options or SessionOptions()
    conf = options.to_config()
    try:
        session = zenoh.open(conf)
    except Exception as exc:
        raise TransportError(f"could not open a Zenoh session ({exc}); is the endpoint already in use?") from exc
    try:
        yield session
    finally:
        session.close()


def put_reliably(session: zenoh.Session, key: str, payload: str | bytes) -> None:
    """Put one message so that it is never dropped on the way.

    Zenoh's default congestion control drops a sample when the link's queue is
    full (a burst of large instructions loses some); instructions, cancels,
    questions, answers and statuses wait for room instead. Never call this from
    a Zenoh callback: it may block.
    """
    session.put(key, payload, congestion_control=zenoh.CongestionControl.BLOCK)
