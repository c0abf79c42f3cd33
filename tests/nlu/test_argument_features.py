"""The argument CRF's items: the base items and the task-association feature g."""

from __future__ import annotations

from decomplex_bt.nlu.argument_features import association_features, association_items, base_items
from decomplex_bt.nlu.features import doc_features


def test_base_items_add_the_lemma_and_pos_of_the_next_and_previous_token(nlp) -> None:
    df = doc_features(nlp("Put the red mug on the table"))
    items = base_items(df)
    assert items[0] == [*df.own[0], "1:l=the", "1:p=DET"]
    assert items[2] == [*df.own[2], "-1:l=the", "-1:p=DET", "1:l=mug", "1:p=NOUN"]
    assert items[-1][-2:] == ["-1:l=the", "-1:p=DET"]


def test_association_feature_marks_position_relative_to_the_task(nlp) -> None:
    doc = nlp("Bring me a pen if you can find it on the table")
    df = doc_features(doc)
    lus = [0, 7]  # Bring, find
    g_bring = association_features(df, 0, "bringing", lus)
    assert "rel=LU" in g_bring[0]
    assert "rel=A" in g_bring[3] and "lu_child=dobj" in g_bring[3]  # pen
    assert "other_task_between" in g_bring[8]  # "it" lies past find
    assert "other_clause" in g_bring[8] and "own_clause" not in g_bring[8]
    g_find = association_features(df, 7, "searching", lus)
    assert "rel=B" in g_find[5] and "own_clause" in g_find[5]  # "you" is in find's clause
    assert all("tt=searching" in g for g in g_find)
    items = association_items(df, 7, "searching", lus)
    assert items[3] == base_items(df)[3] + g_find[3]
