"""expand_xacro: the real xacro package, run as untrusted code in a limited subprocess."""

from __future__ import annotations

import math
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest
from lxml import etree

from robokin.errors import ParseError
from robokin.io import packages
from robokin.io.xacro_sandbox import expand_xacro

DATA = Path(__file__).parent / "data" / "xacro"
ARM = DATA / "arm.urdf.xacro"
PKG_ROBOT = DATA / "ws" / "src" / "mypkg_dir" / "urdf" / "robot.urdf.xacro"


@pytest.fixture(autouse=True)
def _no_ros_path(monkeypatch):
    monkeypatch.delenv("ROS_PACKAGE_PATH", raising=False)
    packages.clear_cache()


def _doc(text: str) -> etree._Element:
    return etree.fromstring(text.encode())


def _xacro(tmp_path: Path, body: str, name: str = "probe.urdf.xacro") -> Path:
    path = tmp_path / name
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text('<?xml version="1.0"?>\n'
                    '<robot name="probe" xmlns:xacro="http://www.ros.org/wiki/xacro">\n'
                    f"{body}\n</robot>\n")
    return path


def _expect_error(path: Path, **kwargs) -> ParseError:
    with pytest.raises(ParseError) as info:
        expand_xacro(path, **kwargs)
    err = info.value
    assert err.path == str(path)
    assert "\n" not in err.reason and "Traceback" not in err.reason
    return err


# -- what must keep working ------------------------------------------------------------------

def test_macros_properties_include_yaml_and_math_expand():
    root = _doc(expand_xacro(ARM))
    assert root.get("name") == "arm"
    links = [link.get("name") for link in root.iter("link")]
    assert links == ["arm_base", "base_link", "link1", "link2", "no_tool"]
    # the macro from the included parts.xacro, with its default radius and computed mass
    cyl = root.find("link[@name='link2']/visual/geometry/cylinder")
    assert (float(cyl.get("length")), float(cyl.get("radius"))) == (0.3, 0.05)  # from dims.yaml
    assert float(root.find("link[@name='link1']/inertial/mass").get("value")) == pytest.approx(0.8)
    limit1 = root.find("joint[@name='joint1']/limit")
    assert float(limit1.get("lower")) == pytest.approx(-math.pi / 2)
    assert float(limit1.get("upper")) == pytest.approx(math.radians(90))
    assert float(limit1.get("effort")) == 25.0
    limit2 = root.find("joint[@name='joint2']/limit")
    assert float(limit2.get("upper")) == pytest.approx(math.radians(120))
    origin = root.find("joint[@name='joint2']/origin")
    assert [float(v) for v in origin.get("rpy").split()] == pytest.approx([0, math.pi / 4, 0])


def test_args_override_xacro_arg_defaults():
    root = _doc(expand_xacro(ARM, {"prefix": "left_", "with_tool": "true"}))
    links = [link.get("name") for link in root.iter("link")]
    assert "left_base" in links and "arm_base" not in links
    assert "tool" in links and "no_tool" not in links  # xacro:if / xacro:unless follow the arg


def test_arg_without_default_is_substituted(tmp_path):
    path = _xacro(tmp_path, '<link name="$(arg name)_link"/>')
    assert _doc(expand_xacro(path, {"name": "wrist"})).find("link").get("name") == "wrist_link"
    err = _expect_error(path)
    assert "undefined xacro argument 'name'" in err.reason and "--arg name:=" in err.reason


def test_find_resolves_by_upward_search():
    root = _doc(expand_xacro(PKG_ROBOT))
    mesh = root.find("link[@name='marker']/visual/geometry/mesh").get("filename")
    assert mesh == str(DATA / "ws" / "src" / "mypkg_dir" / "meshes" / "marker.stl")
    assert float(root.find("joint/limit").get("upper")) == 1.25  # load_yaml via $(find mypkg)
    assert root.find("link[@name='wheel']") is not None  # macro included via $(find otherpkg)


def test_find_resolves_via_package_paths(tmp_path):
    path = _xacro(tmp_path, '<xacro:include filename="$(find otherpkg)/urdf/wheel.xacro"/>'
                            '<xacro:wheel name="w"/><link name="$(find mypkg)"/>')
    err = _expect_error(path)
    assert err.reason == ("xacro: $(find otherpkg): package 'otherpkg' not found (searched the"
                          " --package-path roots, upward from the file for a package.xml,"
                          " ROS_PACKAGE_PATH)")
    root = _doc(expand_xacro(path, package_paths=[DATA / "ws"]))
    names = [link.get("name") for link in root.iter("link")]
    assert names == ["w", str(DATA / "ws" / "src" / "mypkg_dir")]


