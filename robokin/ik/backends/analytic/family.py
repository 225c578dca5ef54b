"""What the analytic backend's detection says of a chain: the closed-form family that applies
(:class:`Family`, with the kernels' family codes) or the reason none does (:class:`Analysis`)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from ._screws import Screws

__all__ = ["Family", "Analysis", "PLANAR2", "PLANAR3", "PIEPER", "PARALLEL", "GENERAL6R", "LEG3", "PIEPER_CASES"]

#: family codes of the compiled kernels
PLANAR2, PLANAR3, PIEPER, PARALLEL, GENERAL6R, LEG3 = 1, 2, 3, 4, 5, 6
#: positional cases of the spherical-wrist family (1-based axis numbers of the canonical chain)
PIEPER_CASES = {1: "axes 1, 2 meet", 2: "axes 2, 3 meet", 3: "axes 2, 3 parallel", 4: "axes 1, 2 parallel"}
_BASE_SOLUTIONS = {PLANAR2: 2, PLANAR3: 2, PIEPER: 8, PARALLEL: 8, GENERAL6R: 16, LEG3: 4}


@dataclass(frozen=True)
class Family:
    """A closed form that applies to a chain.

    Attributes:
        code: PLANAR2, PLANAR3, PIEPER, PARALLEL, GENERAL6R or LEG3.
        case: the positional case of PIEPER and LEG3 (see PIEPER_CASES), the formulations of GENERAL6R (see
            _general_select.Selection.case), else 0.
        reversed: the family holds for the chain tip to base (a spherical shoulder, say).
        free: the motion index of the free joint, or -1.
        summary: one line for people, with 1-based joint numbers of the chain.
        exact: the lines meet or are parallel to rounding (within EXACT), so the closed form is exact as
            computed; otherwise (within TOLERANCE) every solution is checked and polished on the true lines.
    """

    code: int
    case: int
    reversed: bool
    free: int
    summary: str
    exact: bool = True

    @property
    def name(self) -> str:
        return {PLANAR2: "planar 2R", PLANAR3: "planar 3R", PIEPER: "spherical wrist",
                PARALLEL: "three parallel axes", GENERAL6R: "general 6R", LEG3: "3R position"}[self.code] + (
                    " + free joint" if self.free >= 0 else "")

    @property
    def base_solutions(self) -> int:
        """Solutions per value of the free joint, before 2 pi copies."""
        return _BASE_SOLUTIONS[self.code]


@dataclass(frozen=True, eq=False)
class Analysis:
    """What :func:`analyse` found: the family (or None and the reason) and the chain's lines."""

    family: Family | None
    reason: str | None
    screws: Screws | None
