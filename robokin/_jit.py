"""Kernels written once, run two ways: compiled by numba, or interpreted as plain Python.

robokin's hot loops (FK over a tree, the IK attempt loop, the verification, the closed forms) are
numba kernels in modules of their own. numba compiles a kernel the first time a process calls it
and caches the machine code on disk (``cache=True``); from an empty cache, as every new install,
container and CI runner has, that costs 20-60 s, and even a warm cache costs about 0.5 s a process
(importing numba and loading the code). For one query, a configuration or a target, the kernel's
own source run as plain Python answers in milliseconds.

:func:`kernel_module` gives either form of a kernel module from the same file:

* ``compiled=True``: the module itself, as ``import`` gives it (numba decorates its functions);
* ``compiled=False``: a copy executed with a stand-in for numba whose ``njit`` returns the
  function unchanged and whose ``prange`` is ``range``. Its imports of other kernel modules
  resolve to their interpreted copies; every other import is the ordinary one. numba is not
  imported.

Both run the same arithmetic in the same order: IEEE operations, one rounding each, and ``math``
functions from the same C library (numba lowers ``math.sin`` to the libm call Python makes; no
fast-math, no contraction into FMA), so they agree to the bit (tests/kinematics/test_two_ways.py
checks it for every kernel the interpreted path runs).

:func:`announce_compile` is how a command says, once, on stderr, that a kernel is being compiled
and that this happens once per installation.
"""

from __future__ import annotations

import builtins
import contextlib
import importlib
import importlib.util
import os
import sys
import threading
import time
import types
from collections.abc import Callable, Iterator
from typing import Any

__all__ = ["KERNEL_MODULES", "KernelRun", "kernel_module", "announce_compile", "set_compile_notice",
           "interpreted_seconds"]

#: modules written as numba kernels (they import only math, numpy, numba and each other)
KERNEL_MODULES = frozenset({
    "robokin.kinematics._sincos", "robokin.kinematics._frame_steps", "robokin.kinematics._chain_kernels",
    "robokin.kinematics._cholesky",
    "robokin.kinematics._tree_kernels", "robokin.ik._kernel", "robokin.ik._verify_kernel",
    "robokin.ik.backends.bio_kernel", "robokin.analysis._grid_kernel",
    "robokin.ik.backends.analytic._vec", "robokin.ik.backends.analytic._lines",
    "robokin.ik.backends.analytic._subproblems", "robokin.ik.backends.analytic._planar",
    "robokin.ik.backends.analytic._parallel", "robokin.ik.backends.analytic._pieper",
    "robokin.ik.backends.analytic._polish", "robokin.ik.backends.analytic._kernel",
    "robokin.ik.backends.analytic._eig", "robokin.ik.backends.analytic._general",
    "robokin.ik.backends.analytic._leg", "robokin.ik.backends.analytic._general_linalg",
    "robokin.ik.backends.analytic._general_equations",
})

_interpreted: dict[str, types.ModuleType] = {}
_lock = threading.RLock()


def _njit(*args: Any, **_opts: Any) -> Any:
    """numba.njit's two spellings, ``@njit`` and ``@njit(**options)``, as the identity."""
    if len(args) == 1 and callable(args[0]):
        return args[0]
    return lambda fn: fn


_NUMBA_STAND_IN = types.ModuleType("numba (interpreted)")
_NUMBA_STAND_IN.njit = _njit  # type: ignore[attr-defined]
_NUMBA_STAND_IN.prange = range  # type: ignore[attr-defined]


def _importer(package: str) -> Callable[..., Any]:
    """``__import__`` for an interpreted copy whose package is ``package``."""
    real = builtins.__import__

    def __import__(name: str, globals: Any = None, locals: Any = None, fromlist: Any = (), level: int = 0) -> Any:
        if level == 0 and name == "numba":
            return _NUMBA_STAND_IN
        if level == 0:
            return real(name, globals, locals, fromlist, level)
        full = importlib.util.resolve_name("." * level + name, package) if name else \
            importlib.util.resolve_name("." * level, package)
        if name and full in KERNEL_MODULES:
            return _load(full)
        if not name and fromlist:   # from . import _a, _b
            subs = {f: _load(f"{full}.{f}") for f in fromlist if f"{full}.{f}" in KERNEL_MODULES}
            if subs:
                return types.SimpleNamespace(**subs)
        return real(name, globals, locals, fromlist, level)

    return __import__


