"""The corpus of real published URDFs (see README.md here) and what its tests share.

Files are vendored as published (no meshes), one folder per publisher. ``EXCLUDED`` keeps a file
out of the parametrization only with a written reason; today it is empty. Helpers here read the
files independently of robokin (the standard library's ElementTree, after the two tolerances that
TinyXML2 has and expat lacks), compare two documents element by element, and map robokin's
joint variables onto Pinocchio's configuration.
"""

from __future__ import annotations

import math
import re
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any

CORPUS = Path(__file__).resolve().parent

#: publisher folder -> (publisher, kind of source)
PUBLISHERS = {
    "example-robot-data": ("Gepetto / LAAS-CNRS example-robot-data 6.0.0 (PyPI)",
                           "xacro-generated, from vendors' description packages and CAD exporters"),
    "pybullet_data": ("Bullet Physics, pybullet 3.2.7 (PyPI)", "a simulator's bundled models"),
    "hello-robot-stretch": ("Hello Robot Inc., hello-robot-stretch-urdf 0.1.2 (PyPI)", "a robot vendor's package"),
    "drake-models": ("Toyota Research Institute / RobotLocomotion, drake_models (GitHub)",
                     "Drake-ready URDFs, xmlns:drake declared"),
    "mit-manipulation": ("MIT 6.421, manipulation 2026.10.17 (PyPI)", "Drake-ready URDFs, drake: prefixes undeclared"),
    "mit-underactuated": ("MIT 6.832, underactuated 2026.9.8 (PyPI)", "Drake-ready URDFs, drake: prefixes undeclared"),
}

#: corpus path (relative to this folder) -> why it is not parametrized; nothing is xfailed silently
EXCLUDED: dict[str, str] = {}


def corpus_files() -> list[Path]:
    """Every URDF of the corpus, sorted, less EXCLUDED."""
    return [p for p in sorted(CORPUS.rglob("*.urdf")) if rel(p) not in EXCLUDED]


def rel(path: Path) -> str:
    return path.resolve().relative_to(CORPUS).as_posix()


def publisher_of(path: Path) -> str:
    return rel(path).split("/", 1)[0]


# --- an independent reading ------------------------------------------------------------------

_DECLARATION = re.compile(r"\A\s*<\?xml[^>]*\?>")  # trusted test data: no hostile input here
_PREFIXED = re.compile(r"[<\s]([A-Za-z_][\w.-]*):[A-Za-z_][\w.-]*")
_DECLARED = re.compile(r"xmlns:([A-Za-z_][\w.-]*)\s*=")


def expat_text(path: Path) -> str:
    """The file as text ElementTree (expat) reads: the XML declaration dropped (TinyXML2 ignores
    it; expat refuses a misplaced one or version 0.0) and undeclared prefixes declared on the root
    under a made-up URI (TinyXML2 has no namespaces)."""
    text = path.read_bytes().decode("utf-8", "replace")
    text = _DECLARATION.sub("", text, count=1)
    undeclared = sorted(set(_PREFIXED.findall(text)) - set(_DECLARED.findall(text)) - {"xml", "xmlns"})
    if undeclared:
        decls = "".join(f' xmlns:{p}="urn:corpus:{p}"' for p in undeclared)
        text = re.sub(r"<robot\b", lambda m: "<robot" + decls, text, count=1)
    return text


def expat_root(path: Path) -> ET.Element:
    return ET.fromstring(expat_text(path))


# --- comparing documents ---------------------------------------------------------------------

_NUMBERS = re.compile(r"\s*[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?(\s+[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?)*\s*\Z")


def _value(text: str) -> Any:
    """Attribute values that are numbers compare as numbers: ``"0.50 1"`` == ``"0.5 1.0"``."""
    if _NUMBERS.match(text):
        return tuple(float(t) for t in text.split())
    return text


def _local(tag: str) -> str:
    return tag.rpartition("}")[2]