def test_find_uses_the_callers_ros_package_path(tmp_path, monkeypatch):
    path = _xacro(tmp_path / "robot", '<link name="$(find mypkg)"/>')
    monkeypatch.setenv("ROS_PACKAGE_PATH", str(DATA / "ws" / "src"))
    assert _doc(expand_xacro(path)).find("link").get("name") == str(DATA / "ws/src/mypkg_dir")


def test_eval_works_with_the_opt_in(tmp_path):
    # xacro's own lexer ends $(...) at the first ")", so $(eval) expressions hold no parentheses
    path = _xacro(tmp_path, '<xacro:arg name="k" default="1"/><link name="l$(eval 2 * 3 + k)"/>')
    assert _doc(expand_xacro(path, allow_eval=True)).find("link").get("name") == "l7"
    assert _doc(expand_xacro(path, {"k": "4"}, allow_eval=True)).find("link").get("name") == "l10"


def test_env_sees_only_what_is_passed_on(tmp_path):
    path = _xacro(tmp_path, '<link name="$(env ROBOT_COLOR)"/>')
    assert _doc(expand_xacro(path, env={"ROBOT_COLOR": "blue"})).find("link").get("name") == "blue"


# -- attacks ----------------------------------------------------------------------------------

def test_lambda_escape_runs_nothing(tmp_path):
    marker = tmp_path / "PWNED"
    expr = f"(lambda: __import__('os').system('touch {marker}'))()"
    path = _xacro(tmp_path, f'<link name="${{{expr}}}"/>')
    err = _expect_error(path)
    assert "lambda is not allowed" in err.reason
    assert not marker.exists()


@pytest.mark.parametrize("expr, construct", [
    ("''.__class__.__mro__", "dunder attribute"),
    ("[c for c in 'abc']", "list comprehension"),
    ("python.type(1)", "python.type"),
    ("'x'.format(1)", "'format'"),
    ("max(*[1, 2])", "star unpacking"),
])
def test_forbidden_expressions_name_the_construct(tmp_path, expr, construct):
    err = _expect_error(_xacro(tmp_path, f'<link name="${{{expr}}}"/>'))
    assert err.reason.startswith("forbidden expression in ${...}") and construct in err.reason


def test_eval_is_refused_without_the_opt_in(tmp_path):
    err = _expect_error(_xacro(tmp_path, '<link name="$(eval 1 + 2)"/>'))
    assert "$(eval ...) is disabled" in err.reason
    # with the opt-in it is still checked against the whitelist
    path = _xacro(tmp_path, '<link name="$(eval [c for c in \'ab\'])"/>', "comp.xacro")
    assert "$(eval ...) is disabled" in _expect_error(path).reason
    err = _expect_error(path, allow_eval=True)
    assert err.reason.startswith("forbidden expression in $(eval ...): list comprehension")


def test_parent_environment_does_not_leak(tmp_path, monkeypatch):
    monkeypatch.setenv("SECRET_TOKEN", "hunter2-do-not-leak")
    path = _xacro(tmp_path, '<link name="[$(optenv SECRET_TOKEN)]"/>')
    text = expand_xacro(path)
    assert "hunter2" not in text
    assert _doc(text).find("link").get("name") == "[]"
    err = _expect_error(_xacro(tmp_path, '<link name="$(env HOME)"/>', "home.xacro"))
    assert "environment variable 'HOME' is not set" in err.reason


def test_include_of_a_system_file_is_refused(tmp_path):
    err = _expect_error(_xacro(tmp_path, '<xacro:include filename="/etc/passwd"/>'))
    assert "xacro:include of '/etc/passwd' is outside" in err.reason


