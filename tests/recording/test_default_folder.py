"""Where runs are recorded when no folder is given: ./recordings if there is one, else the user's data folder."""

from __future__ import annotations

from pathlib import Path

from decomplex_bt.recording.recorder import default_recording_path, default_recordings_dir, safe_recording_path


def test_a_directory_with_a_recordings_folder_records_there(tmp_path, monkeypatch):
    (tmp_path / "recordings").mkdir()
    monkeypatch.chdir(tmp_path)
    assert default_recordings_dir().resolve() == tmp_path / "recordings"
    assert default_recording_path("apartment").parent.resolve() == tmp_path / "recordings"


def test_elsewhere_runs_are_recorded_in_the_user_data_folder(tmp_path, monkeypatch):
    work, data = tmp_path / "work", tmp_path / "data"
    work.mkdir()
    monkeypatch.chdir(work)
    monkeypatch.setenv("XDG_DATA_HOME", str(data))
    assert default_recordings_dir() == data / "decomplex_bt" / "recordings"
    assert safe_recording_path("run.mcap") == (data / "decomplex_bt" / "recordings" / "run.mcap").resolve()
    assert not (work / "recordings").exists()


def test_without_xdg_data_home_the_folder_is_under_the_home_directory(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    monkeypatch.delenv("XDG_DATA_HOME", raising=False)
    monkeypatch.setenv("HOME", str(tmp_path / "home"))
    assert default_recordings_dir() == Path(tmp_path / "home" / ".local" / "share" / "decomplex_bt" / "recordings")
    monkeypatch.setenv("XDG_DATA_HOME", "relative/path")  # not absolute: ignored, as the XDG spec says
    assert default_recordings_dir() == tmp_path / "home" / ".local" / "share" / "decomplex_bt" / "recordings"
