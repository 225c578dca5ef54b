"""The general 6R's choice of formulation (robokin.ik.backends.analytic._general_select) scores lazily, best
first; the choice and its scores must be those of scoring every formulation on every pair and sorting."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from robokin.ik.backends.analytic import _general_select as sel


def _exhaustive(table: np.ndarray) -> tuple[list[int], list[float]]:
    """The rule written out: each form's smallest score over the pairs (a form is not scored again once it
    is below MIN_SCORE; a NaN score leaves its minimum alone, as Python's min does), forms by score
    (stable), the best, and a second on another eigenvalue joint where the best is below ALONE."""
    scores = np.full(12, np.inf)
    for p in range(table.shape[1]):
        for f in range(12):
            if scores[f] >= sel.MIN_SCORE:
                scores[f] = min(scores[f], table[f, p])
    order = [int(f) for f in np.argsort(-scores, kind="stable") if scores[f] >= sel.MIN_SCORE]
    if not order:
        return [], []
    forms = [order[0]]
    if scores[order[0]] < sel.ALONE:
        others = [f for f in order[1:] if sel.eigen_joint(f) != sel.eigen_joint(order[0])]
        if others:
            forms.append(others[0])
    return forms, [float(scores[f]) for f in forms]


# a few distinct values so that ties are common; below MIN_SCORE, between it and ALONE, above, and NaN
_VALUES = st.sampled_from([0.0, 1e-9, 1e-6, 3e-4, 3e-4, 5e-3, 0.02, 0.02, 0.3, 0.9, math.nan])


@settings(max_examples=400, deadline=None)
@given(pairs=st.integers(1, 5), data=st.data())
def test_lazy_best_first_search_chooses_what_scoring_everything_chooses(pairs, data):
    table = np.array(data.draw(st.lists(st.lists(_VALUES, min_size=pairs, max_size=pairs), min_size=12, max_size=12)))
    calls = []

    def score(G, form, s, v):  # type: ignore[no-untyped-def]
        calls.append((form, v))
        return float(table[form, v])

    real = sel._score
    sel._score = score
    try:
        search = sel._Search(None, [(p, None) for p in range(pairs)])
        first, best = search.best(list(range(12)))
        if first < 0:
            got = ([], [])
        elif best >= sel.ALONE:
            got = ([first], [best])
        else:
            second, other = search.best([f for f in range(12) if sel.eigen_joint(f) != sel.eigen_joint(first)])
            got = ([first], [best]) if second < 0 else ([first, second], [best, other])
    finally:
        sel._score = real
    forms, scores = _exhaustive(table)
    assert got[0] == forms
    assert np.array_equal(got[1], scores)
    assert len(calls) == len(set(calls)), "a pair was scored twice for one form"