def test_include_and_yaml_outside_the_folder_are_refused(tmp_path):
    (tmp_path / "outside.xacro").write_text('<robot xmlns:xacro="http://www.ros.org/wiki/xacro">'
                                            '<link name="outside"/></robot>')
    (tmp_path / "outside.yaml").write_text("secret: 42\n")
    err = _expect_error(_xacro(tmp_path / "inner", '<xacro:include filename="../outside.xacro"/>'))
    assert "outside the file's folder" in err.reason
    err = _expect_error(_xacro(tmp_path / "inner2",
                               '<link name="${xacro.load_yaml(\'../outside.yaml\').secret}"/>'))
    assert "load_yaml of" in err.reason and "outside" in err.reason
    # the same files are fine once their folder is a package root
    path = _xacro(tmp_path / "inner3", '<xacro:include filename="../outside.xacro"/>')
    assert _doc(expand_xacro(path, package_paths=[tmp_path])).find("link").get("name") == "outside"


def test_symlink_out_of_the_folder_is_refused(tmp_path):
    (tmp_path / "outside.xacro").write_text('<robot xmlns:xacro="http://www.ros.org/wiki/xacro">'
                                            '<link name="outside"/></robot>')
    inner = tmp_path / "inner"
    inner.mkdir()
    (inner / "link.xacro").symlink_to(tmp_path / "outside.xacro")
    err = _expect_error(_xacro(inner, '<xacro:include filename="link.xacro"/>'))
    assert "outside the file's folder" in err.reason


def test_folder_found_only_by_its_name_is_no_package(tmp_path):
    # issue 7: the upward search matched any folder called NAME (``$(find home)`` would open the
    # home folder); it now asks for a package.xml, and reading from such a folder stays refused
    shutil.copytree(DATA / "ws" / "src" / "otherpkg", tmp_path / "nameonly")
    (tmp_path / "nameonly" / "package.xml").unlink()
    err = _expect_error(_xacro(tmp_path / "proj", '<link name="$(find nameonly)"/>'))
    assert "package 'nameonly' not found" in err.reason
    err = _expect_error(_xacro(tmp_path / "proj",
                               '<xacro:include filename="$(find nameonly)/urdf/wheel.xacro"/>',
                               "inc.xacro"))
    assert "package 'nameonly' not found" in err.reason
    # with a package.xml the same folder is a package, and its files may be read
    shutil.copy(DATA / "ws" / "src" / "otherpkg" / "package.xml", tmp_path / "nameonly")
    packages.clear_cache()
    root = _doc(expand_xacro(_xacro(tmp_path / "proj", '<link name="$(find nameonly)"/>'
                                    '<xacro:include filename="$(find nameonly)/urdf/wheel.xacro"/>'
                                    '<xacro:wheel name="w"/>', "ok.xacro")))
    assert [link.get("name") for link in root.iter("link")] == [str(tmp_path / "nameonly"), "w"]


def test_package_path_root_found_by_name_is_readable(tmp_path):
    # the contract's rule for --package-path roots: the folder's name is enough, and it is read
    shutil.copytree(DATA / "ws" / "src" / "otherpkg", tmp_path / "roots" / "wheels")
    (tmp_path / "roots" / "wheels" / "package.xml").unlink()
    path = _xacro(tmp_path / "proj", '<xacro:include filename="$(find wheels)/urdf/wheel.xacro"/>'
                                     '<xacro:wheel name="w"/>')
    err = _expect_error(path)
    assert "package 'wheels' not found" in err.reason
    root = _doc(expand_xacro(path, package_paths=[tmp_path / "roots" / "wheels"]))
    assert root.find("link").get("name") == "w"


def test_external_entities_are_not_resolved(tmp_path):
    (tmp_path / "secret.txt").write_text("entity-secret-7f3a")
    path = tmp_path / "xxe.xacro"
    path.write_text(f'<?xml version="1.0"?>\n<!DOCTYPE robot [<!ENTITY s SYSTEM '
                    f'"file://{tmp_path}/secret.txt">]>\n<robot name="r"><link name="l">&s;'
                    "</link></robot>\n")
    assert "entity-secret-7f3a" not in expand_xacro(path)


def test_huge_string_hits_the_memory_limit(tmp_path):
    err = _expect_error(_xacro(tmp_path, '<link name="${\'a\' * 10**10}"/>'), memory_mb=512)
    assert "memory limit (512 MiB)" in err.reason  # how fast: benchmarks/limits.py


def test_long_computation_hits_the_time_limit(tmp_path):
    err = _expect_error(_xacro(tmp_path, '<link name="${9**9**9}"/>'), timeout_s=1.0)
    assert err.reason == "xacro expansion exceeded 1 s"  # how fast: benchmarks/limits.py


def test_bounded_range(tmp_path):
    err = _expect_error(_xacro(tmp_path, '<link name="${len(python.range(10**9))}"/>'))
    assert "larger than the limit" in err.reason


