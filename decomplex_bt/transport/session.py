"""Opening Zenoh sessions the way decomplex_bt's commands need them.

The default is an embedded peer session on loopback with multicast scouting
off (explicit endpoints are what works reliably on one machine, and a robot's
executor should not announce itself on every network it is plugged into). A
standard Zenoh JSON5 file given with ``--zenoh-config`` replaces the default
wholesale, so a deployment can use a router, TLS and access control; the
``--listen/-l`` and ``--connect/-e`` flags (zenoh-python's example
convention) are applied on top of either.

Secure by default (:mod:`.credentials`): ``serve`` makes the user's credential
on its first start and its session authenticates every link and enables
access control; every other session picks the credential up (``credential``
``"auto"``: the default credential file, when there is one) and authenticates
with it. ``--insecure`` opens plain sessions, and says so on stderr.
"""

from __future__ import annotations

import json
import sys
from collections.abc import Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Literal

import zenoh

from decomplex_bt.contract.errors import TransportError
from decomplex_bt.transport.credentials import (
    INSECURE_WARNING,
    Credential,
    apply_secure_config,
    create_credential,
    default_credential_path,
    load_credential,
)

DEFAULT_ENDPOINT = "tcp/127.0.0.1:7447"
#: where a session listens when no endpoint is given: loopback, a port the kernel picks
LOOPBACK_ANY_PORT = "tcp/127.0.0.1:0"


#: how a default session's gossip dials the peers it learns of (``scouting/gossip/autoconnect_strategy``)
GOSSIP_AUTOCONNECT_STRATEGY = {"peer": {"to_peer": "greater-zid", "to_router": "always"}}

#: ``SessionOptions.credential``: the default credential file when it exists, else none
AUTO: Literal["auto"] = "auto"


@dataclass
class SessionOptions:
    """How to open a session: mode, endpoints, an optional config file and the credential.

    ``credential``: a :class:`~.credentials.Credential` to authenticate with,
    None for a plain session, or ``"auto"`` (the default): the user's default
    credential file when it exists (and no ``config_file`` is given). ``owner``:
    this is the robot's own session, which also enables access control.
    """

    mode: str = "peer"
    listen: Sequence[str] = field(default_factory=list)
    connect: Sequence[str] = field(default_factory=list)
    config_file: str | Path | None = None
    multicast_scouting: bool = False
    credential: Credential | Literal["auto"] | None = AUTO
    owner: bool = False

    def resolved_credential(self) -> Credential | None:
        """The credential the session will use (``"auto"`` resolved; TransportError on a bad file)."""
        if self.credential != AUTO:
            return self.credential
        if self.config_file is not None:
            return None  # a config file says everything, authentication included
        path = default_credential_path()
        return load_credential(path) if path.exists() else None

    def to_config(self) -> zenoh.Config:
        """The zenoh.Config these options describe (raises TransportError on a bad file)."""
        credential = self.resolved_credential()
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
                # Peers do not forward one peer's traffic to another: two sessions connected to the
                # same peer (a robot and a viewer, both connected to serve) exchange samples only on
                # the direct link gossip makes them open. With Zenoh's "always" both dial at once,
                # and the duplicate is resolved by closing both links (often, once the usrpwd
                # handshake makes the two overlap), with no retry: the viewer never hears the robot.
                # "greater-zid": only one of the two dials.
                conf.insert_json5("scouting/gossip/autoconnect_strategy", json.dumps(GOSSIP_AUTOCONNECT_STRATEGY))
            if self.listen:
                conf.insert_json5("listen/endpoints", json.dumps(list(self.listen)))
            elif self.config_file is None:
                # Zenoh's own default makes a peer listen on tcp/[::]:0, every interface:
                # a session that was only told where to connect listens on loopback only.
                conf.insert_json5("listen/endpoints", json.dumps([LOOPBACK_ANY_PORT]))
            if self.connect:
                conf.insert_json5("connect/endpoints", json.dumps(list(self.connect)))
            if credential is not None:
                # Access control names the peers by the user they authenticated as, and usrpwd
                # authenticates only the side that dials: an owner that dials out (serve --no-world
                # -e WORLD) could not name the world it reached, so it relies on authentication alone.
                apply_secure_config(conf, credential, owner=self.owner and not self.connect)
        except TransportError:
            raise
        except Exception as exc:  # zenoh raises ZError with the parser's message
            raise TransportError(f"invalid Zenoh configuration: {exc}") from exc
        return conf


