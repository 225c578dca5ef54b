"""The sandboxed xacro expansion, run as ``python -I -S _xacro_worker.py`` by :mod:`.xacro_sandbox`.

Protocol, one JSON object a line. The parent writes the request on stdin::

    {"path", "args", "env", "read_roots", "allow_eval", "sys_path"}

and the worker writes on stdout, any number of times, a question about a package, which the
parent answers on stdin::

    {"type": "find", "name": NAME}   ->   {"folder": PATH | null, "readable": bool}

then, once, its answer::

    {"type": "answer", "ok": true, "text": "<expanded XML>", "files": [PATH, ...],
     "origins": [[FILE_INDEX, LINE, COLUMN] | null, ...], "includes": [PATH, ...]}
  | {"type": "answer", "ok": false, "kind": "xacro|forbidden|sandbox|memory|recursion|xml|include|internal",
     "message": "one line", "file": "...", "line": n, "column": n, "includes": [PATH, ...]}

``origins`` holds, for every element of the expanded document in document order, the file
(an index into ``files``), line and column of the start tag it was expanded from (see
:mod:`._xacro_positions`); ``includes`` the files ``xacro:include`` read.

Layers of the sandbox inside this process (the parent adds time, memory and process limits, an
empty environment, an empty working folder, no inherited descriptors and ``no_new_privs``):

1. every ``${...}`` and ``$(eval ...)`` expression is checked by :mod:`._xacro_guard` on its
   final text, compiled so that each call and attribute access is checked when it runs, and
   evaluated with empty ``__builtins__``; ``$(eval ...)`` is refused unless allowed;
2. ``xacro:include`` and ``load_yaml`` read only regular files below ``read_roots``, compared
   after ``os.fsdecode`` and ``os.path.realpath`` (a symlink out, a bytes path, ``..`` after a
   symlink are all refused); ``$(find PKG)`` is answered by the parent, and only a package that
   holds a ``package.xml`` (or is a ``--package-path`` root) joins the roots;
3. ``os.environ`` holds only the variables the caller passed on;
4. an audit hook, installed once and never turned off, refuses new imports, process creation,
   sockets, ctypes, file writes and deletions, reads and listings outside the roots, and
   execution of any code object that step 1 did not compile. Its state lives in closures that
   evaluated code has no way to name.

This file must stay importable on its own: it loads its siblings (:mod:`._xacro_guard`,
:mod:`._xacro_audit`, :mod:`._xacro_positions`) by file path.
"""

from __future__ import annotations

import importlib
import json
import os
import re
import sys

_HERE = os.path.dirname(os.path.abspath(__file__))
_MAX_RANGE = 100_000
#: Modules xacro or its error paths import lazily; loaded before imports are blocked.
_PREIMPORTS = ("xml.parsers.expat", "xml.dom.minidom", "xml.dom.expatbuilder", "xml.dom.xmlbuilder",
               "xml.dom.minicompat", "xml.dom.domreg", "yaml", "lxml.etree", "xacro",
               "xacro.substitution_args", "encodings.idna", "glob", "fnmatch", "copy", "types")

#: Constants and functions ``$(eval ...)`` gets from xacro besides math.
_EVAL_NAMES = ("arg", "dirname", "env", "optenv", "find", "true", "false", "True", "False")


class PackageNotFound(LookupError):
    """``$(find PKG)`` of a package that is nowhere to be found."""


def _load_sibling(name: str):  # type: ignore[no-untyped-def]
    import importlib.util

    file = os.path.join(_HERE, f"{name}.py")
    spec = importlib.util.spec_from_file_location(f"_robokin_{name}", file)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    return module


audit = _load_sibling("_xacro_audit")  # the audit hook and the path checks
positions = _load_sibling("_xacro_positions")  # where each expanded element came from


class _Channel:
    """JSON lines to and from the parent."""

    def __init__(self, out, inp) -> None:  # type: ignore[no-untyped-def]
        self._out = out
        self._inp = inp

    def send(self, message: dict) -> None:
        self._out.write(json.dumps(message, ensure_ascii=False) + "\n")
        self._out.flush()

    def ask(self, message: dict) -> dict:
        self.send(message)
        answer = json.loads(self._inp.readline() or "null")
        if not isinstance(answer, dict):
            raise RuntimeError("no answer from the parent process")
        return answer