def canonical(el: ET.Element) -> tuple:
    """An element as comparable data: tag, attributes (numbers as numbers), its text when it has
    no children, and its children as a sorted multiset (the writer may reorder siblings)."""
    attrs = tuple(sorted((k, _value(v)) for k, v in el.attrib.items()))
    children = sorted((canonical(c) for c in el), key=repr)
    text = (el.text or "").strip() if len(el) == 0 else ""
    return (el.tag, attrs, _value(text) if text else "", tuple(children))


def differences(a: ET.Element, b: ET.Element, path: str = "") -> list[str]:
    """Readable differences between two documents (empty when they are equal as canonical data)."""
    here = f"{path}/{_local(a.tag)}" + (f"[@name={a.get('name')!r}]" if a.get("name") else "")
    if canonical(a) == canonical(b):
        return []
    out = []
    if a.tag != b.tag:
        return [f"{here}: tag {a.tag!r} became {b.tag!r}"]
    aa = {k: _value(v) for k, v in a.attrib.items()}
    bb = {k: _value(v) for k, v in b.attrib.items()}
    for k in sorted(set(aa) | set(bb)):
        if aa.get(k) != bb.get(k):
            out.append(f"{here}: attribute {k!r}: {a.get(k)!r} became {b.get(k)!r}")
    ka = sorted(a, key=lambda e: repr(canonical(e)))
    kb = sorted(b, key=lambda e: repr(canonical(e)))
    if len(ka) != len(kb):
        out.append(f"{here}: {len(ka)} children became {len(kb)}")
    else:
        for x, y in zip(ka, kb):
            out.extend(differences(x, y, here))
    return out or [f"{here}: text {(a.text or '').strip()!r} became {(b.text or '').strip()!r}"]


# --- Pinocchio ---------------------------------------------------------------------------------

def joint_table(path: Path) -> dict[str, dict[str, Any]]:
    """name -> {type, lower, upper, mimic} from the independent reading."""
    out: dict[str, dict[str, Any]] = {}
    for el in expat_root(path).findall("joint"):
        limit, mimic = el.find("limit"), el.find("mimic")
        lower = upper = None
        if limit is not None:
            lower, upper = float(limit.get("lower", "0")), float(limit.get("upper", "0"))
        m = None
        if mimic is not None:
            m = (mimic.get("joint", ""), float(mimic.get("multiplier", "1")), float(mimic.get("offset", "0")))
        out[el.get("name", "")] = {"type": el.get("type", ""), "lower": lower, "upper": upper, "mimic": m}
    return out


def pinocchio_q(pin: Any, model: Any, joints: dict[str, dict[str, Any]], variables: tuple[str, ...],
                q: Any) -> Any:
    """Pinocchio's configuration for robokin's q (mimic joints set from their source, as
    Pinocchio's model is built without its mimic support)."""
    from ..robots_test_helpers import matrix_from_rpy, quat_xyzw_from_matrix

    values = {v: float(x) for v, x in zip(variables, q)}

    def value(name: str, depth: int = 0) -> float:
        if name not in values:
            assert depth < len(joints), f"mimic cycle through {name!r}"
            source, multiplier, offset = joints[name]["mimic"]
            values[name] = multiplier * value(source, depth + 1) + offset
        return values[name]

    out = pin.neutral(model)
    for jid in range(1, model.njoints):
        name = model.names[jid]
        i = model.joints[jid].idx_q
        kind = joints[name]["type"]
        if kind in ("revolute", "prismatic"):
            out[i] = value(name)
        elif kind == "continuous":
            out[i:i + 2] = math.cos(value(name)), math.sin(value(name))
        elif kind == "planar":
            x, y, theta = (values[f"{name}/{c}"] for c in ("x", "y", "theta"))
            out[i:i + 4] = x, y, math.cos(theta), math.sin(theta)
        elif kind == "floating":
            x, y, z, roll, pitch, yaw = (values[f"{name}/{c}"] for c in ("x", "y", "z", "roll", "pitch", "yaw"))
            out[i:i + 3] = x, y, z
            out[i + 3:i + 7] = quat_xyzw_from_matrix(matrix_from_rpy(roll, pitch, yaw))
        else:
            raise AssertionError(f"joint {name!r} of type {kind!r}: not in the corpus comparison")
    return out
