"""``--check``: robokin's findings on the robot, each tied to the link or joint it names.

A finding's ``element`` path (``link[@name='base']/inertial``, ``joint[@name='j1']/limit``) says
what it is about. A link is coloured by the worst finding on it or on the joint that carries it
(errors red, warnings orange, infos left alone); a joint's axis arrow is coloured and shown.
"""

from __future__ import annotations

import os
import re
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from ..checks import Diagnostic
    from ..model import Robot

__all__ = ["Placed", "place_findings", "link_tints", "run_check", "SEVERITY_COLORS"]

SEVERITY_COLORS = {"error": (220, 30, 30), "warning": (245, 150, 20)}
_RANK = {"error": 2, "warning": 1, "info": 0}
_ELEMENT = re.compile(r"""^(link|joint)\[@name=(['"])(.*?)\2\]""")


@dataclass(frozen=True)
class Placed:
    """A finding and where it sits on the robot.

    Attributes:
        diagnostic: the finding.
        kind: ``"link"``, ``"joint"`` or None (about the file, or an element of neither).
        name: the link or joint name, or None.
        link: the link to select and colour: the link itself, or the joint's child (None when it
            is not a link of the tree).
    """

    diagnostic: Diagnostic
    kind: str | None
    name: str | None
    link: str | None


def run_check(path: str, package_paths: Sequence[str | os.PathLike[str]] = (),
              xacro_args: Mapping[str, str] | None = None) -> list[Diagnostic]:
    """``robokin check`` of one file, its configuration found as the command finds it."""
    from ..checks import check

    return list(check(path, package_paths=package_paths, xacro_args=xacro_args))


def place_findings(robot: Robot, diagnostics: Sequence[Diagnostic]) -> list[Placed]:
    """Each finding with the link or joint its element names, worst first."""
    links = set(robot.compiled.link_names)
    out = []
    for d in diagnostics:
        m = _ELEMENT.match(d.element or "")
        kind, name, link = (m.group(1), m.group(3), None) if m else (None, None, None)
        if kind == "link" and name in links:
            link = name
        elif kind == "joint" and name is not None and robot.has_joint(name):
            child = robot.joint(name).child
            link = child if child in links else None
        out.append(Placed(d, kind, name, link))
    out.sort(key=lambda p: (-_RANK.get(p.diagnostic.severity, 0), p.diagnostic.line, p.diagnostic.code))
    return out


def link_tints(placed: Sequence[Placed]) -> dict[str, tuple[int, int, int]]:
    """Link -> the colour of the worst error or warning on it (or on the joint that carries it)."""
    worst: dict[str, str] = {}
    for p in placed:
        severity = p.diagnostic.severity
        if p.link is None or severity not in SEVERITY_COLORS:
            continue
        if _RANK[severity] > _RANK.get(worst.get(p.link, "info"), 0):
            worst[p.link] = severity
    return {link: SEVERITY_COLORS[s] for link, s in worst.items()}


def joint_tints(placed: Sequence[Placed]) -> dict[str, tuple[int, int, int]]:
    """The same for joints, keyed by the joint's child link (where its axis arrow hangs)."""
    return link_tints([p for p in placed if p.kind == "joint"])
