"""``robokin check --fix``: fixes as data, placed as minimal text edits, applied atomically.

:mod:`.model` (what a rule proposes and what it becomes), :mod:`.locate` (start tags and
attribute values in a text), :mod:`.resolve` (placing a proposal in the checked file or in the
xacro sources), :mod:`.apply` (merging, diffing and writing), :mod:`.inertia` (inertia from
geometry, the nearest valid tensor). A rule's fix lives in the rule's module, next to its check.
"""

from __future__ import annotations

from .model import Edit, Fix, FixProposal, InsertChild, Position, SetAttr, TextEdit

__all__ = ["Edit", "Fix", "FixProposal", "InsertChild", "Position", "SetAttr", "TextEdit"]
