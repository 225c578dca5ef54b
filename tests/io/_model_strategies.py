"""Hypothesis strategies for robot models that the URDF writer must round-trip exactly.

Every generated field is something the reader can produce: finite floats, names made of
characters XML can carry (including ones that need escaping), extra attributes whose names do
not collide with modeled ones, and verbatim elements in the canonical form the reader keeps
(serialized by lxml, as the reader does).
"""

from __future__ import annotations

from hypothesis import strategies as st
from lxml import etree

from robokin.model import (
    Box,
    Calibration,
    Collision,
    Cylinder,
    Dynamics,
    Geometry,
    Inertia,
    Inertial,
    Joint,
    JointLimit,
    Link,
    Material,
    Mesh,
    Mimic,
    Pose,
    RawElement,
    Robot,
    SafetyController,
    Sphere,
    Visual,
)

__all__ = ["robots"]

floats = st.floats(allow_nan=False, allow_infinity=False)
#: Text XML can carry in an attribute: no control characters (tab, newline, CR allowed), no
#: surrogates or non-characters. Includes &, <, >, quotes and non-ASCII on purpose.
names = st.text(st.characters(codec="utf-8", exclude_categories=("Cc", "Cs", "Cn"))
                | st.sampled_from("\t\n\r&<>\"'"), max_size=12)
xml_names = st.from_regex(r"\A[a-z][a-z0-9_]{0,7}\Z")


def _opt(strategy: st.SearchStrategy) -> st.SearchStrategy:
    return st.none() | strategy


def _vec(n: int) -> st.SearchStrategy:
    return st.tuples(*[floats] * n)


extra_attrs = st.lists(st.tuples(xml_names.map(lambda s: "x_" + s), names), max_size=2,
                       unique_by=lambda kv: kv[0]).map(tuple)


@st.composite
def raw_elements(draw: st.DrawFn, forbidden: tuple[str, ...] = ()) -> RawElement:
    """An element kept verbatim, in lxml's serialization (what the reader stores)."""
    tag = draw(xml_names.filter(lambda t: t not in forbidden).map(lambda t: "u_" + t))
    el = etree.Element(tag)
    for key, value in draw(extra_attrs):
        el.set(key, value.replace("\r", " "))
    child_text = draw(st.none() | st.text(st.characters(codec="utf-8", exclude_categories=("Cc", "Cs", "Cn")),
                                           min_size=1, max_size=8))
    if child_text is not None:
        etree.SubElement(el, "v").text = child_text
    return RawElement(tag, etree.tostring(el, encoding="unicode"))


def _extra(max_size: int = 1) -> st.SearchStrategy:
    return st.lists(raw_elements(), max_size=max_size).map(tuple)


def _element(cls: type, **fields: st.SearchStrategy) -> st.SearchStrategy:
    return st.builds(cls, extra_attrs=extra_attrs, extra=_extra(), **fields)


poses = _element(Pose, xyz=_opt(_vec(3)), rpy=_opt(_vec(3)), quat_xyzw=_opt(_vec(4)))
shapes = st.one_of(
    _element(Box, size=_opt(_vec(3))),
    _element(Cylinder, radius=_opt(floats), length=_opt(floats)),
    _element(Sphere, radius=_opt(floats)),
    _element(Mesh, filename=_opt(names), scale=_opt(_vec(3))),
)
geometries = _element(Geometry, shapes=st.lists(shapes, max_size=2).map(tuple))
# a material's own extras; color/ and texture/ keep oddities of its value elements
materials = st.builds(
    Material, name=_opt(names), color=_opt(_vec(4)), texture=_opt(names), extra=_extra(),
    extra_attrs=st.tuples(extra_attrs, st.lists(st.tuples(st.just("color/x_c"), names), max_size=1)
                          ).map(lambda t: t[0] + tuple(t[1])),
)
inertias = _element(Inertia, ixx=_opt(floats), ixy=_opt(floats), ixz=_opt(floats),
                    iyy=_opt(floats), iyz=_opt(floats), izz=_opt(floats))
inertials = st.builds(Inertial, origin=_opt(poses), mass=_opt(floats), inertia=_opt(inertias),
                      extra_attrs=extra_attrs, extra=_extra())
visuals = _element(Visual, name=_opt(names), origin=_opt(poses), geometry=_opt(geometries),
                   material=_opt(materials))
collisions = _element(Collision, name=_opt(names), origin=_opt(poses), geometry=_opt(geometries))
links = _element(Link, name=_opt(names), inertial=_opt(inertials),
                 visuals=st.lists(visuals, max_size=2).map(tuple),
                 collisions=st.lists(collisions, max_size=2).map(tuple))
joint_types = st.sampled_from(["revolute", "continuous", "prismatic", "fixed", "floating", "planar",
                               "weird"]) | names
joints = st.builds(
    Joint, name=_opt(names), type=_opt(joint_types), parent=_opt(names), child=_opt(names),
    origin=_opt(poses), axis=_opt(_vec(3)),
    limit=_opt(_element(JointLimit, lower=_opt(floats), upper=_opt(floats), effort=_opt(floats),
                        velocity=_opt(floats))),
    dynamics=_opt(_element(Dynamics, damping=_opt(floats), friction=_opt(floats))),
    calibration=_opt(_element(Calibration, rising=_opt(floats), falling=_opt(floats),
                              reference_position=_opt(floats))),
    mimic=_opt(_element(Mimic, joint=_opt(names), multiplier=_opt(floats), offset=_opt(floats))),
    safety_controller=_opt(_element(SafetyController, soft_lower_limit=_opt(floats),
                                    soft_upper_limit=_opt(floats), k_position=_opt(floats),
                                    k_velocity=_opt(floats))),
    extra_attrs=extra_attrs, extra=_extra(),
)
robots = st.builds(
    Robot, name=_opt(names), version=_opt(st.sampled_from(["1.0", "1.1"])),
    links=st.lists(links, max_size=3).map(tuple), joints=st.lists(joints, max_size=3).map(tuple),
    materials=st.lists(materials, max_size=2).map(tuple),
    other=st.lists(raw_elements(forbidden=("link", "joint", "material")), max_size=2).map(tuple),
    extra_attrs=extra_attrs,
)
