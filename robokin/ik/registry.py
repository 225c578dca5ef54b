"""Backends by name: the built-ins and the plugins of the entry-point group ``robokin.ik_solvers``.

Built-ins are registered below through :func:`register`, the same path a plugin takes. Nothing is
imported until it is needed: a built-in is described by its import path and the modules it requires
(checked with ``importlib.util.find_spec``, which imports nothing), and the entry points are read
the first time the registry is listed or asked for a name it does not know. A plugin whose import
fails, or that is not a :class:`~robokin.ik.backend.Backend`, is listed as unavailable with the
error; it never takes the caller down. A distribution found in the current folder (a repository
can ship a ``*.dist-info``) is listed as unavailable and never imported (robokin._plugins).
"""

from __future__ import annotations

import importlib
import importlib.util
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from ..errors import SolverUnavailableError, UnknownNameError

if TYPE_CHECKING:
    from .backend import Backend

__all__ = ["SolverEntry", "register", "unregister", "solver_entries", "get_backend", "get_entry", "registered",
           "ENTRY_POINT_GROUP"]

ENTRY_POINT_GROUP = "robokin.ik_solvers"


@dataclass
class SolverEntry:
    """One registered backend.

    Attributes:
        name, kind, description, capabilities, requires, install: as on the Backend class.
        origin: ``builtin`` or ``plugin <distribution>``.
        error: why the backend cannot be used (a failed plugin import), or None.
    """

    name: str
    kind: str
    description: str
    capabilities: frozenset[str]
    requires: tuple[str, ...] = ()
    install: str | None = None
    origin: str = "builtin"
    error: str | None = None
    _load: Callable[[], type[Backend] | Backend] | None = field(default=None, repr=False)
    _instance: Backend | None = field(default=None, repr=False)

    @property
    def available(self) -> bool:
        if self.error is not None:
            return False
        if self._instance is not None:   # built once: its modules imported
            return True
        return all(_importable(m) for m in self.requires)

    def missing(self) -> list[str]:
        return [m for m in self.requires if not _importable(m)]

    def backend(self) -> Backend:
        """The backend instance (imported and built on first use)."""
        if self._instance is None:
            if self.error is not None:
                raise SolverUnavailableError(f"solver {self.name!r} cannot be used: {self.error}")
            missing = self.missing()
            if missing:
                hint = f"; install it with: {self.install}" if self.install else ""
                raise SolverUnavailableError(f"solver {self.name!r} needs {', '.join(missing)}, which is not "
                                             f"installed{hint}")
            assert self._load is not None
            obj = self._load()
            self._instance = obj() if isinstance(obj, type) else obj
        return self._instance


_REGISTRY: dict[str, SolverEntry] = {}
_PLUGINS_LOADED = False


def _importable(module: str) -> bool:
    try:
        return importlib.util.find_spec(module) is not None
    except (ImportError, ValueError):
        return False


def _from_path(path: str) -> Callable[[], type[Backend]]:
    module, _, attr = path.partition(":")
    return lambda: getattr(importlib.import_module(module), attr)


def register(backend: type[Backend] | Backend | str, *, name: str | None = None, kind: str | None = None,
             description: str | None = None, capabilities: frozenset[str] | set[str] | None = None,
             requires: tuple[str, ...] | None = None, install: str | None = None, origin: str = "builtin",
             replace: bool = False) -> SolverEntry:
    """Register a backend: a Backend class or instance, or ``"module:Class"`` (imported lazily, in
    which case name, kind, description and capabilities must be given here).

    Raises:
        ValueError: the name is taken (unless ``replace``), or the description is incomplete.
    """
    from .backend import CAPABILITIES, KINDS

    if isinstance(backend, str):
        load: Callable[[], type[Backend] | Backend] = _from_path(backend)
        meta = None
    else:
        def load(b: type[Backend] | Backend = backend) -> type[Backend] | Backend:
            return b

        meta = backend
    entry = SolverEntry(
        name=name or getattr(meta, "name", ""),
        kind=kind or getattr(meta, "kind", "numeric"),
        description=description or getattr(meta, "description", ""),
        capabilities=frozenset(capabilities if capabilities is not None else getattr(meta, "capabilities", ())),
        requires=tuple(requires if requires is not None else getattr(meta, "requires", ())),
        install=install if install is not None else getattr(meta, "install", None),
        origin=origin, _load=load,
    )
    if not entry.name:
        raise ValueError("a backend needs a name")
    if entry.kind not in KINDS:
        raise ValueError(f"backend {entry.name!r}: kind must be one of {', '.join(KINDS)}, not {entry.kind!r}")
    unknown = entry.capabilities - set(CAPABILITIES)
    if unknown:
        raise ValueError(f"backend {entry.name!r}: unknown capabilities {sorted(unknown)}; known: "
                         f"{', '.join(CAPABILITIES)}")
    if entry.name in _REGISTRY and not replace:
        raise ValueError(f"a solver named {entry.name!r} is already registered ({_REGISTRY[entry.name].origin})")
    _REGISTRY[entry.name] = entry
    return entry


def unregister(name: str) -> None:
    """Remove a backend (tests, or a plugin that wants to replace a built-in)."""
    _REGISTRY.pop(name, None)


