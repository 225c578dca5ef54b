"""The same chain in the other DH convention, with base and tool moved as needed.

``Tx(a)`` and ``Rx(alpha)`` commute, so a standard product regroups into a modified one::

    base Rz(th1)Tz(d1)Tx(a1)Rx(al1) Rz(th2)Tz(d2)Tx(a2)Rx(al2) ... Rz(thn)Tz(dn)Tx(an)Rx(aln) tool
  = base [Rz(th1)Tz(d1)] [Rx(al1)Tx(a1) Rz(th2)Tz(d2)] ... [Rx(al_{n-1})Tx(a_{n-1}) Rz(thn)Tz(dn)]
    (Rx(aln)Tx(an) tool)

so modified row i takes (a, alpha) of standard row i-1, modified row 1 has a = alpha = 0, and the
last standard (a_n, alpha_n) moves into the tool. The reverse moves the first modified
(a_0, alpha_0) into the base. Joint variables, offsets, limits and names are kept exactly; the
moved transforms are scalar products (:mod:`._scalar`), the same bits on every machine.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from . import _scalar as sc
from .table import DHConvention, DHTable

__all__ = ["convert_convention", "x_screw"]


def x_screw(a: float, alpha: float) -> np.ndarray:
    """Tx(a) Rx(alpha) (= Rx(alpha) Tx(a)), shape (4, 4)."""
    return np.array(sc.tx_rx(a, alpha))


def convert_convention(table: DHTable, to: DHConvention | str) -> DHTable:
    """The table in convention ``to`` with the same T_base_tool(q) for every q.

    Returns ``table`` itself when it already uses ``to``.
    """
    to = DHConvention.parse(to)
    if table.convention is to or not table.rows:
        return table if table.convention is to else replace(table, convention=to)
    rows = table.rows
    if to is DHConvention.MODIFIED:
        shifted = [(0.0, 0.0)] + [(r.a, r.alpha) for r in rows[:-1]]
        new_rows = tuple(replace(r, a=a, alpha=al) for r, (a, al) in zip(rows, shifted))
        tool = np.array(sc.mul(sc.tx_rx(rows[-1].a, rows[-1].alpha), sc.mat(table.tool)))
        return replace(table, convention=to, rows=new_rows, tool=tool)
    shifted = [(r.a, r.alpha) for r in rows[1:]] + [(0.0, 0.0)]
    new_rows = tuple(replace(r, a=a, alpha=al) for r, (a, al) in zip(rows, shifted))
    base = np.array(sc.mul(sc.mat(table.base), sc.tx_rx(rows[0].a, rows[0].alpha)))
    return replace(table, convention=to, rows=new_rows, base=base)
