"""The sandboxed xacro expansion, run as ``python -I -S _xacro_worker.py`` by :mod:`.xacro_sandbox`.

Protocol: one JSON request on stdin, one JSON answer on stdout::

    request  {"path", "args", "env", "package_paths", "ros_paths", "read_roots", "allow_eval",
              "sys_path"}
    answer   {"ok": true, "text": "<expanded XML>"}
           | {"ok": false, "kind": "xacro|forbidden|sandbox|memory|recursion|xml|internal",
              "message": "one line", "file": "...", "line": n, "column": n}

Layers of the sandbox inside this process (the parent adds time, memory and process limits and
an empty environment):

1. every ``${...}`` and ``$(eval ...)`` expression is parsed and checked against the whitelist
   of :mod:`._xacro_guard` before it is compiled; ``$(eval ...)`` is refused unless allowed;
2. ``xacro:include`` and ``load_yaml`` may only read below ``read_roots`` (realpaths, so a
   symlink out is refused); packages found by ``$(find)`` that hold a ``package.xml`` join them;
3. ``os.environ`` holds only the variables the caller passed on;
4. an audit hook (installed after the imports) refuses new imports, process creation, sockets,
   ctypes, file writes and deletions, reads outside the roots, and execution of any code object
   that step 1 did not approve.

This file must stay importable on its own: it loads its two siblings by file path.
"""

from __future__ import annotations

import importlib
import io
import json
import os
import sys

_HERE = os.path.dirname(os.path.abspath(__file__))
_MAX_RANGE = 100_000
#: Modules xacro or its error paths import lazily; loaded before imports are blocked.
_PREIMPORTS = ("xml.parsers.expat", "xml.dom.minidom", "xml.dom.expatbuilder", "xml.dom.xmlbuilder",
               "xml.dom.minicompat", "xml.dom.domreg", "yaml", "lxml.etree", "xacro",
               "xacro.substitution_args", "encodings.idna", "glob", "fnmatch")

_BLOCKED_EVENTS = (
    "os.system", "os.exec", "os.spawn", "os.posix_spawn", "os.fork", "os.forkpty", "os.kill",
    "os.killpg", "subprocess.Popen", "socket.", "ctypes.", "os.remove", "os.rename", "os.rmdir",
    "os.mkdir", "os.symlink", "os.link", "os.chmod", "os.chown", "os.truncate", "os.utime",
    "os.chdir", "os.chroot", "os.putenv", "os.unsetenv", "shutil.", "sys.setprofile",
    "sys.settrace", "sys._getframe", "code.__new__", "function.__new__", "object.__setattr__",
    "object.__delattr__", "sys.addaudithook", "pty.", "webbrowser.", "urllib.", "http.",
    "ftplib.", "smtplib.", "telnetlib.", "marshal.", "pickle.", "builtins.input",
    "os.add_dll_directory", "os.startfile", "winreg.", "msvcrt.", "resource.setrlimit",
    "fcntl.", "mmap.", "os.setxattr", "os.removexattr", "os.chflags", "os.lchflags",
)


class SandboxViolation(Exception):
    """A read outside the allowed folders (include, load_yaml)."""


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


class _Sandbox:
    """The state shared by the patched xacro functions and the audit hook."""

    def __init__(self, request: dict, guard, packages) -> None:  # type: ignore[no-untyped-def]
        self.path: str = request["path"]
        self.start_dir = os.path.dirname(self.path)
        self.package_paths: list[str] = list(request.get("package_paths", []))
        self.ros_paths: list[str] = list(request.get("ros_paths", []))
        self.allow_eval: bool = bool(request.get("allow_eval", False))
        self.read_roots: list[str] = [os.path.realpath(r) for r in request.get("read_roots", [])]
        self.guard = guard
        self.packages = packages
        self.approved_code: set[int] = set()
        self._keep: list[object] = []  # approved code objects stay alive, so ids stay unique
        self.active = False

    # -- reading ---------------------------------------------------------------------------
    def is_readable(self, path: str) -> bool:
        real = os.path.realpath(path)
        return any(real == r or real.startswith(r.rstrip(os.sep) + os.sep) for r in self.read_roots)

    def check_readable(self, path: str, what: str) -> None:
        if not self.is_readable(path):
            raise SandboxViolation(
                f"{what} of {path!r} is outside the file's folder and the package roots"
                " (add its folder with --package-path to allow it)")

    # -- evaluation ------------------------------------------------------------------------
    def compile_checked(self, source: str, where: str, filename: str) -> object:
        """Check ``source`` on the whitelist, compile it and approve the code for the hook."""
        tree = self.guard.check_expression(source, where)
        code = compile(tree, filename, "eval")
        self.approved_code.add(id(code))
        self._keep.append(code)
        return code

    def find(self, name: str) -> str:
        folder = self.packages.find_package(name, self.start_dir, self.package_paths,
                                            ros_paths=self.ros_paths)
        if folder is None:
            raise PackageNotFound(f"$(find {name}): package {name!r} not found (searched the"
                                  " --package-path roots, upward from the file, ROS_PACKAGE_PATH)")
        if self.packages.package_xml_name(folder) is not None or any(
                os.path.realpath(folder) == os.path.realpath(p) for p in self.package_paths):
            self.read_roots.append(os.path.realpath(folder))
        return str(folder)

    # -- audit hook ------------------------------------------------------------------------
    def audit(self, event: str, args: tuple) -> None:
        if not self.active:
            return
        if event == "exec":
            if id(args[0]) not in self.approved_code:
                raise RuntimeError("sandbox: execution of unchecked code refused")
        elif event == "import":
            if args[0] not in sys.modules:
                raise RuntimeError(f"sandbox: import of {args[0]!r} refused")
        elif event == "open":
            path, mode, flags = (list(args) + [None, None])[:3]
            if isinstance(path, int):
                return
            writing = (isinstance(mode, str) and any(c in mode for c in "wax+")) or (
                isinstance(flags, int) and flags & (os.O_WRONLY | os.O_RDWR | os.O_CREAT
                                                    | os.O_TRUNC | os.O_APPEND))
            if writing:
                raise RuntimeError(f"sandbox: writing {path!r} refused")
            spath = os.fsdecode(path)
            if not (self.is_readable(spath) or os.path.basename(spath) == "package.xml"):
                raise RuntimeError(f"sandbox: reading {spath!r} refused")
        elif event.startswith(_BLOCKED_EVENTS):
            raise RuntimeError(f"sandbox: {event} refused")