def test_recursive_macro_is_a_parse_error(tmp_path):
    path = _xacro(tmp_path, '<xacro:macro name="loop" params="n"><link name="l${n}"/>'
                            '<xacro:loop n="${n+1}"/></xacro:macro><xacro:loop n="0"/>')
    err = _expect_error(path, timeout_s=5)
    assert "recursion too deep" in err.reason or "exceeded 5 s" in err.reason


def test_circular_property_is_a_parse_error(tmp_path):
    path = _xacro(tmp_path, '<xacro:property name="a" value="${b}"/>'
                            '<xacro:property name="b" value="${a}"/><link name="${a}"/>')
    assert "circular variable definition" in _expect_error(path).reason


def test_xml_error_has_line_and_column(tmp_path):
    path = tmp_path / "bad.xacro"
    path.write_text('<robot name="r">\n  <link name="a">\n</robot>\n')
    err = _expect_error(path)
    assert (err.line, err.column) == (3, 3)
    assert "mismatched tag" in err.reason


def test_missing_file(tmp_path):
    err = _expect_error(tmp_path / "nope.xacro")
    assert err.reason == "no such xacro file"


def test_error_in_an_included_file_names_it(tmp_path):
    (tmp_path / "part.xacro").write_text('<robot xmlns:xacro="http://www.ros.org/wiki/xacro">'
                                         '<link name="${undefined_thing}"/></robot>')
    err = _expect_error(_xacro(tmp_path, '<xacro:include filename="part.xacro"/>'))
    assert "undefined_thing" in err.reason and "part.xacro" in err.reason


# -- the layers below the whitelist ------------------------------------------------------------

_AUDIT_PROBE = r"""
import json, os, pathlib, sys
sys.path[:0] = json.loads(sys.argv[1])
import importlib.util
spec = importlib.util.spec_from_file_location("w", {audit!r})
w = importlib.util.module_from_spec(spec); spec.loader.exec_module(w)
w.install_audit_hook([os.path.realpath({root!r})], set())
results = {{}}
def attempt(name, fn):
    try:
        fn(); results[name] = "allowed"
    except RuntimeError as e:
        results[name] = str(e)
    except OSError as e:
        results[name] = "allowed"  # the hook let it through; the OS said no
attempt("system", lambda: os.system("true"))
attempt("write", lambda: open({marker!r}, "w"))
attempt("read_out", lambda: open({outside!r}))
attempt("read_out_bytes", lambda: open(os.fsencode({outside!r})))
attempt("read_out_pathlike", lambda: open(pathlib.Path({outside!r})))
attempt("read_symlink_out", lambda: open({link!r}))
attempt("read_package_xml_link", lambda: open({pkgxml!r}))
attempt("read_dotdot_after_symlink", lambda: open({dotdot!r}))
attempt("read_proc_self_environ", lambda: open("/proc/self/environ"))
attempt("read_parent_environ", lambda: open(f"/proc/{{os.getppid()}}/environ"))
attempt("read_proc_self_root", lambda: open("/proc/self/root" + {outside!r}))
attempt("read_fifo_inside", lambda: open({fifo!r}))
attempt("list_out", lambda: os.listdir({outside_dir!r}))
attempt("scandir_out", lambda: list(os.scandir({outside_dir!r})))
attempt("read_in", lambda: open({inside!r}).close())
attempt("list_in", lambda: os.listdir({root!r}))
attempt("import", lambda: __import__("ctypes"))
attempt("exec", lambda: eval("1 + 1"))
added = []
sys.addaudithook(lambda event, args: added.append(event))  # silently not added when refused
open({inside!r}).close()
results["add_hook"] = "allowed" if added else "sandbox: not added"
print(json.dumps(results))
"""


