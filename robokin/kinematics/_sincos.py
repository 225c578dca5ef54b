"""sin and cos of a block of angles in one branch-free loop that the compiler can vectorise.

libm's sin and cos are calls the loop vectoriser cannot look through, and on the all-links FK kernel
they were more than half the time. This is fdlibm's method (Ng, "Argument reduction for huge
arguments", and the kernels __kernel_sin/__kernel_cos, whose published minimax coefficients are
used here): reduce x by n pi/2 with pi/2 in two parts (Cody and Waite), keep the reduction's low
part, evaluate the two degree-13/14 polynomials on [-pi/4, pi/4] and pick the quadrant with
arithmetic selects. The absolute error is within 4.5e-16 of the correctly rounded value for
|x| < 1e5 (tests/kinematics/test_sincos.py checks it against libm); callers fall back to libm for
larger arguments.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

__all__ = ["sincos_block", "SINCOS_LIMIT"]

#: the block routine is used for |x| below this; above it, libm
SINCOS_LIMIT = 1e5

_PIO2_1 = 1.57079632673412561417e+00     # the first 33 bits of pi/2
_PIO2_1T = 6.07710050650619224932e-11    # pi/2 - _PIO2_1
_INVPIO2 = 6.36619772367581382433e-01
_S1, _S2, _S3, _S4, _S5, _S6 = (-1.66666666666666324348e-01, 8.33333333332248946124e-03,
                                -1.98412698298579493134e-04, 2.75573137070700676789e-06,
                                -2.50507602534068634195e-08, 1.58969099521155010221e-10)
_C1, _C2, _C3, _C4, _C5, _C6 = (4.16666666666666019037e-02, -1.38888888888741095749e-03,
                                2.48015872894767294178e-05, -2.75573143513906633035e-07,
                                2.08757232129817482790e-09, -1.13596475577881948265e-11)


@njit(cache=True, nogil=True, inline="always")
def sincos_block(v, c, s, nb):
    """c[b], s[b] <- cos(v[b]), sin(v[b]) for b < nb; requires |v[b]| < SINCOS_LIMIT."""
    for b in range(nb):
        x = v[b]
        n = math.floor(x * _INVPIO2 + 0.5)
        r = x - n * _PIO2_1
        w = n * _PIO2_1T
        y0 = r - w
        y1 = (r - y0) - w            # the low part of the reduced argument
        z = y0 * y0
        zy = z * y0
        rs = _S2 + z * (_S3 + z * (_S4 + z * (_S5 + z * _S6)))
        sr = y0 - ((z * (0.5 * y1 - zy * rs) - y1) - zy * _S1)
        rc = z * (_C1 + z * (_C2 + z * (_C3 + z * (_C4 + z * (_C5 + z * _C6)))))
        hz = 0.5 * z
        wc = 1.0 - hz
        cr = wc + (((1.0 - wc) - hz) + (z * rc - y0 * y1))
        q = np.int64(n) & 3          # the quadrant: (sin, cos) = (s, c), (c, -s), (-s, -c), (-c, s)
        swap = (q & 1) == 1
        s[b] = (1.0 - 2.0 * ((q >> 1) & 1)) * (cr if swap else sr)
        c[b] = (1.0 - 2.0 * (((q + 1) >> 1) & 1)) * (sr if swap else cr)
