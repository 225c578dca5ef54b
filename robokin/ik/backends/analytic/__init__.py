"""The ``analytic`` IK backend: closed forms detected from the chain's geometry.

- :mod:`._screws`: the canonical form, the chain as lines (any URDF, DH table, base, tool, signs).
- :mod:`.detect`: which family applies (planar, spherical wrist, three parallel axes, free joint).
- :mod:`._subproblems`, :mod:`._planar`, :mod:`._pieper`, :mod:`._parallel`: the compiled closed forms.
- :mod:`._kernel`: the compiled batch over targets; :mod:`.backend`: the Backend.

Importing this package imports neither numba nor the kernels; ``describe`` is cheap.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from .backend import DEFAULT_FREE_STEP, AnalyticBackend
from .detect import TOLERANCE, Analysis, Family, analyse

if TYPE_CHECKING:
    from ....kinematics.chain import Chain

__all__ = ["AnalyticBackend", "analyse", "describe", "Analysis", "Family", "TOLERANCE", "DEFAULT_FREE_STEP"]


def describe(chain: Chain) -> dict:
    """Whether the chain has a closed form here, for ``robokin info``: ``{"family": name or None,
    "detail": the geometry or the reason there is none, "free_joint": name or None, "tolerance": TOLERANCE}``;
    a 3R chain without a closed form for its pose but one for its tip's position says ``position only: ...``."""
    a = analyse(chain)
    fam = a.family
    if fam is None:
        position = analyse(chain, position_only=True).family if chain.n == 3 else None
        if position is None:
            return {"family": None, "detail": a.reason, "free_joint": None, "tolerance": TOLERANCE}
        # a leg: the foot's position has a closed form, its pose has not
        return {"family": position.name, "detail": f"position only: {position.summary}", "free_joint": None,
                "tolerance": TOLERANCE}
    return {"family": fam.name, "detail": fam.summary,
            "free_joint": chain.joints[fam.free] if fam.free >= 0 else None, "tolerance": TOLERANCE}
