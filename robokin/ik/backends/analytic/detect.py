"""Which closed form a chain admits, read from its geometry (never from a robot's name).

The chain is reduced to lines (:mod:`._screws`); then, with the tolerance :data:`TOLERANCE`
(|h_a x h_b| for parallel axes, the distance between lines [m] for axes that meet):

- **planar**: 2 or 3 parallel axes (2R: position and, where the tip allows, the angle in the plane;
  3R: position and the angle in the plane);
- **spherical wrist** (Pieper): 6 axes, the last three (or, by reversing the chain, the first three)
  meet in one point, and the three positioning axes have a pair that meets or is parallel;
- **three parallel axes** (UR-type): 6 axes, axes 2, 3, 4 parallel and axes 5, 6 meeting (or, reversed,
  axes 3, 4, 5 parallel and axes 1, 2 meeting);
- **general 6R**: any other 6 axes, by Raghavan and Roth's degree-16 elimination (:mod:`._general`), where
  one of its formulations is well-posed for the geometry (:mod:`._general_select`);
- **3R position** (legs): 3 axes placing the tip, two of them meeting or parallel (hip abduction, hip
  flexion, knee: axes 2, 3 parallel), solved as the positioning arm of the spherical wrist with the tip
  as the wrist centre (up to 4 solutions); three axes meeting in a point leave a continuum (none);
- **free joint**: one axis more than one of the above (a 7-DOF arm such as an iiwa or a PA10, a planar
  4R; a planar 3R asked for a position only): freezing one joint leaves one of the families for every
  value of that joint. The frozen joint is the user's (``free_joint``) or the one nearest the middle of
  the chain whose freezing qualifies.

Every motion must be a rotation driven by its own variable (no prismatic joint, no two motions on one
variable). The result is cached per chain.
"""

from __future__ import annotations

import weakref
from typing import TYPE_CHECKING

import numpy as np

from ._screws import Screws, fixed_screws, reversed_screws, screws_of
from .family import GENERAL6R, LEG3, PARALLEL, PIEPER, PIEPER_CASES, PLANAR2, PLANAR3, Analysis, Family

if TYPE_CHECKING:
    from ....kinematics.chain import Chain

__all__ = ["TOLERANCE", "Family", "Analysis", "analyse", "PLANAR2", "PLANAR3", "PIEPER", "PARALLEL", "GENERAL6R",
           "LEG3"]

#: geometric tolerance: |h_a x h_b| [1] below it: parallel axes; distance [m] below it: axes meet
TOLERANCE = 1e-6
#: deviations from meeting or parallel lines below this [m, 1] are rounding: the closed form is exact
EXACT = 1e-12
_PROBES = (0.3, 1.9, -2.6)   # values a free joint is frozen at to see whether a family holds for all


class _Geometry:
    """Line relations of one set of screws, at TOLERANCE; ``worst`` is the largest deviation from an exact
    relation that was accepted (0 for exactly parallel or meeting lines, up to TOLERANCE)."""

    def __init__(self, s: Screws) -> None:
        self.s = s
        self.worst = 0.0

    def _accept(self, deviation: float) -> bool:
        if deviation <= TOLERANCE:
            self.worst = max(self.worst, deviation)
            return True
        return False

    def parallel(self, a: int, b: int) -> bool:
        return self._accept(float(np.linalg.norm(np.cross(self.s.h[a], self.s.h[b]))))

    def distance_to_line(self, x: np.ndarray, a: int) -> float:
        d = x - self.s.c[a]
        return float(np.linalg.norm(d - (d @ self.s.h[a]) * self.s.h[a]))

    def coincident(self, a: int, b: int) -> bool:
        return (float(np.linalg.norm(np.cross(self.s.h[a], self.s.h[b]))) <= TOLERANCE
                and self.distance_to_line(self.s.c[b], a) <= TOLERANCE)

    def point(self, axes: tuple[int, ...]) -> np.ndarray:
        """The least-squares meeting point of the lines (not all parallel)."""
        A, y = np.zeros((3, 3)), np.zeros(3)
        for a in axes:
            P = np.eye(3) - np.outer(self.s.h[a], self.s.h[a])
            A += P
            y += P @ self.s.c[a]
        return np.linalg.lstsq(A, y, rcond=None)[0]

    def meet(self, *axes: int) -> bool:
        """The lines pass through one point, each non-parallel to the next (so the point is unique)."""
        if any(self.parallel(a, b) for a, b in zip(axes[:-1], axes[1:])):
            return False
        x = self.point(axes)
        return self._accept(max(self.distance_to_line(x, a) for a in axes))


