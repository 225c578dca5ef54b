"""Eigenvalues of a small real matrix by LAPACK (dgeev), for the compiled closed forms.

numba's ``np.linalg.eigvals`` refuses a real matrix whose eigenvalues are complex (NumPy < 2.5), and its
complex path costs about 3x as much as the real one on the general 6R's 24 x 24 linearization. Compiled, this module
calls LAPACK's real ``dgeev`` (eigenvalues only) through the binding numba's own ``np.linalg.eig`` uses;
interpreted (see robokin._jit), numpy's ``eigvals``. Both are LAPACK's dgeev with balancing, so the
eigenvalues agree to rounding (not to the bit: numpy and scipy link their own LAPACK builds).
"""

from __future__ import annotations

import numba
import numpy as np
from numba import njit

_OPTS = dict(cache=True, nogil=True, error_model="numpy")

if hasattr(numba, "types"):   # compiled: the real numba (the interpreted stand-in has no types)
    from numba.np.linalg import _LAPACK

    _dgeev = _LAPACK().numba_ez_rgeev(numba.types.float64)

    @njit(**_OPTS)
    def eigvals(A, wr, wi):
        """Eigenvalues wr + i wi (n,) of A (n, n), C-ordered and overwritten (LAPACK reads it as A^T, whose
        eigenvalues are A's). Returns LAPACK's info (0: converged)."""
        n = A.shape[0]
        vl = np.empty((1, 1))
        vr = np.empty((1, 1))
        info = _dgeev(ord("d"), ord("N"), ord("N"), n, A.ctypes, n, wr.ctypes, wi.ctypes, vl.ctypes, 1,
                      vr.ctypes, 1)
        return info
else:
    def eigvals(A, wr, wi):
        """Eigenvalues wr + i wi (n,) of A (n, n) (interpreted: numpy's eigvals). Returns 0."""
        w = np.linalg.eigvals(A)
        wr[:] = w.real
        wi[:] = w.imag
        return 0