class _Sandbox:
    """What the patched xacro functions share: the roots, the guard, the channel."""

    def __init__(self, request: dict, guard, channel: _Channel) -> None:  # type: ignore[no-untyped-def]
        self.path: str = request["path"]
        self.allow_eval: bool = bool(request.get("allow_eval", False))
        self.read_roots: list[str] = [os.path.realpath(r) for r in request.get("read_roots", [])]
        self.guard = guard
        self.channel = channel
        self.approved: set[int] = set()
        self._keep: list[object] = []  # approved code objects stay alive, so ids stay unique

    def checked(self, path: object, shown: object, what: str) -> str:
        """The resolved ``path`` when it is readable; ``shown`` names it in the message."""
        real = audit.real_path(path, what)
        if not audit.is_inside(real, self.read_roots):
            raise audit.SandboxViolation(
                f"{what} of {audit.shown(shown)!r} is outside the file's folder and the package roots"
                " (add its folder with --package-path to allow it)")
        if audit.is_special(real):
            raise audit.SandboxViolation(f"{what} of {audit.shown(shown)!r}: not a regular file")
        return real

    def compile_checked(self, source: object, where: str, attributes: bool) -> object:
        """Check ``source`` on the whitelist, compile it guarded and approve the code."""
        code = self.guard.compile_expression(source, where, f"<{where}>", attributes=attributes)
        self.approved.add(id(code))
        self._keep.append(code)
        return code

    def find(self, name: object) -> str:
        if not isinstance(name, str):
            raise PackageNotFound(f"$(find ...): not a package name: {name!r}")
        answer = self.channel.ask({"type": "find", "name": name})
        folder = answer.get("folder")
        if not isinstance(folder, str):
            raise PackageNotFound(f"$(find {name}): package {name!r} not found (searched the"
                                  " --package-path roots, upward from the file for a package.xml,"
                                  " ROS_PACKAGE_PATH)")
        if answer.get("readable") is True:
            self.read_roots.append(os.path.realpath(folder))
        return folder


# -- xacro, routed through the sandbox ------------------------------------------------------------

def _install_xacro_patches(box: _Sandbox) -> None:
    """Route xacro's evaluation, includes, load_yaml and $(find) through the sandbox."""
    import glob

    import xacro
    from xacro import substitution_args as subst

    guard = box.guard

    def load_yaml(filename):  # type: ignore[no-untyped-def]
        try:
            text = os.fsdecode(filename)
        except TypeError:
            raise audit.SandboxViolation(f"load_yaml: a file name must be text, not "
                                   f"{type(filename).__name__}") from None
        return original_load_yaml(box.checked(xacro.abs_filename_spec(text), text, "load_yaml"))

    def get_include_files(filename_spec, symbols):  # type: ignore[no-untyped-def]
        written = xacro.eval_text(filename_spec, symbols)
        try:
            spec = xacro.abs_filename_spec(os.fsdecode(written))
        except TypeError:
            raise audit.SandboxViolation("xacro:include: the file name must be text") from None
        if re.search("[*[?]", spec):
            box.checked(_glob_base(spec), written, "xacro:include")
            filenames = sorted(glob.glob(spec))
            if not filenames:
                xacro.warning(xacro.include_no_matches_msg.format(written))
            for name in filenames:
                try:
                    box.checked(name, name, "xacro:include")
                except audit.SandboxViolation:
                    raise audit.SandboxViolation(f"xacro:include of {audit.shown(written)!r} matches a file"
                                           " outside the file's folder and the package roots, or"
                                           " one that is not a regular file") from None
        else:
            box.checked(spec, written, "xacro:include")
            filenames = [spec]
        for name in filenames:
            xacro.all_includes.append(name)
            yield name

    original_load_yaml = xacro.load_yaml
    xacro.load_yaml = load_yaml  # before create_global_symbols, which exposes it
    xacro.get_include_files = get_include_files

    symbols = xacro.create_global_symbols()
    namespaces = _prune_symbols(symbols, guard)
    range_fn = _bounded_range()
    dict.__setitem__(symbols["python"], "range", range_fn)
    symbols["range"] = range_fn
    callables = _callables(symbols, namespaces) + [range_fn]
    brace = guard.make_helpers(callables, namespaces, (xacro.YamlDictWrapper,),
                               (xacro.NameSpace,), "${...}")

    def safe_eval(expr, globals, locals=None):  # type: ignore[no-untyped-def]
        code = box.compile_checked(expr, "${...}", attributes=True)
        scope = guard.Scope(globals) if locals is None else guard.Scope(locals, globals)
        return guard.evaluate(code, scope, brace)

    eval_names = {k: v for k, v in symbols["python"].items() if k in guard.CALLABLE_NAMES}
    eval_names.update((k, symbols["math"][k]) for k in guard.MATH_NAMES)
    eval_names.update(math=symbols["math"], range=range_fn)

    def eval_for_substitution(source, globals=None, locals=None):  # type: ignore[no-untyped-def]
        if not box.allow_eval:
            raise guard.ForbiddenExpression(
                "$(eval ...) is disabled; it runs Python code (opt in with allow_eval=True)")
        code = box.compile_checked(source, "$(eval ...)", attributes=False)
        functions = getattr(locals, "_functions", None) or {}
        table = {k: functions[k] for k in _EVAL_NAMES if k in functions}
        table.update(eval_names)
        helpers = guard.make_helpers([*callables, *(v for v in table.values() if callable(v))],
                                     namespaces, (), (), "$(eval ...)")
        return guard.evaluate(code, guard.Scope(table, locals if locals is not None else {}),
                              helpers)

    def find(name):  # type: ignore[no-untyped-def]
        return box.find(name)

    xacro.safe_eval = safe_eval
    subst.eval = eval_for_substitution  # the name _eval() looks up for $(eval ...)
    subst._eval_find = find
    subst._eval_dict["find"] = find
    xacro._global_symbols = symbols


