"""GE01 geometry-size-not-positive."""

from __future__ import annotations

from collections.abc import Iterator

from ...model import Box, Capsule, Cylinder, Sphere
from ..rule import CheckContext, Finding, Rule
from ._util import iter_shapes, num, q, span_of
from ._version import urdf_version

__all__ = ["GeometrySizeNotPositive"]


class GeometrySizeNotPositive(Rule):
    """A box, cylinder, sphere or capsule with a size, radius or length that is zero or negative.

    Why: a solid of no (or negative) extent has no volume to draw or collide with; collision
    checkers (FCL, Bullet, MuJoCo) reject it or produce NaN contacts, and inertia computed from
    it is zero or negative. A negative size is an error in every URDF version. A zero size is an
    error from URDF 1.2, where urdfdom 6 refuses the geometry ("must be positive finite values"),
    and a warning below: urdfdom loads it there, and real files use it on purpose (Drake-ready
    files give feet radius-0 collision spheres as point contacts, simulator data radius-0 visual
    markers), though most collision checkers do not. (Non-finite sizes are SC06's findings:
    robokin does not read nan or inf.)

    Fails:
        <collision><geometry><box size="0.1 0 0.3"/></geometry></collision>

    Passes:
        <collision><geometry><box size="0.1 0.02 0.3"/></geometry></collision>

    Fix: none: the size that was meant is not in the file (a negative size is not surely a lost
    sign).

    Options: none
    """

    code = "GE01"
    name = "geometry-size-not-positive"
    severity = "error"

    def check(self, ctx: CheckContext) -> Iterator[Finding]:
        if ctx.robot is None:
            return
        version = urdf_version(ctx.robot)
        strict = version is not None and version >= (1, 2)
        for link, kind, item, shape in iter_shapes(ctx.robot):
            where = f"link {q(link.name)} {kind}"
            if isinstance(shape, Box) and shape.size is not None and any(s <= 0 for s in shape.size):
                size = " ".join(num(s) for s in shape.size)
                yield Finding(f"{where}: box size ({size}) m has a side that is not positive", span_of(shape, item),
                              severity=_severity(min(shape.size), strict))
            elif isinstance(shape, (Cylinder, Capsule, Sphere)):
                what = type(shape).__name__.lower()
                for attr in ("radius",) if isinstance(shape, Sphere) else ("radius", "length"):
                    v = getattr(shape, attr)
                    if v is not None and v <= 0:
                        yield Finding(f"{where}: {what} {attr} {num(v)} m is not positive", span_of(shape, item),
                                      severity=_severity(v, strict))


def _severity(smallest: float, strict: bool) -> str:
    """Negative: an error. Zero: an error from URDF 1.2 (urdfdom refuses it), a warning below."""
    return "error" if smallest < 0 or strict else "warning"
