"""How fast robokin refuses hostile input and checks very large robots: the budgets the tests used to time.

Run: ``python benchmarks/limits.py`` (``--repeat N``, default 3; best of N per case, wall clock,
``time.perf_counter``).

The tests check *what* happens on each of these inputs (the finding, the error, nothing read,
nothing leaked); this measures *how long* it takes, against the budget each case had as a timed
assert in the tests before it moved here:

- the reader and the XML layer: a 50 MB file refused, an entity bomb refused, a 33 MiB document
  refused before parsing, a 40-link URDF parsed;
- ``check``: the hostile corpus of tests/checks/hostile, generated hostile files, a 50 MB file,
  every URDF rule on a 3,000-link chain, the cycle search on a 20,000-link loop;
- the xacro sandbox: one expansion of a small arm, and the memory and time limits ending an
  expansion that would run away.

Each line prints the best time, the budget and ``met`` or ``MISS``; the exit code is 1 when a
budget is missed. Timings on a shared machine vary by tens of percent between runs.
"""

from __future__ import annotations

import argparse
import os
import platform
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
HOSTILE = ROOT / "tests" / "checks" / "hostile"
XACRO_ARM = ROOT / "tests" / "io" / "data" / "xacro" / "arm.urdf.xacro"


def _best(repeat: int, fn: Callable[[], object]) -> float:
    best = float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - start)
    return best


def _expect(exc: type[BaseException], fn: Callable[[], object]) -> Callable[[], None]:
    """fn, which must raise exc (the case measures a refusal, not a success)."""
    def run() -> None:
        try:
            fn()
        except exc:
            return
        raise AssertionError(f"{fn} did not raise {exc.__name__}")
    return run


def _chain(n: int, close: bool):  # type: ignore[no-untyped-def]
    from robokin.model import Joint, Link, Robot

    links = tuple(Link(name=f"l{i}") for i in range(n))
    joints = [Joint(name=f"j{i}", type="fixed", parent=f"l{i}", child=f"l{i + 1}") for i in range(n - 1)]
    if close:
        joints.append(Joint(name="back", type="fixed", parent=f"l{n - 1}", child="l1"))
    return Robot(name="r", links=links, joints=tuple(joints))