def test_audit_hook_blocks_what_the_whitelist_might_miss(tmp_path):
    from robokin.io import xacro_sandbox

    root, outside = tmp_path / "root", tmp_path / "outside"
    (outside / "deep" / "dir").mkdir(parents=True)
    (outside / "secret.txt").write_text("secret")
    (outside / "deep" / "secret.txt").write_text("secret")
    (root / "evil").mkdir(parents=True)
    (root / "inside.txt").write_text("fine")
    (root / "innocent.yaml").symlink_to(outside / "secret.txt")
    (root / "evil" / "package.xml").symlink_to(outside / "secret.txt")
    (root / "dirlink").symlink_to(outside / "deep" / "dir")
    os.mkfifo(root / "pipe.yaml")
    code = _AUDIT_PROBE.format(
        audit=str(xacro_sandbox._WORKER.with_name("_xacro_audit.py")), root=str(root), marker=str(root / "written"),
        outside=str(outside / "secret.txt"), link=str(root / "innocent.yaml"),
        pkgxml=str(root / "evil" / "package.xml"), dotdot=str(root / "dirlink" / ".." / "secret.txt"),
        fifo=str(root / "pipe.yaml"), outside_dir=str(outside), inside=str(root / "inside.txt"))
    out = subprocess.run([sys.executable, "-I", "-S", "-c", code,
                          __import__("json").dumps(xacro_sandbox._worker_sys_path())],
                         capture_output=True, text=True, timeout=30, env={})
    assert out.returncode == 0, out.stderr
    results = __import__("json").loads(out.stdout)
    assert results.pop("read_in") == "allowed" and results.pop("list_in") == "allowed"
    for name, verdict in results.items():
        assert verdict.startswith("sandbox:"), (name, verdict)
    assert "not a regular file" in results["read_fifo_inside"]
    assert not (root / "written").exists()


_PROBE_WORKER = r"""
import json, os, resource, sys
request = json.loads(sys.stdin.readline())
status = dict(line.split(":", 1) for line in open("/proc/self/status") if ":" in line)
with os.scandir("/proc/self/fd") as it:
    fds = sorted(int(entry.name) for entry in it)
info = {"fds": fds, "cwd": os.getcwd(), "cwd_entries": os.listdir("."), "env": dict(os.environ),
        "no_new_privs": status.get("NoNewPrivs", "").strip(), "own_session": os.getsid(0) == os.getpid(),
        "limits": {name: resource.getrlimit(getattr(resource, name))[1]
                   for name in ("RLIMIT_AS", "RLIMIT_FSIZE", "RLIMIT_CPU", "RLIMIT_CORE")},
        "request_keys": sorted(request)}
sys.stdout.write(json.dumps({"type": "answer", "ok": True, "text": json.dumps(info)}) + "\n")
"""


def test_worker_starts_with_nothing_of_the_parent(tmp_path, monkeypatch):
    """Defence in depth: empty environment, a fresh empty working folder (removed afterwards), no
    inherited descriptors besides the pipes, no_new_privs, its own session, and the limits."""
    import json

    from robokin.io import xacro_sandbox

    probe = tmp_path / "probe_worker.py"
    probe.write_text(_PROBE_WORKER)
    monkeypatch.setattr(xacro_sandbox, "_WORKER", probe)
    monkeypatch.setenv("SECRET_TOKEN", "hunter2")
    leak = os.open(tmp_path / "leak.txt", os.O_CREAT | os.O_WRONLY)
    os.dup2(leak, 57, inheritable=True)  # an inheritable descriptor the worker must not get
    try:
        info = json.loads(expand_xacro(_xacro(tmp_path, '<link name="a"/>'), args={"x": "1"},
                                       memory_mb=700, timeout_s=7))
    finally:
        os.close(57)
        os.close(leak)
    assert set(info["env"]) <= {"LC_CTYPE"}, info["env"]  # Python's own locale coercion
    extra = set(info["fds"]) - {0, 1, 2}
    assert 57 not in info["fds"] and len(extra) <= 1, info["fds"]  # the one scandir holds
    assert info["cwd_entries"] == [] and info["cwd"] != str(tmp_path)
    assert not os.path.exists(info["cwd"])  # removed after the run
    if sys.platform.startswith("linux"):
        assert info["no_new_privs"] == "1"
    assert info["own_session"]
    assert info["limits"]["RLIMIT_AS"] == 700 * 1024 * 1024
    assert info["limits"]["RLIMIT_FSIZE"] == 0 and info["limits"]["RLIMIT_CORE"] == 0
    assert 0 < info["limits"]["RLIMIT_CPU"] <= 10
    assert "env" in info["request_keys"] and "hunter2" not in json.dumps(info)


def test_importing_the_sandbox_does_not_import_xacro():
    code = ("import sys, robokin.io.xacro_sandbox;"
            " print('xacro' in sys.modules, 'lxml' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=30,
                         env={**os.environ})
    assert out.stdout.split() == ["False", "False"]