def _load_plugins() -> None:
    global _PLUGINS_LOADED
    if _PLUGINS_LOADED:
        return
    _PLUGINS_LOADED = True
    from .._plugins import trusted_entry_points
    from .backend import Backend

    eps, skipped = trusted_entry_points(ENTRY_POINT_GROUP)
    for ep, why in skipped:  # a distribution in the current folder: listed, never imported
        if ep.name not in _REGISTRY:
            dist = getattr(getattr(ep, "dist", None), "name", None) or "unknown distribution"
            _REGISTRY[ep.name] = SolverEntry(ep.name, "numeric", f"plugin {ep.value}", frozenset(),
                                             origin=f"plugin {dist}", error=why)
    for ep in eps:
        dist = getattr(ep.dist, "name", None) or "unknown distribution"
        origin = f"plugin {dist}"
        if ep.name in _REGISTRY:
            continue  # a built-in or an earlier plugin keeps its name
        try:
            obj = ep.load()
            cls = obj if isinstance(obj, type) else type(obj)
            if not issubclass(cls, Backend):
                raise TypeError(f"{ep.value} is not a robokin.ik.Backend")
            register(obj, name=ep.name, origin=origin)
        except Exception as exc:  # noqa: BLE001 - a broken plugin is reported, never raised
            _REGISTRY[ep.name] = SolverEntry(ep.name, "numeric", f"plugin {ep.value}", frozenset(), origin=origin,
                                             error=f"{type(exc).__name__}: {exc}")


def reload_plugins() -> None:
    """Read the entry points again (after installing a plugin in the running process)."""
    global _PLUGINS_LOADED
    for name in [n for n, e in _REGISTRY.items() if e.origin.startswith("plugin")]:
        del _REGISTRY[name]
    _PLUGINS_LOADED = False
    _load_plugins()


def solver_entries() -> list[SolverEntry]:
    """Every registered backend, built-ins first, then plugins, each group by name."""
    _load_plugins()
    return sorted(_REGISTRY.values(), key=lambda e: (e.origin != "builtin", e.name))


def registered(name: str) -> SolverEntry | None:
    """The entry called ``name`` among the built-ins and loaded plugins, or None (no error built)."""
    return _REGISTRY.get(name)


def get_entry(name: str) -> SolverEntry:
    """The entry called ``name``; UnknownNameError lists the registered names."""
    if name not in _REGISTRY:
        _load_plugins()
    try:
        return _REGISTRY[name]
    except KeyError:
        raise UnknownNameError("solver", name, ["auto", *(e.name for e in solver_entries())]) from None


def get_backend(name: str) -> Backend:
    """The backend called ``name``, imported on first use.

    Raises:
        UnknownNameError: no such solver (the message lists them).
        SolverUnavailableError: its dependency is missing (the message is the pip line) or the
            plugin failed to load.
    """
    return get_entry(name).backend()


def _register_builtins() -> None:
    numeric = frozenset({"pose", "position", "weights", "batch", "all"})
    register("robokin.ik.backends.numeric:LMBackend", name="lm", kind="numeric", capabilities=numeric,
             requires=("numba",), install='pip install numba',
             description="Levenberg-Marquardt, error-scaled damping (Sugihara 2011), limits, random restarts; "
                         "compiled")
    register("robokin.ik.backends.numeric:NewtonBackend", name="newton", kind="numeric", capabilities=numeric,
             requires=("numba",), install='pip install numba',
             description="Newton-Raphson with a truncated pseudo-inverse and joint-limit clamping (KDL's NR_JL); "
                         "one attempt from the seed unless max_attempts is raised")
    register("robokin.ik.backends.trac:TracBackend", name="trac", kind="numeric",
             capabilities=frozenset({"pose", "position", "weights", "all"}), requires=("numba", "scipy"),
             install="pip install numba scipy",
             description="TRAC-IK-class: LM with restarts alternated with SQP (scipy SLSQP) in one budget; "
                         "objectives speed, distance, manip1, manip2")
    register("robokin.ik.backends.analytic:AnalyticBackend", name="analytic", kind="analytic",
             capabilities=frozenset({"pose", "position", "batch", "all"}), requires=("numba",),
             install="pip install numba",
             description="closed forms found from the geometry: planar 2R/3R, spherical wrist (Pieper), three "
                         "parallel axes (UR-type), one joint more with a free joint; every solution, compiled")
    register("robokin.ik.backends.pinocchio_backend:PinocchioBackend", name="pinocchio", kind="numeric",
             capabilities=frozenset({"pose", "position"}), requires=("pinocchio",),
             install='pip install "robokin[pinocchio]"',
             description="Pinocchio's kinematics in a damped least-squares CLIK loop with restarts "
                         "(a third-party library behind the same interface)")
    register("robokin.ik.backends.bio:BioBackend", name="bio", kind="stochastic",
             capabilities=frozenset({"pose", "position", "weights", "goals"}), requires=("numba",),
             install="pip install numba",
             description="BioIK-class memetic search (evolution and particle swarm, elites refined by LM); several "
                         "weighted goals over the whole tree")


_register_builtins()