def _load(name: str) -> types.ModuleType:
    with _lock:
        module = _interpreted.get(name)
        if module is not None:
            return module
        spec = importlib.util.find_spec(name)
        if spec is None or spec.origin is None or spec.loader is None:
            raise ImportError(f"kernel module {name} not found")
        package = name.rpartition(".")[0]
        module = types.ModuleType(name, f"interpreted copy of {name}")
        module.__file__ = spec.origin
        module.__package__ = package
        module.__dict__["__builtins__"] = {**builtins.__dict__, "__import__": _importer(package)}
        code = spec.loader.get_code(name)  # type: ignore[attr-defined]
        _interpreted[name] = module
        try:
            exec(code, module.__dict__)
        except BaseException:
            del _interpreted[name]
            raise
        return module


def kernel_module(name: str, compiled: bool) -> types.ModuleType:
    """The kernel module ``name`` (one of :data:`KERNEL_MODULES`), compiled or interpreted."""
    if name not in KERNEL_MODULES:
        raise ValueError(f"{name} is not a kernel module")
    if compiled:
        return importlib.import_module(name)
    return _load(name)


def _cached(dispatcher: Any, sig: tuple | None = None) -> bool:
    """Whether numba's on-disk cache holds machine code of ``dispatcher`` (of signature ``sig``, or
    of any) for this CPU: then the first call loads it in milliseconds instead of compiling. It reads
    the index from disk each time, so it sees what another process has just written. False where
    numba's internals differ."""
    try:
        index = dispatcher._cache._cache_file._load_index()
        magic = dispatcher.targetctx.codegen().magic_tuple()
        return any(key[1] == magic and (sig is None or key[0] == sig) for key in index)
    except Exception:  # noqa: BLE001 - a private API of numba: when in doubt, say it compiles
        return False


#: how long a process waits for another one compiling the same kernel before it compiles too [s]
COMPILE_WAIT_S = 300.0


@contextlib.contextmanager
def _compile_lock(dispatcher: Any) -> Iterator[None]:
    """Hold the cache directory's lock on ``dispatcher`` (an advisory ``flock`` of a file beside
    numba's index), so that processes started together on an empty cache (xdist or Dask workers,
    parallel CI jobs) compile a kernel once: the others wait, then load what the first one wrote.
    Where there is no lock to take (no ``fcntl``, a read-only cache, numba's internals differ) or
    the wait passes :data:`COMPILE_WAIT_S`, the caller compiles on its own: the cost is time, never
    a wrong answer (numba writes each cache file whole)."""
    try:
        import fcntl

        path = os.path.join(dispatcher._cache._cache_path, f"{dispatcher._cache._cache_file._index_name}.lock")
        fd = os.open(path, os.O_RDWR | os.O_CREAT, 0o644)
    except Exception:  # noqa: BLE001 - no lock: compile unlocked
        yield
        return
    try:
        deadline = time.monotonic() + COMPILE_WAIT_S
        while True:
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
                break
            except OSError:
                if time.monotonic() > deadline:
                    break
                time.sleep(0.05)
        yield   # flock is released when fd closes, and by the kernel if the process dies
    finally:
        os.close(fd)


_notice: Callable[[str], None] | None = None
_announced: set[str] = set()


def set_compile_notice(callback: Callable[[str], None] | None) -> None:
    """Where :func:`announce_compile` says what it compiles (the CLI: a line on stderr)."""
    global _notice
    _notice = callback


def announce_compile(what: str) -> None:
    """Say once per process, on stderr, that ``what`` is being compiled and that this happens once
    per installation: through the callback of :func:`set_compile_notice` (the CLI), else as a
    warning of the ``robokin`` logger (which Python prints on stderr when logging is not set up)."""
    if what in _announced:
        return
    _announced.add(what)
    text = (f"compiling {what} with numba: once per installation (about 10-60 s); later runs load "
            "it from the cache")
    if _notice is not None:
        _notice(text)
    else:
        import logging

        logging.getLogger("robokin").warning(text)
    sys.stderr.flush()