def _cases(tmp: Path) -> list[tuple[str, float, Callable[[], object]]]:
    """(what, budget [s], the call) of every case; files are generated into ``tmp``."""
    from robokin.checks.engine import check_paths
    from robokin.checks.registry import all_rules
    from robokin.checks.rule import CheckContext
    from robokin.checks.rules.tp05_kinematic_cycle import find_cycles
    from robokin.errors import ParseError
    from robokin.io import read_urdf, robot_from_urdf_string
    from robokin.io.xacro_sandbox import expand_xacro
    from robokin.io.xml import parse_xml

    cases: list[tuple[str, float, Callable[[], object]]] = []

    # the reader and the XML layer
    huge = tmp / "huge.urdf"
    with open(huge, "wb") as fh:
        fh.write(b"<robot>")
        fh.truncate(50 * 1024 * 1024)
    cases.append(("read_urdf refuses a 50 MiB file", 0.2, _expect(ParseError, lambda: read_urdf(huge))))
    decls = '<!ENTITY a0 "lol">' + "".join(f'<!ENTITY a{i} "{f"&a{i - 1};" * 10}">' for i in range(1, 12))
    bomb = f'<?xml version="1.0"?><!DOCTYPE r [{decls}]><robot name="&a11;"><link>&a11;</link></robot>'
    cases.append(("parse_xml refuses an 11-level entity bomb", 1.0, _expect(ParseError, lambda: parse_xml(bomb))))
    big = b"<robot>" + b" " * (33 * 1024 * 1024) + b"</robot>"
    cases.append(("parse_xml refuses 33 MiB before parsing", 0.5, _expect(ParseError, lambda: parse_xml(big))))
    links = "".join(f'<link name="l{i}"><inertial><mass value="1"/><inertia ixx="1" iyy="1" izz="1"'
                    f' ixy="0" ixz="0" iyz="0"/></inertial></link>\n' for i in range(40))
    joints = "".join(f'<joint name="j{i}" type="revolute"><origin xyz="0 0 0.1" rpy="0 0 0"/>'
                     f'<parent link="l{i}"/><child link="l{i + 1}"/><axis xyz="0 0 1"/>'
                     f'<limit lower="-1" upper="1" effort="1" velocity="1"/></joint>\n' for i in range(39))
    typical = f'<robot name="r">\n{links}{joints}</robot>'.encode()
    cases.append(("robot_from_urdf_string, 40 links", 0.02, lambda: robot_from_urdf_string(typical)))

    # check
    for name in ("entity_bomb.urdf", "quadratic_blowup.urdf"):
        cases.append((f"check {name}", 0.5, lambda p=HOSTILE / name: check_paths([p])))
    secret = tmp / "secret.txt"
    secret.write_text("TOP-SECRET")
    xxe = (f'<?xml version="1.0"?>\n<!DOCTYPE r [<!ENTITY x SYSTEM "file://{secret}">]>\n'
           '<robot name="r"><link name="&x;"/></robot>\n')
    lol = ('<?xml version="1.0"?>\n<!DOCTYPE r [<!ENTITY a "aaaaaaaaaa">'
           + "".join(f'<!ENTITY {c} "{("&" + p + ";") * 10}">' for p, c in zip("abcdefgh", "bcdefghi"))
           + ']>\n<robot name="&i;"><link name="base"/></robot>\n')
    generated = {"xxe.urdf": xxe, "bomb.urdf": lol, "empty.urdf": "", "garbage.urdf": bytes(range(256)) * 4,
                 "deep.urdf": "<robot name='r'>" + "<a>" * 300 + "</a>" * 300 + "</robot>"}
    for name, text in generated.items():
        path = tmp / name
        path.write_bytes(text.encode() if isinstance(text, str) else text)
        cases.append((f"check generated {name}", 1.0, lambda p=path: check_paths([p])))
    fifty = tmp / "big.urdf"
    link = b'  <link name="l"><visual><geometry><box size="1 1 1"/></geometry></visual></link>\n'
    with fifty.open("wb") as fh:
        fh.write(b'<robot name="big">\n')
        fh.write(link * (50_000_000 // len(link)))
        fh.write(b"</robot>\n")
    cases.append(("check a 50 MB file", 2.0, lambda: check_paths([fifty])))
    robot = _chain(3000, close=False)
    rules = [r for r in all_rules() if "urdf" in r.kinds and not r.code.startswith("RK")]

    def every_rule() -> None:
        for rule_cls in rules:
            ctx = CheckContext(path="x.urdf", kind="urdf", robot=robot, options=dict(rule_cls.options))
            list(rule_cls().check(ctx))

    cases.append((f"every URDF rule ({len(rules)}) on a 3,000-link chain", 1.0, every_rule))
    loop = _chain(20000, close=True)
    cases.append(("find_cycles on a 20,000-link loop", 1.0, lambda: find_cycles({j.parent: [j] for j in loop.joints})))

    # the xacro sandbox
    cases.append(("expand_xacro, a small arm", 1.0, lambda: expand_xacro(XACRO_ARM)))
    probe = tmp / "probe.urdf.xacro"

    def limited(body: str, **kwargs: object) -> Callable[[], None]:
        def run() -> None:
            probe.write_text('<?xml version="1.0"?>\n<robot name="probe" '
                             f'xmlns:xacro="http://www.ros.org/wiki/xacro">\n{body}\n</robot>\n')
            _expect(ParseError, lambda: expand_xacro(probe, **kwargs))()
        return run

    cases.append(("xacro memory limit (512 MiB) ends 'a' * 10**10", 5.0,
                  limited('<link name="${\'a\' * 10**10}"/>', memory_mb=512)))
    cases.append(("xacro time limit (1 s) ends 9**9**9", 4.0, limited('<link name="${9**9**9}"/>', timeout_s=1.0)))

    # a 16,000-link serial chain through the command line (the security issue's goal: under 5 s each)
    deep = tmp / "chain16k.urdf"
    parts = ['<robot name="deep">', '<link name="l0"/>']
    for i in range(1, 16_001):
        parts.append(f'<link name="l{i}"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" '
                     f'iyy="0.01" iyz="0" izz="0.01"/></inertial></link>')
        parts.append(f'<joint name="j{i}" type="revolute"><parent link="l{i - 1}"/><child link="l{i}"/>'
                     '<origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>'
                     '<limit lower="-1" upper="1" effort="1" velocity="1"/></joint>')
    deep.write_text("\n".join(parts + ["</robot>"]))

    def cli(*args: str) -> Callable[[], None]:
        def run() -> None:
            out = subprocess.run([sys.executable, "-m", "robokin", *args], capture_output=True, text=True,
                                 timeout=300)
            if out.returncode not in (0, 1):
                raise RuntimeError(out.stderr[-500:])
        return run

    for what, args in (("tree", ("tree", str(deep))), ("fk", ("fk", str(deep), "--link", "l16000")),
                       ("check", ("check", "--format", "concise", str(deep))),
                       ("convert", ("convert", str(deep), "-o", str(tmp / "out16k.urdf")))):
        cases.append((f"robokin {what}, a 16,000-link chain (subprocess)", 5.0, cli(*args)))
    return cases


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3, help="runs per case; the best counts (default 3)")
    args = parser.parse_args(argv)
    import robokin

    print(f"robokin {robokin.__version__} limits benchmark: Python {platform.python_version()}, "
          f"{platform.machine()} {platform.system()}, {os.cpu_count()} CPUs, "
          f"load average {os.getloadavg()[0]:.2f}")
    missed = 0
    with tempfile.TemporaryDirectory() as folder:
        for what, budget, fn in _cases(Path(folder)):
            t = _best(args.repeat, fn)
            ok = t <= budget
            missed += not ok
            print(f"  {'met ' if ok else 'MISS'}  {what:<52} {t * 1e3:9.1f} ms  (budget {budget * 1e3:g} ms)")
    return 1 if missed else 0


if __name__ == "__main__":
    sys.exit(main())
