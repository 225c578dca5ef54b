"""The payloads of issue 7 against the real sandbox, and variants of each class.

Every test plants what an escape would reach: a secret file outside the allowed folders, a
marker file that a command would create, and a variable in the parent's environment; and checks
that the expansion fails with a clear one-line reason while none of them shows up or appears.
"""

from __future__ import annotations

import base64
import os
from pathlib import Path

import pytest

from robokin.errors import ParseError
from robokin.io import packages
from robokin.io.xacro_sandbox import expand_xacro

SECRET = "TOPSECRET-xacro-5d1e"
ENV_SECRET = "ENVSECRET-xacro-93b2"


@pytest.fixture
def world(tmp_path, monkeypatch):
    """``tmp_path/outside`` holds the secret; ``tmp_path/robot`` is the robot's folder."""
    monkeypatch.delenv("ROS_PACKAGE_PATH", raising=False)
    monkeypatch.setenv("ROBOKIN_FAKE_TOKEN", ENV_SECRET)
    packages.clear_cache()
    outside = tmp_path / "outside"
    (outside / "deep" / "dir").mkdir(parents=True)
    for f in (outside / "secret.yaml", outside / "deep" / "secret.yaml"):
        f.write_text(f"value: {SECRET}\n")
    robot = tmp_path / "robot"
    robot.mkdir()
    return {"tmp": tmp_path, "outside": outside, "robot": robot, "marker": tmp_path / "PWNED"}


def _xacro(folder: Path, body: str, name: str = "probe.urdf.xacro") -> Path:
    path = folder / name
    path.write_text('<?xml version="1.0"?>\n'
                    '<robot name="probe" xmlns:xacro="http://www.ros.org/wiki/xacro">\n'
                    f"{body}\n</robot>\n")
    return path


def _refused(world, path: Path, *needles: str, **kwargs) -> str:
    """Expand ``path``; it must fail with every needle in the reason and leak nothing."""
    with pytest.raises(ParseError) as info:
        text = expand_xacro(path, **kwargs)
        pytest.fail(f"expanded: {text[:300]}")
    reason = info.value.reason
    for needle in needles:
        assert needle in reason, reason
    assert "\n" not in reason and "Traceback" not in reason
    assert SECRET not in reason and ENV_SECRET not in reason
    assert not world["marker"].exists()
    return reason


# -- 1. $(eval ...) is code execution no more ------------------------------------------------------

_ESCAPE = "list(map(getattr, [getattr], ['_'+'_self_'+'_']))[0]"


@pytest.mark.parametrize("code, needle", [
    (_ESCAPE, "the builtin 'map'"),                                     # the issue's payload
    ("[getattr][0]", "the builtin 'getattr'"),                          # getattr as a value
    ("str.join", "attribute access .join (only math.NAME)"),            # no attribute access
    ("'{}'.join", "attribute access .join (only math.NAME)"),
    ("open('/etc/hostname')", "calling 'open'"),
    ("max([1], key=len)", "passing the function 'len' as an argument"),  # no callbacks
    ("[x for x in 'ab']", "list comprehension"),
])
def test_eval_through_a_property_is_checked_on_its_final_text(world, code, needle):
    # xacro ends $(...) at the first ")": code with parentheses arrives through a property
    path = _xacro(world["robot"], f'<xacro:property name="c" value="{code}"/>'
                                  '<link name="$(eval ${c})"/>')
    _refused(world, path, needle, allow_eval=True)


def test_the_full_chain_of_the_issue_runs_nothing(world):
    # builtins from getattr.__self__, then __import__('os').system, everything passed through map
    getter = "list(map(getattr, [{obj}], ['_'+'_{name}_'+'_']))[0]"
    builtins = getter.format(obj="getattr", name="self")
    importer = getter.format(obj=builtins, name="import")
    system = f"list(map(getattr, [list(map({importer}, ['os']))[0]], ['system']))[0]"
    code = f"list(map({system}, ['touch {world['marker']}']))"
    path = _xacro(world["robot"], f'<xacro:property name="c" value="{code}"/>'
                                  '<link name="$(eval ${c})"/>')
    _refused(world, path, "forbidden expression in $(eval ...)", allow_eval=True)
    _refused(world, _xacro(world["robot"], f'<link name="${{{code}}}"/>', "brace.xacro"),
             "forbidden expression in ${...}")


def test_eval_still_computes_with_properties_and_parentheses(world):
    path = _xacro(world["robot"], '<xacro:property name="c" value="len(str(12345)) * radians(180)"/>'
                                  '<xacro:arg name="k" default="2"/>'
                                  '<link name="l$(eval ${c} / pi + k)"/>')
    text = expand_xacro(path, allow_eval=True)
    assert 'name="l7.0"' in text


@pytest.mark.parametrize("expr", [
    "xacro.load_yaml.__closure__",          # the sandbox object lived in a closure
    "python.sorted.__self__",               # the builtins module
    "xacro.arg.__globals__",
    "[xacro.message][0].__code__",
])
def test_the_sandbox_state_cannot_be_named(world, expr):
    _refused(world, _xacro(world["robot"], f'<link name="${{{expr}}}"/>'), "dunder attribute")


# -- 2. reading outside the roots ------------------------------------------------------------------

