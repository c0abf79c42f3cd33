"""``decomplex-bt`` itself: errors of every kind end in one line and an exit code, never a traceback."""

from __future__ import annotations

import subprocess
import sys

import pytest

from decomplex_bt.cli import INTERNAL_ERROR_EXIT, main
from decomplex_bt.cli import parse as parse_command


@pytest.fixture
def broken_parse(monkeypatch) -> None:
    """A bug cannot be caused on purpose in working code: the parse handler is replaced by one that fails."""

    def broken(args):
        raise ZeroDivisionError("division by zero")

    monkeypatch.setattr(parse_command, "run", broken)


def test_a_bug_is_one_line_and_exit_70(capsys, broken_parse) -> None:
    code = main(["parse", "Go to the kitchen"])
    err = capsys.readouterr().err
    assert code == INTERNAL_ERROR_EXIT
    assert err.count("\n") == 1 and "internal error, ZeroDivisionError: division by zero" in err
    assert "--debug" in err and "Traceback" not in err


def test_debug_shows_the_traceback_of_a_bug(broken_parse) -> None:
    with pytest.raises(ZeroDivisionError):
        main(["--debug", "parse", "Go to the kitchen"])


def test_a_reader_that_stops_early_ends_the_output_quietly(tmp_path) -> None:
    batch = tmp_path / "many.txt"
    batch.write_text("Switch off the lamp and go to the kitchen\n" * 400, encoding="utf-8")
    # a real pipe whose reader takes one line and closes it
    writer = subprocess.Popen(
        [sys.executable, "-m", "decomplex_bt", "parse", "--json", "--batch", str(batch)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
    )
    assert writer.stdout is not None
    first = writer.stdout.readline()
    writer.stdout.close()
    _, err = writer.communicate(timeout=120)
    assert first.startswith(b"{")
    assert b"Traceback" not in err and b"BrokenPipe" not in err
    assert writer.returncode in (0, 141)