def add_session_arguments(parser, *, listen_default: Sequence[str] = (), connect_default: Sequence[str] = (),
                          owner: bool = False) -> None:
    """Add zenoh-python's usual flags (``-m``, ``-e``, ``-l``, ``-c``), ``--credentials`` and ``--insecure``.

    ``owner``: the command serves the robot (``serve``): it makes the credential
    when there is none yet, and its session enables access control.
    """
    parser.add_argument("--mode", "-m", choices=["peer", "client", "router"], default="peer",
                        help="Zenoh session mode (default: peer)")
    parser.add_argument("--connect", "-e", action="append", default=None, metavar="ENDPOINT",
                        help=f"endpoint to connect to, repeatable (default: {', '.join(connect_default) or 'none'})")
    parser.add_argument("--listen", "-l", action="append", default=None, metavar="ENDPOINT",
                        help=f"endpoint to listen on, repeatable (default: {', '.join(listen_default) or 'none'})")
    parser.add_argument("--zenoh-config", "--config", "-c", dest="zenoh_config", default=None, metavar="FILE",
                        help="a Zenoh JSON5 config file; replaces the loopback default")
    made = "made on the first start of `serve`, mode 0600" if owner else "made by `serve`"
    parser.add_argument("--credentials", metavar="FILE", default=None,
                        help=f"the robot's credential file ({made}; default: ${{DECOMPLEX_BT_CREDENTIALS}}, else "
                             "$XDG_CONFIG_HOME/decomplex_bt/credentials or ~/.config/decomplex_bt/credentials)")
    parser.add_argument("--insecure", action="store_true",
                        help="no authentication and no access control (any local process can drive the robot): "
                             "for tests and demos only")
    parser.set_defaults(_listen_default=list(listen_default), _connect_default=list(connect_default),
                        _session_owner=owner)


def options_from_args(args) -> SessionOptions:
    """SessionOptions from the flags added by :func:`add_session_arguments`.

    Secure unless ``--insecure`` (which prints :data:`INSECURE_WARNING` on
    stderr) or ``--zenoh-config`` (the file then says how links are secured):
    the owner makes the credential when there is none; every other command
    needs it (TransportError naming the file when it is missing).
    """
    listen = args.listen if args.listen is not None else ([] if args.zenoh_config else args._listen_default)
    connect = args.connect if args.connect is not None else ([] if args.zenoh_config else args._connect_default)
    owner = bool(getattr(args, "_session_owner", False))
    insecure = getattr(args, "insecure", False)
    credential = None if args.zenoh_config is not None and not insecure else _args_credential(args, create=owner)
    return SessionOptions(mode=args.mode, listen=listen, connect=connect, config_file=args.zenoh_config,
                          credential=credential, owner=owner and credential is not None)


def _args_credential(args, *, create: bool) -> Credential | None:
    """The credential ``--credentials`` (or the default place) names, made first when ``create``;
    None with ``--insecure``, which prints :data:`INSECURE_WARNING` on stderr."""
    path = Path(args.credentials).expanduser() if getattr(args, "credentials", None) else None
    if getattr(args, "insecure", False):
        if path is not None:
            raise TransportError("give --credentials FILE or --insecure, not both")
        print(INSECURE_WARNING, file=sys.stderr, flush=True)
        return None
    return create_credential(path) if create else load_credential(path)


def embedded_credential(args) -> Credential | Literal["auto"] | None:
    """The credential of a robot a command starts for itself (``run``): as ``--credentials`` or
    ``--insecure`` say, else ``"auto"`` (the user's, when there is one)."""
    if getattr(args, "insecure", False) or getattr(args, "credentials", None):
        return _args_credential(args, create=False)
    return AUTO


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
