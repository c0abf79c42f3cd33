"""The argument CRF's items (stage 2): a token's own attributes and its neighbours' lemma and POS
(:func:`base_items`), plus, per task, the seed's task-association feature g
(:func:`association_features`).
"""

from __future__ import annotations

from collections.abc import Sequence

from decomplex_bt.nlu.features import DocFeatures


def base_items(df: DocFeatures) -> list[list[str]]:
    """Items of the argument CRF without association: own attributes, the ±1 neighbours' lemma and POS."""
    n = len(df.words)
    views = df.views
    items = []
    for i in range(n):
        item = df.own[i].copy()
        # the first two of what a neighbour shows: its lemma and POS
        if i > 0:
            item += views[i - 1][-1][:2]
        if i + 1 < n:
            item += views[i + 1][1][:2]
        items.append(item)
    return items


def _distance_bucket(d: int) -> str:
    return str(d) if d <= 3 else ("4-6" if d <= 6 else "7+")


_DISTANCE_ATTRIBUTES: dict[str, tuple[str, ...]] = {
    rel: tuple(f"dist={rel}{_distance_bucket(d)}" for d in range(8)) for rel in ("LU", "B", "A")
}
"""``dist=`` attribute by relation and distance (distances from 7 on share one bucket)."""


def association_features(
    df: DocFeatures, lu: int, task_type: str, task_lus: Sequence[int], lo: int = 0, hi: int | None = None
) -> list[list[str]]:
    """The seed's task-association feature g of tokens [lo, hi), for the task with lexical unit ``lu``.

    Where the token stands relative to this task: the lexical unit itself,
    before or after it (with distance), whether another task's word lies
    between, whether it hangs under the lexical unit in the parse (and under
    which task word first), plus the task's type and lexical-unit lemma in
    conjunction with its position and tags. The argument CRF's item of a token
    is its base item plus these (:func:`association_items`).
    """
    lu_lemma = df.lemmas[lu]
    lu_set = set(task_lus)
    # another task's word lies between token i and the lexical unit iff i is
    # before the last one before the lexical unit, or after the first one after it
    before = max((x for x in lu_set if x < lu), default=-1)
    after = min((x for x in lu_set if x > lu), default=len(df.lemmas))
    tt = "tt=" + task_type
    tt_lemma = tt + "|l="
    tt_child = tt + "|lu_child="
    # the attributes that depend on the relation only (rel=, tt|rel=, lul=|rel=)
    by_relation = {rel: ("rel=" + rel, f"{tt}|rel={rel}", f"lul={lu_lemma}|rel={rel}") for rel in ("LU", "B", "A")}
    with_pos: dict[tuple[str, str], str] = {}  # tt|rel=|p= by relation and POS
    lemmas, pos_of, deps, ancestors = df.lemmas, df.pos, df.deps, df.ancestors
    out = []
    for i in range(lo, len(lemmas) if hi is None else hi):
        rel = "LU" if i == lu else ("B" if i < lu else "A")
        rel_attr, tt_rel, lu_rel = by_relation[rel]
        pos = pos_of[i]
        tt_rel_pos = with_pos.get((rel, pos))
        if tt_rel_pos is None:
            tt_rel_pos = with_pos[rel, pos] = f"{tt_rel}|p={pos}"
        distance = i - lu if i >= lu else lu - i
        g = [
            rel_attr,
            _DISTANCE_ATTRIBUTES[rel][distance if distance < 7 else 7],
            tt,
            tt_rel,
            tt_rel_pos,
            tt_lemma + lemmas[i],
            lu_rel,
        ]
        if i < before or i > after:
            g.append("other_task_between")
        anc = ancestors[i]
        if anc:
            if anc[0] == lu:
                g.append("lu_child=" + deps[i])
                g.append(tt_child + deps[i])
            if lu in anc:
                g.append("under_lu")
            if i != lu:
                # the first task word above the token in the parse
                for a in anc:
                    if a in lu_set:
                        g.append("own_clause" if a == lu else "other_clause")
                        break
        out.append(g)
    return out


def association_items(df: DocFeatures, lu: int, task_type: str, task_lus: Sequence[int]) -> list[list[str]]:
    """Argument-CRF items (base + g) for the task whose lexical unit is token ``lu``."""
    g = association_features(df, lu, task_type, task_lus)
    return [base + extra for base, extra in zip(base_items(df), g)]