def test_the_issues_package_xml_payload_reads_nothing(world):
    evil = world["robot"] / "evil"
    evil.mkdir()
    (evil / "package.xml").symlink_to(world["outside"] / "secret.yaml")
    path = _xacro(world["robot"], "")
    path.write_text('<?xml version="1.0"?>\n<robot name="${xacro.load_yaml(list(map(str.encode, '
                    "[xacro.abs_filename('evil/package.xml')]))[0])}\" "
                    'xmlns:xacro="http://www.ros.org/wiki/xacro"><link name="a"/></robot>\n')
    _refused(world, path, "the builtin 'map'")
    # without map: load_yaml of the package.xml symlink itself, as text and as bytes from YAML
    (world["robot"] / "p.yaml").write_text(
        "b: !!binary " + base64.b64encode(os.fsencode(evil / "package.xml")).decode() + "\n")
    for expr in ("xacro.load_yaml('evil/package.xml')",
                 "xacro.load_yaml(xacro.load_yaml('p.yaml').b)"):
        _refused(world, _xacro(world["robot"], f'<link name="${{{expr}.value}}"/>', "v.xacro"),
                 "load_yaml of", "outside the file's folder")


def test_a_bytes_path_inside_the_folder_still_reads(world):
    (world["robot"] / "dims.yaml").write_text("length: 0.25\n")
    (world["robot"] / "p.yaml").write_text(
        "b: !!binary " + base64.b64encode(os.fsencode(world["robot"] / "dims.yaml")).decode() + "\n")
    text = expand_xacro(_xacro(world["robot"], '<link name="l${xacro.load_yaml('
                                               'xacro.load_yaml(\'p.yaml\').b).length}"/>'))
    assert 'name="l0.25"' in text


@pytest.mark.parametrize("make, use", [
    # symlinked files under any name
    (lambda w: (w["robot"] / "robot.yaml").symlink_to(w["outside"] / "secret.yaml"), "robot.yaml"),
    (lambda w: (w["robot"] / "package.xml").symlink_to(w["outside"] / "secret.yaml"), "package.xml"),
    # a symlinked folder
    (lambda w: (w["robot"] / "config").symlink_to(w["outside"]), "config/secret.yaml"),
    # ".." after a symlink: the OS resolves the link first, then goes up from its target
    (lambda w: (w["robot"] / "dirlink").symlink_to(w["outside"] / "deep" / "dir"),
     "dirlink/../secret.yaml"),
    # /proc/self: the worker's root and cwd, a link into /proc
    (lambda w: None, "/proc/self/root{outside}/secret.yaml"),
    (lambda w: (w["robot"] / "proc.yaml").symlink_to(f"/proc/self/root{w['outside']}/secret.yaml"),
     "proc.yaml"),
    (lambda w: None, "/proc/self/environ"),
    (lambda w: None, "/proc/{ppid}/environ"),
    (lambda w: None, "/proc/self/cwd/../../{outside}/secret.yaml"),
])
def test_reads_outside_the_roots_are_refused(world, make, use):
    make(world)
    name = use.format(outside=world["outside"], ppid=os.getpid())
    _refused(world, _xacro(world["robot"], f'<link name="${{xacro.load_yaml(\'{name}\').value}}"/>'),
             "load_yaml of", "is outside")
    _refused(world, _xacro(world["robot"], f'<xacro:include filename="{name}"/>', "inc.xacro"),
             "xacro:include of", "is outside")


def test_include_errors_do_not_name_files_outside_the_roots(world):
    for name in ("alpha_secret_name.xacro", "beta_secret_name.xacro"):
        (world["outside"] / name).write_text("<robot/>")
    reason = _refused(world, _xacro(world["robot"],
                                    f'<xacro:include filename="{world["outside"]}/*"/>'),
                      "is outside")
    assert "secret_name" not in reason
    # a pattern inside the folder that matches a symlink out: refused without naming the target
    (world["robot"] / "parts").mkdir()
    (world["robot"] / "parts" / "arm.xacro").symlink_to(world["outside"] / "alpha_secret_name.xacro")
    reason = _refused(world, _xacro(world["robot"], '<xacro:include filename="parts/*.xacro"/>',
                                    "glob.xacro"), "matches a file outside")
    assert "secret_name" not in reason and str(world["outside"]) not in reason


def test_a_fifo_in_the_folder_is_refused_at_once(world):
    os.mkfifo(world["robot"] / "pipe.xacro")
    os.mkfifo(world["robot"] / "pipe.yaml")
    import time

    start = time.perf_counter()
    _refused(world, _xacro(world["robot"], '<xacro:include filename="pipe.xacro"/>'),
             "not a regular file")
    _refused(world, _xacro(world["robot"], "<link name=\"${xacro.load_yaml('pipe.yaml')}\"/>",
                           "y.xacro"), "not a regular file")
    assert time.perf_counter() - start < 8  # refused, not left to the 10 s timeout (twice)


# -- 3. the parent's environment --------------------------------------------------------------------

@pytest.mark.parametrize("body", [
    '<link name="$(env ROBOKIN_FAKE_TOKEN)"/>',
    '<link name="[$(optenv ROBOKIN_FAKE_TOKEN)]"/>',
    "<link name=\"${xacro.load_yaml('/proc/{ppid}/environ')}\"/>",
    "<link name=\"${xacro.load_yaml('/proc/self/environ')}\"/>",
])
def test_the_parents_environment_stays_out(world, body):
    path = _xacro(world["robot"], body.replace("{ppid}", str(os.getpid())))
    try:
        text = expand_xacro(path)
    except ParseError as exc:
        assert ENV_SECRET not in exc.reason
    else:
        assert ENV_SECRET not in text and "[]" in text
