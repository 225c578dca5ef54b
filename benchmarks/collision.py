"""Self-collision: the SRDF matrix and collision-free IK, beside the same work through Pinocchio
and coal, and robokin's matrices against the SRDFs published in example-robot-data.

    pip install -e .[bench,collision]      # example-robot-data brings the robots' meshes and SRDFs
    python benchmarks/collision.py [--samples 10000] [--targets 100] [--skip-humanoid]

Targets (issue 20): the collision matrix of a 7-dof arm with meshes (the Panda), 10,000 samples,
in under 10 s on 2 cores; a 30-link humanoid (Talos: 60 links, 52 with meshes) in under 60 s;
collision-free IK on the Panda at no more than twice the median time of plain IK, on targets where
half of the plain answers collide.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

import numpy as np

import robokin
from robokin.collision import collision_geometry, collision_matrix
from robokin.io.srdf import read_srdf


def _erd() -> str:
    """The example-robot-data share folder the PyPI wheel installs (cmeel's prefix in site-packages)."""
    import site
    import sys

    for root in [*site.getsitepackages(), *sys.path]:
        candidate = os.path.join(root, "cmeel.prefix", "share", "example-robot-data")
        if os.path.isdir(os.path.join(candidate, "robots")):
            return candidate
    raise SystemExit("example-robot-data is not installed: pip install example-robot-data")


def _robots(erd: str) -> str:
    return os.path.join(erd, "robots")


# --- the matrix --------------------------------------------------------------------------------


def robokin_matrix(urdf: str, erd: str, samples: int, workers: int | None) -> tuple[float, object]:
    from robokin.analysis.distributed import open_client

    robot = robokin.load(urdf)
    start = time.perf_counter()
    geometry = collision_geometry(robot, package_paths=[erd])
    with open_client(None, workers) as client:
        m = collision_matrix(robot, geometry=geometry, samples=samples, random_state=0, client=client)
    return time.perf_counter() - start, m


def _pin_models(urdf: str, erd: str):  # type: ignore[no-untyped-def]
    import pinocchio as pin

    model, collision, _ = pin.buildModelsFromUrdf(urdf, package_dirs=[os.path.dirname(erd)])
    return pin, model, collision


def _pin_q(pin, model, robot, q):  # type: ignore[no-untyped-def]
    """robokin's configuration (dof,) as Pinocchio's q (nq,) (mimic joints follow their source)."""
    out = pin.neutral(model)
    values = dict(zip(robot.joint_names, q))
    for joint in robot.joints:
        if joint.mimic is not None and joint.mimic.joint in values:
            m = joint.mimic
            values[joint.name] = (m.multiplier if m.multiplier is not None else 1.0) * values[m.joint] + (
                m.offset or 0.0)
    for jid in range(1, model.njoints):
        name = model.names[jid]
        if name in values and model.joints[jid].nq == 1:
            out[model.joints[jid].idx_q] = values[name]
    return out


def pinocchio_matrix(urdf: str, erd: str, samples: int, pairs: list[tuple[str, str]]) -> tuple[float, dict]:
    """The same sampled pairs through Pinocchio's computeCollisions (coal inside), one loop."""
    from robokin.collision import random_configurations
    from robokin.collision.configurations import CHUNK

    robot = robokin.load(urdf)
    start = time.perf_counter()
    pin, model, geom = _pin_models(urdf, erd)
    link_of = [model.frames[o.parentFrame].name for o in geom.geometryObjects]
    wanted = set(pairs)
    for a in range(len(link_of)):
        for b in range(a + 1, len(link_of)):
            if tuple(sorted((link_of[a], link_of[b]))) in wanted:
                geom.addCollisionPair(pin.CollisionPair(a, b))
    data, gdata = model.createData(), pin.GeometryData(geom)
    counts: dict[tuple[str, str], int] = dict.fromkeys(pairs, 0)
    for chunk in range(-(-samples // CHUNK)):
        Q = random_configurations(robot.compiled, chunk, min(CHUNK, samples - chunk * CHUNK), 0)
        for q in Q:
            pin.computeCollisions(model, data, geom, gdata, _pin_q(pin, model, robot, q), False)
            hit = set()
            for k, cp in enumerate(geom.collisionPairs):
                if gdata.collisionResults[k].isCollision():
                    hit.add(tuple(sorted((link_of[cp.first], link_of[cp.second]))))
            for p in hit:
                counts[p] += 1
    return time.perf_counter() - start, counts


def coal_matrix(robot, geometry, samples: int, pairs: list[tuple[str, str]]) -> tuple[float, dict]:  # type: ignore[no-untyped-def]
    """The same pairs through coal directly: robokin's FK, then coal.collide on every shape pair of
    every checked link pair, one configuration at a time (no broad phase, no hulls)."""
    import coal

    from robokin.collision import random_configurations
    from robokin.collision.configurations import CHUNK

    start = time.perf_counter()
    shapes: dict[str, list] = {}
    for s in geometry.shapes:
        shapes.setdefault(s.link, []).append(s)
    request = coal.CollisionRequest()
    request.num_max_contacts, request.enable_contact = 1, False
    counts = dict.fromkeys(pairs, 0)
    for chunk in range(-(-samples // CHUNK)):
        Q = random_configurations(robot.compiled, chunk, min(CHUNK, samples - chunk * CHUNK), 0)
        poses = robot.fk(Q)
        for n in range(len(Q)):
            tf = {}
            for link, items in shapes.items():
                for s in items:
                    T = poses[link][n] @ s.T_link_shape
                    tf[id(s)] = coal.Transform3s(T[:3, :3].copy(), T[:3, 3].copy())
            for a, b in pairs:
                for sa in shapes[a]:
                    if any(coal.collide(sa.geometry, tf[id(sa)], sb.geometry, tf[id(sb)], request,
                                        coal.CollisionResult()) for sb in shapes[b]):
                        counts[(a, b)] += 1
                        break
    return time.perf_counter() - start, counts


def matrix_section(erd: str, samples: int, humanoid: bool) -> None:
    panda = os.path.join(_robots(erd), "panda_description/urdf/panda.urdf")
    print(f"== collision matrix, {samples:,} samples ==")
    t1, m = robokin_matrix(panda, erd, samples, None)
    t2, m2 = robokin_matrix(panda, erd, samples, 2)
    assert m2.reasons() == m.reasons()
    print(f"panda (7 dof + fingers, 11 links with meshes): robokin {t1:.2f} s in one process, {t2:.2f} s with "
          f"--workers 2 (target < 10 s); {m.count('Adjacent')} Adjacent, {m.count('Default')} Default, "
          f"{m.count('Always')} Always, {m.count('Never')} Never, {len(m.enabled)} to check")
    robot = robokin.load(panda)
    geometry = collision_geometry(robot, package_paths=[erd])
    sampled = sorted(p for p in m.reasons() if m.reasons()[p] in ("Never", "Always")) + [p for p, _, _ in m.enabled]
    tp, pin_counts = pinocchio_matrix(panda, erd, samples, sampled)
    tc, coal_counts = coal_matrix(robot, geometry, samples, sampled)
    never = {p for p, r in m.reasons().items() if r == "Never"}
    peers = (("pinocchio computeCollisions", tp, pin_counts), ("coal, pair by pair", tc, coal_counts))
    for name, seconds, counts in peers:
        theirs = {p for p, n in counts.items() if n == 0}
        print(f"  {name}: {seconds:.2f} s ({seconds / t1:.1f}x robokin's one process); "
              f"Never pairs {'the same' if theirs == never else f'differ: {sorted(theirs ^ never)}'}")
    if humanoid:
        talos = os.path.join(_robots(erd), "talos_data/robots/talos_reduced.urdf")
        t3, mt = robokin_matrix(talos, erd, samples, 2)
        print(f"talos (60 links, {len(mt.links)} with meshes, {len(mt.links) * (len(mt.links) - 1) // 2} pairs): "
              f"robokin {t3:.1f} s with --workers 2 (target < 60 s); {mt.count('Adjacent')} Adjacent, "
              f"{mt.count('Default')} Default, {mt.count('Always')} Always, {mt.count('Never')} Never, "
              f"{len(mt.enabled)} to check")


# --- collision-free IK ---------------------------------------------------------------------------


def ik_section(erd: str, count: int) -> None:
    from robokin.ik.collision_step import collision_step

    panda = os.path.join(_robots(erd), "panda_description/urdf/panda.urdf")
    robot = robokin.load(panda)
    step = collision_step(robot, package_paths=[erd])   # Franka's SRDF beside it: its pairs
    tip = "panda_hand"
    rng = np.random.default_rng(0)
    Q = rng.uniform(robot.compiled.lower, robot.compiled.upper, (200 * count, robot.dof))
    Q = Q[step.checker.is_free(Q)]
    T = robot.fk(Q, link=tip)
    plain = robokin.ik(robot, T, tip=tip)
    collides = plain.success & ~step.checker.is_free(plain.q)
    fine = plain.success & ~collides
    half = count // 2
    picked = np.concatenate([np.flatnonzero(collides)[:half], np.flatnonzero(fine)[:count - half]])
    print(f"== collision-free IK, panda with meshes, tip {tip}: {len(picked)} targets reached by free "
          f"configurations, {int(collides[picked].sum())} of whose plain answers collide "
          f"({collides[fine | collides].mean():.1%} of {int((fine | collides).sum())} random targets do) ==")
    for t in T[picked[:5]]:   # warm-up: kernels loaded
        robokin.ik(robot, t, tip=tip)
        robokin.ik(robot, t, tip=tip, collision_free=step)
    wall: dict[str, list[float]] = {"plain": [], "free": []}
    cpu: dict[str, list[float]] = {"plain": [], "free": []}   # the thread's CPU time: the other jobs' share left out
    ok_plain, ok_free = 0, 0
    for t in T[picked]:
        for name, kw in (("plain", {}), ("free", {"collision_free": step})):
            w, c = time.perf_counter(), time.thread_time()
            r = robokin.ik(robot, t, tip=tip, **kw)
            cpu[name].append(time.thread_time() - c)
            wall[name].append(time.perf_counter() - w)
            ok = bool(r.success and step.first_pair(r.q[None])[0] is None)
            ok_plain, ok_free = ok_plain + (ok and name == "plain"), ok_free + (ok and name == "free")
    med = statistics.median
    for clock, times in (("wall", wall), ("CPU", cpu)):
        mp, mf = med(times["plain"]), med(times["free"])
        split = {name: (np.array(times[name])[~collides[picked]], np.array(times[name])[collides[picked]])
                 for name in times}
        print(f"{clock} time: plain lm median {mp * 1e3:.3f} ms; --collision-free median {mf * 1e3:.3f} ms "
              f"({mf / mp:.2f}x plain; target <= 2x); where the plain answer is free: plain "
              f"{med(split['plain'][0]) * 1e3:.3f} ms, --collision-free {med(split['free'][0]) * 1e3:.3f} ms; "
              f"where it collides: plain {med(split['plain'][1]) * 1e3:.3f} ms, --collision-free "
              f"{med(split['free'][1]) * 1e3:.3f} ms")
    print(f"answers free of self-collision: plain {ok_plain} of {len(picked)}, --collision-free {ok_free}")
    # the check alone, beside Pinocchio's computeCollisions on the same pairs
    pin, model, geom = _pin_models(panda, erd)
    link_of = [model.frames[o.parentFrame].name for o in geom.geometryObjects]
    wanted = set(step.checker.pairs)
    for a in range(len(link_of)):
        for b in range(a + 1, len(link_of)):
            if tuple(sorted((link_of[a], link_of[b]))) in wanted:
                geom.addCollisionPair(pin.CollisionPair(a, b))
    data, gdata = model.createData(), pin.GeometryData(geom)
    qs = plain.q[picked]
    pin_qs = [_pin_q(pin, model, robot, q) for q in qs]
    start = time.perf_counter()
    pin_hits = [pin.computeCollisions(model, data, geom, gdata, q, True) for q in pin_qs]
    t_pin = (time.perf_counter() - start) / len(qs)
    start = time.perf_counter()
    ours = [step.checker.collisions(q, first=True).any() for q in qs]   # stops at the first pair too
    t_ours = (time.perf_counter() - start) / len(qs)
    agree = sum(bool(a) == bool(b) for a, b in zip(pin_hits, ours))
    print(f"one self-collision check (wall): robokin {t_ours * 1e6:.0f} us, pinocchio computeCollisions "
          f"{t_pin * 1e6:.0f} us (both stop at the first collision); verdicts agree on {agree} of {len(qs)}")


# --- agreement with the published SRDFs -----------------------------------------------------------

PUBLISHED = [
    ("panda_description/urdf/panda.urdf", "panda_description/srdf/panda.srdf"),
    ("ur_description/urdf/ur5_robot.urdf", "ur_description/srdf/ur5.srdf"),
    ("z1_description/urdf/z1.urdf", "z1_description/srdf/z1.srdf"),
    ("solo_description/robots/solo.urdf", "solo_description/srdf/solo.srdf"),
    ("go1_description/urdf/go1.urdf", "go1_description/srdf/go1.srdf"),
    ("talos_data/robots/talos_reduced.urdf", "talos_data/srdf/talos.srdf"),
]


def agreement_section(erd: str, samples: int) -> None:
    print(f"== agreement with the SRDFs example-robot-data publishes ({samples:,} samples) ==")
    for urdf, srdf in PUBLISHED:
        path, spath = os.path.join(_robots(erd), urdf), os.path.join(_robots(erd), srdf)
        if not (os.path.isfile(path) and os.path.isfile(spath)):
            print(f"{urdf}: not in this example-robot-data")
            continue
        robot = robokin.load(path)
        m = collision_matrix(robot, package_paths=[erd], samples=samples)
        theirs = {p: d.reason for p, d in read_srdf(spath).disabled_pairs().items()
                  if p[0] in m.links and p[1] in m.links}
        ours = m.reasons()
        line = [f"{urdf.split('/')[0]}: {len(m.links)} links with geometry, theirs {len(theirs)} disabled pairs, "
                f"ours {len(ours)}, both {len(set(theirs) & set(ours))}"]
        for reason in ("Adjacent", "Default", "Always", "Never"):
            t = {p for p, r in theirs.items() if r == reason}
            o = {p for p, r in ours.items() if r == reason}
            if t or o:
                line.append(f"{reason} {len(t & o)}/{len(t)} of theirs ({len(o - t)} more)")
        unreasoned = [p for p, r in theirs.items() if r not in ("Adjacent", "Default", "Always", "Never")]
        if unreasoned:
            line.append(f"{len(unreasoned)} without a Setup Assistant reason, {len(set(unreasoned) & set(ours))} "
                        "of them disabled by robokin too")
        print("; ".join(line))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--samples", type=int, default=10_000)
    parser.add_argument("--targets", type=int, default=100)
    parser.add_argument("--skip-humanoid", action="store_true")
    parser.add_argument("--skip-agreement", action="store_true")
    args = parser.parse_args()
    erd = _erd()
    print(f"{os.cpu_count()} cores, load average {os.getloadavg()[0]:.1f}")
    matrix_section(erd, args.samples, not args.skip_humanoid)
    ik_section(erd, args.targets)
    if not args.skip_agreement:
        agreement_section(erd, args.samples)


if __name__ == "__main__":
    main()
