"""What a run records before its first skill request is on disk by the time anything may wait long."""

from __future__ import annotations

from pathlib import Path

from decomplex_bt.recording.reader import read_recording


def test_while_a_question_waits_the_run_so_far_is_already_on_disk(make_stack) -> None:
    seen: dict[str, list[str]] = {}
    with make_stack() as stack:
        def answer(question: dict) -> str:
            # the run waits for this answer: a SIGKILL now must not lose what it has recorded
            (open_file,) = Path(stack.recordings).glob("*.mcap")
            seen["topics"] = [m.topic for m in read_recording(open_file).messages]
            return "the one in the bedroom"

        final = stack.client.run("open the drawer", on_question=answer, timeout_s=120)
        assert final["state"] == "success", final
        assert stack.client.run("close the bedroom drawer", timeout_s=120)["state"] == "success"
    topics = seen["topics"]
    rid = final["id"]
    for topic in ("instruction", "interpretation", "graph", f"status/{rid}", f"question/{rid}"):
        assert f"decomplex/robot/{topic}" in topics, topics
    assert topics.index("decomplex/robot/interpretation") < topics.index(f"decomplex/robot/question/{rid}")