def _glob_base(spec: str) -> str:
    """The folder a glob pattern lists: its leading components without wildcards."""
    parts = spec.split(os.sep)
    for i, part in enumerate(parts):
        if re.search("[*[?]", part):
            return os.sep.join(parts[:i]) or os.sep
    return os.path.dirname(spec)


def _prune_symbols(symbols: dict, guard) -> dict[int, frozenset[str]]:  # type: ignore[no-untyped-def]
    """Drop every global symbol and namespace entry outside the whitelist; return the restricted
    namespaces (``id -> names``) for the run-time attribute check."""
    allowed = {"python": guard.PYTHON_NAMESPACE, "xacro": guard.XACRO_NAMESPACE,
               "math": guard.MATH_NAMES}
    for key, names in allowed.items():
        ns = symbols[key]
        for name in list(ns):
            if name not in names:
                dict.__delitem__(ns, name)
    top = guard.CALLABLE_NAMES | guard.MATH_NAMES | {"True", "False", *allowed}
    for key in list(symbols):
        if key not in top:
            dict.__delitem__(symbols, key)
    return {id(symbols[key]): names for key, names in allowed.items()}


def _callables(symbols: dict, namespaces: dict) -> list:  # type: ignore[no-untyped-def]
    """Every callable left in the pruned symbols and namespaces."""
    tables = [symbols, *(v for v in symbols.values() if id(v) in namespaces)]
    return [v for table in tables for k, v in dict.items(table)
            if callable(v) and id(v) not in namespaces]


def _bounded_range():  # type: ignore[no-untyped-def]
    def bounded_range(*args):  # type: ignore[no-untyped-def]
        r = range(*args)
        if len(r) > _MAX_RANGE:
            raise ValueError(f"range of {len(r)} items is larger than the limit {_MAX_RANGE}")
        return r

    return bounded_range


# -- answers -----------------------------------------------------------------------------------

def _one_line(text: str, limit: int = 400) -> str:
    line = " ".join(str(text).split())
    return line if len(line) <= limit else line[:limit] + "..."


def _causes(exc: BaseException):  # type: ignore[no-untyped-def]
    seen = set()
    while exc is not None and id(exc) not in seen:
        seen.add(id(exc))
        yield exc
        nxt = getattr(exc, "exc", None)
        exc = nxt if isinstance(nxt, BaseException) else (exc.__cause__ or exc.__context__)


