"""The robot's credential: secure by default on a shared host, the way Jupyter guards its local server.

On its first start ``decomplex-bt serve`` writes a credential file readable
only by its user (mode 0600, in a 0700 folder): one ``user:password`` line,
which is also the Zenoh ``usrpwd`` dictionary file. Every session opened with
it authenticates its links with that user and password and refuses links that
do not (:func:`secure_config`); the robot's own session also turns Zenoh's
access control on, allowing ``decomplex/**`` to that user only. ``send``,
``world`` and :meth:`decomplex_bt.service.client.InstructionClient.open` read
the same file, so another user of the machine, who cannot read it, cannot
drive the robot.

Where the file lives: ``--credentials FILE``, else ``$DECOMPLEX_BT_CREDENTIALS``,
else ``$XDG_CONFIG_HOME/decomplex_bt/credentials`` (``~/.config/...``).
"""

from __future__ import annotations

import json
import os
import secrets
import stat
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from decomplex_bt.contract.errors import TransportError

#: the environment variable that names the credential file
CREDENTIALS_ENV = "DECOMPLEX_BT_CREDENTIALS"
#: the user name every credential file holds (the password is what is secret)
CREDENTIAL_USER = "decomplex"
#: the one line ``serve --insecure`` (and ``send``/``world --insecure``) prints on stderr
INSECURE_WARNING = ("WARNING: --insecure: no authentication and no access control; any process on this machine "
                    "can drive this robot, forge its statuses and answer its questions")

#: every message kind a Zenoh access-control rule can name: the owner of the credential may use them all
_ACL_MESSAGES = ["put", "delete", "declare_subscriber", "query", "reply", "declare_queryable",
                 "liveliness_token", "liveliness_query", "declare_liveliness_subscriber"]


def default_credential_path() -> Path:
    """Where the credential is when no option names it: ``$DECOMPLEX_BT_CREDENTIALS``, else the user's config folder."""
    named = os.environ.get(CREDENTIALS_ENV, "")
    if named:
        return Path(named).expanduser()
    config_home = os.environ.get("XDG_CONFIG_HOME", "")
    base = Path(config_home) if config_home and Path(config_home).is_absolute() else Path.home() / ".config"
    return base / "decomplex_bt" / "credentials"


@dataclass(frozen=True)
class Credential:
    """A user, a password and the file that holds them (also the Zenoh usrpwd dictionary)."""

    user: str
    password: str
    path: Path

    def __repr__(self) -> str:  # never print the password
        return f"Credential(user={self.user!r}, path={str(self.path)!r})"


def create_credential(path: Path | None = None) -> Credential:
    """The credential at ``path`` (default: :func:`default_credential_path`), written first if it is not there.

    A new file is created with mode 0600 atomically (never readable by others,
    not even for a moment); its folder, when made here, with 0700.
    """
    path = Path(path) if path is not None else default_credential_path()
    if not path.exists():
        try:
            path.parent.mkdir(mode=0o700, parents=True, exist_ok=True)
            fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o600)
        except FileExistsError:  # another serve made it just now: use that one
            return load_credential(path)
        except OSError as exc:
            raise TransportError(f"could not create the credential file {path}: {exc}; "
                                 f"name a writable place with --credentials FILE or ${CREDENTIALS_ENV}") from exc
        with os.fdopen(fd, "w", encoding="utf-8") as out:
            out.write(f"{CREDENTIAL_USER}:{secrets.token_urlsafe(32)}\n")
    return load_credential(path)


def load_credential(path: Path | None = None) -> Credential:
    """The credential at ``path`` (default: :func:`default_credential_path`).

    TransportError when it is missing (start ``serve`` first, which makes it),
    unreadable, malformed, or readable by other users (then it protects nothing).
    """
    path = Path(path) if path is not None else default_credential_path()
    try:
        mode = path.stat().st_mode
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise TransportError(f"no credential file at {path}: `decomplex-bt serve` makes it on its first start "
                             f"(give its place with --credentials FILE or ${CREDENTIALS_ENV}), or use --insecure "
                             "with a robot served with --insecure") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise TransportError(f"cannot read the credential file {path}: {exc}") from exc
    if not stat.S_ISREG(mode):
        raise TransportError(f"the credential file {path} is not a regular file")
    if mode & (stat.S_IRWXG | stat.S_IRWXO):
        raise TransportError(f"the credential file {path} can be read by other users (mode {stat.S_IMODE(mode):o}); "
                             f"run `chmod 600 {path}`")
    user, sep, password = text.strip().partition(":")
    if not sep or not user or not password or "\n" in password:
        raise TransportError(f"the credential file {path} is not one 'user:password' line; delete it and "
                             "start `decomplex-bt serve` again to make a new one")
    return Credential(user, password, path)


def secure_config(credential: Credential, *, owner: bool) -> dict[str, Any]:
    """The Zenoh config entries (``key path -> value``) that secure a session with ``credential``.

    Every secured session presents the user and password on the links it
    opens and refuses incoming links that do not present them (usrpwd with the
    credential file as dictionary). The robot's own session (``owner``) also
    enables access control (when it only listens: see SessionOptions.to_config): default deny, ``decomplex/**`` allowed to the
    credential's user only. Clients do not: Zenoh's usrpwd authenticates the
    side that connects, not the one it connects to, so a client's access
    control would have no user to match the robot with.
    """
    entries: dict[str, Any] = {
        "transport/auth/usrpwd": {"user": credential.user, "password": credential.password,
                                  "dictionary_file": str(credential.path)},
    }
    if owner:
        entries["access_control"] = {
            "enabled": True,
            "default_permission": "deny",
            "rules": [{"id": "decomplex_owner", "permission": "allow", "flows": ["ingress", "egress"],
                       "messages": list(_ACL_MESSAGES), "key_exprs": ["decomplex/**"]}],
            "subjects": [{"id": "owner", "usernames": [credential.user]}],
            "policies": [{"rules": ["decomplex_owner"], "subjects": ["owner"]}],
        }
    return entries


def apply_secure_config(conf: Any, credential: Credential, *, owner: bool) -> None:
    """Insert :func:`secure_config` into a ``zenoh.Config``."""
    for key, value in secure_config(credential, owner=owner).items():
        conf.insert_json5(key, json.dumps(value))