def _planar(s: Screws) -> tuple[int, int, str, float] | str:
    g = _Geometry(s)
    n = s.E
    if not all(g.parallel(0, k) for k in range(1, n)):
        return "the axes are not all parallel"
    if any(g.coincident(k, k + 1) for k in range(n - 1)):
        return "two consecutive parallel axes coincide"
    if n == 2 and g.distance_to_line(s.T_zero[:3, 3], 1) <= TOLERANCE:
        return "the tip lies on the last axis, so its position does not depend on the last joint"
    code = PLANAR2 if n == 2 else PLANAR3
    return code, 0, f"planar {n}R: axes {', '.join(str(k + 1) for k in range(n))} parallel", g.worst


def _arm_case(g: _Geometry, W: np.ndarray) -> int:
    """Which pair of the positioning axes 1, 2, 3 meets or is parallel so that the point W is placed by
    subproblems (PIEPER_CASES), or 0."""
    if g.meet(0, 1):
        O = g.point((0, 1))
        if g.distance_to_line(O, 2) > TOLERANCE and g.distance_to_line(W, 2) > TOLERANCE:
            return 1
    if g.meet(1, 2):
        O = g.point((1, 2))
        if g.distance_to_line(O, 0) > TOLERANCE and np.linalg.norm(W - O) > TOLERANCE:
            return 2
    if g.parallel(1, 2) and not g.coincident(1, 2) and not g.parallel(0, 1) \
            and g.distance_to_line(W, 2) > TOLERANCE:
        return 3
    if g.parallel(0, 1) and not g.coincident(0, 1) and not g.parallel(0, 2):
        return 4
    return 0


def _pieper_end(s: Screws) -> tuple[int, int, str, float] | str:
    g = _Geometry(s)
    if not g.meet(3, 4, 5):
        return "axes 4, 5, 6 do not meet in a point"
    case = _arm_case(g, g.point((3, 4, 5)))
    if not case:
        return ("axes 4, 5, 6 meet in a point, but the positioning axes 1, 2, 3 have no pair that meets or is "
                "parallel (the general Pieper case, a quartic, is not implemented)")
    return PIEPER, case, f"spherical wrist: axes 4, 5, 6 meet in a point; {PIEPER_CASES[case]}", g.worst


def _leg(s: Screws) -> tuple[int, int, str, float] | str:
    """A 3R chain placing its tip (a foot): two of its axes meet or are parallel."""
    g = _Geometry(s)
    if g.meet(0, 1, 2):
        return ("axes 1, 2, 3 meet in a point: the tip moves on a sphere around it, with a continuum of "
                "solutions for each position")
    case = _arm_case(g, s.T_zero[:3, 3])
    if not case:
        return "no two of the axes meet or are parallel with the tip off the third axis"
    return LEG3, case, f"3R position (leg): {PIEPER_CASES[case]}", g.worst


def _parallel_end(s: Screws) -> tuple[int, int, str, float] | str:
    g = _Geometry(s)
    if not (g.parallel(1, 2) and g.parallel(2, 3)):
        return "axes 2, 3, 4 are not parallel"
    if g.coincident(1, 2) or g.coincident(2, 3):
        return "two of the parallel axes 2, 3, 4 coincide"
    if not g.meet(4, 5):
        return "axes 2, 3, 4 are parallel but axes 5 and 6 do not meet"
    if g.parallel(0, 1) or g.parallel(1, 4):
        return "axes 2, 3, 4 are parallel, but so is axis 1 or axis 5"
    return PARALLEL, 0, "three parallel axes: axes 2, 3, 4 parallel, axes 5, 6 meet", g.worst


def _renumber(text: str, mapping) -> str:  # type: ignore[no-untyped-def]
    """Axis numbers in ``text`` mapped by ``mapping`` (1-based -> 1-based), each list sorted."""
    import re

    def one_list(m: re.Match) -> str:
        numbers = sorted(mapping(int(k)) for k in re.findall(r"\d+", m.group()))
        return ", ".join(str(k) for k in numbers)

    return re.sub(r"\d+(?:, \d+)*", one_list, text)


def _six(s: Screws) -> tuple[Family | None, list[str]]:
    reasons = []
    for check in (_pieper_end, _parallel_end):
        for rev in (False, True):
            got = check(reversed_screws(s) if rev else s)
            if isinstance(got, tuple):
                code, case, text, worst = got
                if rev:
                    name, _, detail = text.partition(": ")
                    name = "spherical shoulder" if code == PIEPER else name
                    text = f"{name}: {_renumber(detail, lambda k: s.E + 1 - k)}"
                return Family(code, case, rev, -1, text, worst <= EXACT), []
            if not rev:
                reasons.append(got)
    return None, reasons