def _failure(exc: BaseException, box: _Sandbox | None) -> dict:
    import xml.parsers.expat

    import xacro
    from xacro.substitution_args import ArgException as arg_error
    from xacro.substitution_args import SubstitutionException as substitution_error

    stack = [f for f in (xacro.filestack or []) if f]
    answer: dict = {"ok": False, "kind": "xacro", "message": _one_line(str(exc) or repr(exc)),
                    "file": stack[-1] if stack else None, "includes": list(xacro.all_includes)}
    for cause in _causes(exc):
        include = getattr(cause, "robokin_include", None)
        if isinstance(include, dict):
            answer.update(kind="include", **include)
            break
        if box is not None and isinstance(cause, box.guard.ForbiddenExpression):
            answer.update(kind="forbidden", message=_one_line(str(cause)))
            break
        if isinstance(cause, audit.SandboxViolation):
            answer.update(kind="sandbox", message=_one_line(str(cause)))
            break
        if isinstance(cause, MemoryError):
            answer.update(kind="memory", message="memory limit exceeded")
            break
        if isinstance(cause, RecursionError):
            answer.update(kind="recursion", message="recursion too deep (a macro or property "
                                                    "that expands itself?)")
            break
        if isinstance(cause, RuntimeError) and str(cause).startswith("sandbox:"):
            answer.update(kind="sandbox", message=_one_line(str(cause)))
            break
        if isinstance(cause, PackageNotFound):
            answer.update(message=_one_line(str(cause)))
            break
        if isinstance(cause, arg_error):
            answer.update(message=f"undefined xacro argument {str(cause)!r} (pass it with"
                                  f" --arg {cause}:=VALUE or declare <xacro:arg> with a default)")
            break
        if isinstance(cause, substitution_error):
            hint = " (xacro sees only the environment passed on to it)" \
                if "environment variable" in str(cause) else ""
            answer.update(message=_one_line(str(cause)) + hint)
            break
        if isinstance(cause, xml.parsers.expat.ExpatError):
            reason = xml.parsers.expat.ErrorString(cause.code)
            answer.update(kind="xml", message=f"XML syntax error: {reason}",
                          line=cause.lineno, column=cause.offset + 1)
            break
    return answer


def _run(request: dict, channel: _Channel) -> dict:
    for entry in request.get("sys_path", []):
        if entry not in sys.path:
            sys.path.append(entry)
    guard = _load_sibling("_xacro_guard")
    for name in _PREIMPORTS:  # imported before the audit hook blocks imports
        importlib.import_module(name)

    import xacro

    os.environ.clear()
    os.environ.update({str(k): str(v) for k, v in request.get("env", {}).items()})
    box = _Sandbox(request, guard, channel)
    _install_xacro_patches(box)
    stamps = positions.Positions()
    stamps.install(xacro)
    sys.setrecursionlimit(3000)
    audit.install_audit_hook(box.read_roots, box.approved)  # from here on, for good
    try:
        doc = xacro.process_file(box.path, mappings=dict(request.get("args", {})), verbosity=0)
        origins = stamps.collect(doc)
        text = doc.toprettyxml(indent="  ")
    except BaseException as exc:  # noqa: BLE001 - everything becomes one structured answer
        return _failure(exc, box)
    return {"ok": True, "text": text, "files": stamps.files, "origins": origins,
            "includes": list(xacro.all_includes)}


def main() -> None:
    """Read the request, expand, write the answer; never a traceback on stdout."""
    channel = _Channel(sys.stdout, sys.stdin)
    sys.stdout = sys.stderr  # xacro's prints go to the capped message pipe, not the answer
    try:
        request = json.loads(sys.stdin.readline())
        answer = _run(request, channel)
    except BaseException as exc:  # noqa: BLE001
        text = f"{type(exc).__name__}: {exc}"
        out_of_memory = isinstance(exc, MemoryError) or "failed to map segment" in text
        answer = {"ok": False, "kind": "memory" if out_of_memory else "internal",
                  "message": _one_line(text)}
    channel.send({"type": "answer", **answer})


if __name__ == "__main__":
    main()