def _install_xacro_patches(box: _Sandbox) -> None:
    """Route xacro's evaluation, includes, load_yaml and $(find) through the sandbox."""
    import xacro
    from xacro import substitution_args as subst

    def safe_eval(expr, globals, locals=None):  # type: ignore[no-untyped-def]
        code = box.compile_checked(expr, "${...}", "<expression>")
        globals.update(__builtins__={})
        return eval(code, globals, locals)

    def eval_for_substitution(source, globals=None, locals=None):  # type: ignore[no-untyped-def]
        if not box.allow_eval:
            raise box.guard.ForbiddenExpression(
                "$(eval ...) is disabled; it runs Python code (opt in with allow_eval=True)")
        code = box.compile_checked(source, "$(eval ...)", "<eval>")
        return eval(code, globals, locals)

    original_includes = xacro.get_include_files

    def get_include_files(filename_spec, symbols):  # type: ignore[no-untyped-def]
        for filename in original_includes(filename_spec, symbols):
            box.check_readable(filename, "xacro:include")
            yield filename

    original_load_yaml = xacro.load_yaml

    def load_yaml(filename):  # type: ignore[no-untyped-def]
        box.check_readable(xacro.abs_filename_spec(str(filename)), "load_yaml")
        return original_load_yaml(filename)

    def bounded_range(*args):  # type: ignore[no-untyped-def]
        r = range(*args)
        if len(r) > _MAX_RANGE:
            raise ValueError(f"range of {len(r)} items is larger than the limit {_MAX_RANGE}")
        return r

    xacro.safe_eval = safe_eval
    xacro.get_include_files = get_include_files
    xacro.load_yaml = load_yaml
    subst.eval = eval_for_substitution  # the name _eval() looks up for $(eval ...)
    subst._eval_find = box.find
    subst._eval_dict["find"] = box.find
    symbols = xacro.create_global_symbols()
    python_ns = symbols["python"]
    for key in list(python_ns):
        if key not in box.guard.PYTHON_NAMESPACE:
            dict.__delitem__(python_ns, key)
    dict.__setitem__(python_ns, "range", bounded_range)
    symbols["range"] = bounded_range
    xacro._global_symbols = symbols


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
                    "file": stack[-1] if stack else None}
    for cause in _causes(exc):
        if box is not None and isinstance(cause, box.guard.ForbiddenExpression):
            answer.update(kind="forbidden", message=_one_line(str(cause)))
            break
        if isinstance(cause, SandboxViolation):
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


def _run(request: dict) -> dict:
    for entry in request.get("sys_path", []):
        if entry not in sys.path:
            sys.path.append(entry)
    guard = _load_sibling("_xacro_guard")
    packages = _load_sibling("packages")
    for name in _PREIMPORTS:  # imported before the audit hook blocks imports
        importlib.import_module(name)

    import xacro

    os.environ.clear()
    os.environ.update({str(k): str(v) for k, v in request.get("env", {}).items()})
    box = _Sandbox(request, guard, packages)
    _install_xacro_patches(box)
    sys.setrecursionlimit(3000)
    sys.addaudithook(box.audit)
    box.active = True
    try:
        doc = xacro.process_file(box.path, mappings=dict(request.get("args", {})), verbosity=0)
        text = doc.toprettyxml(indent="  ")
    except BaseException as exc:  # noqa: BLE001 - everything becomes one structured answer
        box.active = False
        return _failure(exc, box)
    box.active = False
    return {"ok": True, "text": text}


def main() -> None:
    """Read the request, expand, write the answer; never a traceback on stdout or stderr."""
    out = sys.stdout
    sys.stdout = io.StringIO()  # xacro must not write into the answer channel
    try:
        request = json.loads(sys.stdin.read())
        answer = _run(request)
    except BaseException as exc:  # noqa: BLE001
        text = f"{type(exc).__name__}: {exc}"
        out_of_memory = isinstance(exc, MemoryError) or "failed to map segment" in text
        answer = {"ok": False, "kind": "memory" if out_of_memory else "internal",
                  "message": _one_line(text)}
    out.write(json.dumps(answer))
    out.flush()


if __name__ == "__main__":
    main()