def _planar_axes(s: Screws) -> bool:
    g = _Geometry(s)
    return all(g.parallel(0, k) for k in range(1, s.E))


def _general(geometries: list[Screws]) -> tuple[Family | None, str]:
    """The general 6R family for chains of these geometries (one, or the probes of a free joint)."""
    from ._general_select import select

    sel = select(geometries)
    if sel.case == 0:
        return None, ("no formulation of the general 6R elimination is well-posed for this geometry (the "
                      "products of every pair of joints it eliminates are dependent)")
    joints = " and ".join(str(k) for k in sel.eigen_joints)
    return Family(GENERAL6R, sel.case, False, -1,
                  f"general 6R (at most 16 solutions): degree-16 elimination, eigenvalues of joint {joints}",
                  exact=False), ""


def _direct(s: Screws, position_only: bool, general: bool = True) -> tuple[Family | None, str]:
    n = s.E
    if n == 3 and position_only:
        got = _leg(s)
        if isinstance(got, tuple):
            code, case, text, worst = got
            return Family(code, case, False, -1, text, worst <= EXACT), ""
        if not _planar_axes(s):
            return None, f"a 3R chain has a closed form for a position when two axes meet or are parallel: {got}"
    if n in (2, 3) and not (position_only and n == 3):
        got = _planar(s)
        if isinstance(got, str):
            return None, f"a {n}R chain has a closed form here only when planar: {got}"
        code, case, text, worst = got
        return Family(code, case, False, -1, text, worst <= EXACT), ""
    if n == 6 and not position_only:
        fam, reasons = _six(s)
        if fam is not None:
            return fam, ""
        why = ("no three consecutive axes meet in a point or are parallel in a form solved here ("
               + "; ".join(reasons) + ")")
        if not general:
            return None, why
        fam, reason = _general([s])
        return fam, (f"{why}; {reason}" if fam is None else "")
    return None, ""


def self_motion_shares(s: Screws, lower: np.ndarray, upper: np.ndarray, position_only: bool,
                       samples: int = 32) -> np.ndarray:
    """How much each joint moves along the self-motion of a redundant chain, shape (E,): the mean of
    |n_j| over random configurations within the bounds (motion values [rad]), n the unit null vector of
    the tip's Jacobian (6 x E, or 3 x E for a position). A joint that barely moves along it is a poor
    free joint, since most of its sweep has no solution (the elbow of an S-R-S arm does not move at all)."""
    from ._screws import screw_matrix

    rng = np.random.default_rng(0)
    lo = np.where(np.isfinite(lower), lower, -np.pi)
    hi = np.where(np.isfinite(upper), upper, np.pi)
    total = np.zeros(s.E)
    for _ in range(samples):
        v = rng.uniform(lo, hi)
        T = np.eye(4)
        h, c = np.empty((s.E, 3)), np.empty((s.E, 3))
        for e in range(s.E):
            h[e] = T[:3, :3] @ s.h[e]
            c[e] = T[:3, :3] @ s.c[e] + T[:3, 3]
            T = T @ screw_matrix(s.h[e], s.c[e], float(v[e]))
        if position_only:
            J = np.cross(h, (T @ s.T_zero)[:3, 3] - c).T
        else:
            J = np.vstack([h.T, np.cross(c, h).T])
        total += np.abs(np.linalg.svd(J)[2][-1])
    return total / samples


def _motion_bounds(chain: Chain) -> tuple[np.ndarray, np.ndarray]:
    """Bounds of each motion's value v = mult x + off [rad], shape (E,) each."""
    a = chain.mult * chain.lower[chain.var] + chain.off
    b = chain.mult * chain.upper[chain.var] + chain.off
    return np.fmin(a, b), np.fmax(a, b)


