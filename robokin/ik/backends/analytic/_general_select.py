"""Which of the general 6R solver's 12 formulations (see :mod:`._general_equations`) suit a chain's geometry.

Parallel and meeting axes make some formulations degenerate (the 8 products of the right side's two
joints become dependent, so the elimination leaves fewer than 6 equations), and others ill-conditioned
(two solutions nearly share the eigenvalue joint's angle). Each formulation is scored on targets made by
FK of fixed random configurations: the smallest of the elimination's pivot ratio (relative to the largest
coefficient), the size of the 6 eliminated equations (not rounding) and the gap of Sigma's second-smallest
singular value at the true angle (how clearly its null space is one vector); a formulation whose Sigma is
singular at every angle (a singular pencil: no roots to find) scores 0. The best
formulation is used, with the best one on another eigenvalue joint as a second where the best scores
below :data:`ALONE`. The score runs the kernel's own steps, interpreted, and the search scores lazily, best
first (see :class:`_Search`): about 0.3 s for a 7R chain's three probes, half the time of scoring every pair.
"""

from __future__ import annotations

import math

import numpy as np

from ...._jit import kernel_module
from ._screws import Screws, fk_screws

__all__ = ["select", "Selection", "MIN_SCORE", "ALONE"]

#: below this score no formulation is trusted: the chain has no closed form here
MIN_SCORE = 1e-7
#: from this score on, one formulation alone (else a second is merged)
ALONE = 1e-2
_SAMPLES = 4
#: offsets [rad] from the true angle where Sigma is checked for being regular, and the smallest singular
#: value (relative to the largest) below which it is not, at both
_AWAY = (1.0, 2.5)
SINGULAR = 1e-10


class Selection:
    """The chosen formulations: ``case`` for the kernel (0: none), their scores, the joints (1-based) whose
    angle is the eigenvalue."""

    def __init__(self, forms: list[int], scores: list[float]) -> None:
        self.forms = forms
        self.scores = scores
        first = forms[0] if forms else -1
        second = forms[1] if len(forms) > 1 else -1
        self.case = 0 if first < 0 else 1 + first + 13 * (second + 1)

    @property
    def eigen_joints(self) -> list[int]:
        return [eigen_joint(f) + 1 for f in self.forms]


def eigen_joint(form: int) -> int:
    """The chain joint (0-based) whose angle formulation ``form`` finds as eigenvalues."""
    j = (form % 6 + 2) % 6
    return 5 - j if form >= 6 else j


def _score(G, form: int, s: Screws, v: np.ndarray) -> float:  # type: ignore[no-untyped-def]
    T = fk_screws(s, v)
    R = tuple(map(tuple, T[:3, :3]))
    p = tuple(T[:3, 3])
    H, C = np.empty((6, 3)), np.empty((6, 3))
    with np.errstate(all="ignore"):
        RM, pM = G._working(form, s.h, s.c, s.T_zero, R, p, H, C)
        L = max(float(np.max(np.linalg.norm(C - C[2], axis=1))), 1e-3)
        A = np.empty((14, 35))
        G._coefficients(H, C, RM, pM, L, A)
        size = float(np.max(np.abs(A)))
        ratio = G._eliminate(A)
        if not ratio > 0:
            return 0.0
        S = np.empty((12, 12))
        t = float(v[eigen_joint(form)])
        G._sigma(A, t, S)
        sv = np.linalg.svd(S, compute_uv=False)
        # away from the true angle Sigma must be regular: det Sigma vanishing for every t_2 (a singular pencil,
        # a monomial absent from all 6 equations, say) leaves a null vector at every angle and no roots
        regular = 0.0
        for dt in _AWAY:
            G._sigma(A, t + dt, S)
            other = np.linalg.svd(S, compute_uv=False)
            if np.all(np.isfinite(other)) and other[0] > 0:
                regular = max(regular, float(other[11] / other[0]))
    if not np.all(np.isfinite(sv)) or sv[0] == 0 or regular < SINGULAR:
        return 0.0
    # sv[0] / size: the eliminated equations are not rounding (where the 8 products of the right side take
    # all the equations' content, Sigma is noise whose singular values still look well spread)
    return float(min(ratio, sv[10] / sv[0], sv[0] / size))


class _Search:
    """Each formulation's worst score over the (configuration, geometry) pairs, found lazily: best first.

    A formulation's running minimum bounds its worst score from above, so the formulation with the highest
    bound is scored on its next pair, until the one with the highest bound has been scored on every pair:
    that is the best, exactly as if every formulation had been scored on every pair (the first of equals
    by number, as a stable sort gives). A formulation scoring below MIN_SCORE is degenerate and out."""

    def __init__(self, G, pairs: list) -> None:  # type: ignore[no-untyped-def]
        self.G, self.pairs = G, pairs
        self.bound = [math.inf] * 12
        self.scored = [0] * 12

    def best(self, forms: list[int]) -> tuple[int, float]:
        """(form, worst score): the best of ``forms``, or (-1, 0) if none reaches MIN_SCORE."""
        while True:
            live = [f for f in forms if self.bound[f] >= MIN_SCORE]
            if not live:
                return -1, 0.0
            f = max(live, key=lambda g: (self.bound[g], -g))
            if self.scored[f] == len(self.pairs):
                return f, self.bound[f]
            v, s = self.pairs[self.scored[f]]
            self.bound[f] = min(self.bound[f], _score(self.G, f, s, v))
            self.scored[f] += 1


def select(geometries: list[Screws]) -> Selection:
    """The formulations for chains of these geometries (a 6R chain, or the 6R remainders of a 7R chain at a
    few values of its free joint): scored on each, the worst score counting."""
    G = kernel_module("robokin.ik.backends.analytic._general_equations", compiled=False)
    rng = np.random.default_rng(21)
    configs = rng.uniform(-math.pi, math.pi, (_SAMPLES, 6))
    search = _Search(G, [(v, s) for v in configs for s in geometries])
    first, score = search.best(list(range(12)))
    if first < 0:
        return Selection([], [])
    if score >= ALONE:
        return Selection([first], [score])
    second, other = search.best([f for f in range(12) if eigen_joint(f) != eigen_joint(first)])
    if second < 0:
        return Selection([first], [score])
    return Selection([first, second], [score, other])