#: which group of kernels a module belongs to, as the compile notice names it
_GROUPS = {
    "robokin.ik._kernel": "the IK kernels", "robokin.ik._verify_kernel": "the IK kernels",
    "robokin.kinematics._chain_kernels": "the IK kernels",
    "robokin.ik.backends.analytic._kernel": "the closed-form IK kernels",
    "robokin.kinematics._tree_kernels": "the FK kernels", "robokin.ik.backends.bio_kernel": "the bio IK kernels",
    "robokin.analysis._grid_kernel": "the workspace kernels",
}
#: seconds this process has spent in interpreted kernels (see :func:`interpreted_seconds`)
_spent = [0.0]
_ready: set[int] = set()
#: what Python's float arithmetic raises where numba's gives inf or nan (x / 0.0, sqrt(-0.1), ...)
_ARITHMETIC = (ZeroDivisionError, ValueError, OverflowError)


def interpreted_seconds() -> float:
    """Seconds this process has spent running kernels interpreted: a process that keeps asking
    single queries pays for the compiled form once it has spent a fraction of a second here."""
    return _spent[0]


class KernelRun:
    """The form of the kernels one computation runs, and the time it spent loading them.

    Attributes:
        compiled: True (compiled), False (interpreted), or None (interpreted until the caller
            calls :meth:`escalate` because the work turned out larger than a quick answer).
        load_s: seconds spent loading or compiling machine code (not the computation's time).
    """

    def __init__(self, compiled: bool | None) -> None:
        self.compiled = compiled
        self.load_s = 0.0

    @property
    def is_compiled(self) -> bool:
        return self.compiled is True

    def escalate(self) -> None:
        """Run the rest compiled (unless the caller asked for interpreted kernels)."""
        if self.compiled is None:
            self.compiled = True

    def function(self, module: str, name: str) -> Callable[..., Any]:
        """Function ``name`` of kernel module ``module`` in the current form, to call through
        :meth:`call` (or directly, in a hot loop, once :meth:`call` has run it once)."""
        return getattr(kernel_module(module, self.is_compiled), name)

    def call(self, module: str, name: str, *args: Any) -> Any:
        """``module.name(*args)`` in the current form.

        Compiled: the machine code is loaded (or compiled, with the notice) before the call and
        the time counted in ``load_s``. Interpreted: numpy's warnings are off, as numba's are, and
        where Python raises on an arithmetic edge that numba carries through (a division by zero,
        a square root of a rounding-negative number), the call is run compiled instead.
        """
        if self.is_compiled:
            fn = getattr(kernel_module(module, True), name)
            if id(fn) not in _ready:
                self._load(module, fn, args)
            return fn(*args)
        import numpy as np

        fn = getattr(_load(module), name)
        start = time.perf_counter()
        try:
            with np.errstate(all="ignore"):
                return fn(*args)
        except _ARITHMETIC:
            if self.compiled is False:
                raise
            self.compiled = True
            return self.call(module, name, *args)
        finally:
            _spent[0] += time.perf_counter() - start

    def call_ranges(self, module: str, name: str, n: int, *args: Any, grain: int = 1) -> None:
        """``module.name(lo, hi, *args)`` over items 0 .. n-1 (a batch kernel, see
        :mod:`robokin._threads`): compiled, in chunks of at least ``grain`` items on the kernel
        threads; interpreted, in one call."""
        if n <= 0:
            return
        if not self.is_compiled:   # (an arithmetic edge finishes the call compiled, on this thread)
            self.call(module, name, 0, n, *args)
            return
        fn = getattr(kernel_module(module, True), name)
        if id(fn) not in _ready:
            self._load(module, fn, (0, n, *args))
        from ._threads import run_ranges

        run_ranges(fn, n, args, grain=grain)

    def _load(self, module: str, fn: Any, args: tuple) -> None:
        start = time.perf_counter()
        try:
            sig = tuple(fn.typeof_pyval(a) for a in args)
            if sig not in fn.overloads:
                if _cached(fn, sig):
                    fn.compile(sig)   # from the cache
                else:
                    announce_compile(_GROUPS.get(module, module))
                    with _compile_lock(fn):
                        fn.compile(sig)   # from the cache if another process wrote it meanwhile
        except Exception:  # noqa: BLE001 - numba internals: the call itself will load what it needs
            pass
        _ready.add(id(fn))
        self.load_s += time.perf_counter() - start