def _with_free(s: Screws, position_only: bool, free: int | None, lower: np.ndarray,
               upper: np.ndarray) -> tuple[Family | None, str]:
    n = s.E
    order = [free] if free is not None else list(range(n))
    last = ""
    qualifying: list[tuple[int, Family]] = []
    probes: dict[int, list[Family]] = {}
    for j in order:   # the special families first: they are exact and faster
        found = []
        for t in _PROBES:
            fam, why = _direct(fixed_screws(s, j, t), position_only, general=False)
            found.append(fam)
            last = why or last
        first = found[0]
        if first is not None and all(f is not None and (f.code, f.case, f.reversed) ==
                                     (first.code, first.case, first.reversed) for f in found):
            qualifying.append((j, first))
            probes[j] = found  # type: ignore[assignment]
    general = not qualifying and n == 7 and not position_only
    if general:   # any 6R remainder: the general elimination, for the joint that moves most
        qualifying = [(j, Family(GENERAL6R, 0, False, -1, "")) for j in order]
    if not qualifying:
        if free is not None:
            return None, f"freezing joint {free + 1} does not leave a chain with a closed form ({last})"
        return None, f"no joint whose freezing leaves a chain with a closed form ({last})"
    if len(qualifying) > 1:
        share = self_motion_shares(s, lower, upper, position_only)
        qualifying.sort(key=lambda item: (-round(float(share[item[0]]), 3), abs(item[0] - (n - 1) / 2)))
    j, first = qualifying[0]
    if general:
        got, why = _general([fixed_screws(s, j, t) for t in _PROBES])
        if got is None:
            return None, f"freezing joint {j + 1} leaves a 6R chain, but {why}"
        first = got
        probes[j] = [got]
    name, _, detail = first.summary.partition(": ")
    detail = _renumber(detail, lambda k: k + (k > j))
    summary = f"{name} with joint {j + 1} free: {detail}, at every value of joint {j + 1}"
    if len(qualifying) > 1 and not general:
        others = ", ".join(str(k + 1) for k in sorted(k for k, _ in qualifying[1:]))
        summary += f" (could be free instead: {others})"
    exact = all(f.exact for f in probes[j])
    return Family(first.code, first.case, first.reversed, j, summary, exact), ""


def classify(s: Screws, position_only: bool = False, free: int | None = None, lower: np.ndarray | None = None,
             upper: np.ndarray | None = None) -> tuple[Family | None, str]:
    """The family of a chain of rotations, or (None, the reason); ``free`` names the free joint
    (motion index) instead of choosing it."""
    n = s.E
    # a free joint over a planar 2R places a position only where all three axes are parallel (a planar 3R):
    # otherwise the sweep would almost never put the target in the plane (a false "no solution")
    with_free = (n in (4, 7) and not position_only) or (n == 3 and position_only and _planar_axes(s))
    if free is not None:
        if not with_free:
            return None, (f"a free joint needs one joint more than a family solved here (planar 3R + 1, 6R + 1, or "
                          f"planar 2R + 1 for a position); this chain has {n}")
        return _with_free(s, position_only, free, *_bounds(s, lower, upper))
    fam, why = _direct(s, position_only)
    if fam is not None:
        return fam, ""
    if with_free:
        return _with_free(s, position_only, None, *_bounds(s, lower, upper))
    if why:
        return None, why
    if position_only:
        return None, "position-only targets have a closed form here for planar 2R (and 3R with a free joint)"
    return None, (f"the chain has {n} joints: the closed forms here are for planar 2R and 3R, 6R, and those with "
                  "one joint more, which is then free")


def _bounds(s: Screws, lower: np.ndarray | None, upper: np.ndarray | None) -> tuple[np.ndarray, np.ndarray]:
    return (np.full(s.E, -np.pi) if lower is None else lower), (np.full(s.E, np.pi) if upper is None else upper)


_CACHE: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def _revolute_reason(chain: Chain) -> str | None:
    if chain.n == 0:
        return "the chain has no joint variable"
    for e, kind in enumerate(chain.kind):
        if kind != 0:
            return f"joint {chain.joints[e]!r} is not a rotation: the closed forms here are for revolute chains"
    if len(chain.kind) != chain.n or len(set(chain.var.tolist())) != chain.n:
        shared = [chain.joints[e] for e in range(len(chain.kind))
                  if list(chain.var).count(chain.var[e]) > 1]
        return (f"joints {', '.join(map(repr, shared))} move with one variable (mimic): the closed forms need one "
                "variable per joint")
    if np.any(chain.mult == 0):
        return "a joint of the chain has multiplier 0"
    return None


def analyse(chain: Chain, position_only: bool = False, free: int | None = None) -> Analysis:
    """The closed form for ``chain`` (cached per chain object), or why there is none."""
    per_chain = _CACHE.setdefault(chain, {})
    key = (position_only, free)
    got = per_chain.get(key)
    if got is None:
        reason = _revolute_reason(chain)
        if reason is not None:
            got = Analysis(None, reason, None)
        else:
            s = screws_of(chain)
            fam, why = classify(s, position_only, free, *_motion_bounds(chain))
            got = Analysis(fam, None if fam is not None else why, s)
        per_chain[key] = got
    return got
