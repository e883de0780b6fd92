"""The browser viewer, server side (no browser): the nodes viser would draw are where the
core's forward kinematics puts them, links in contact are coloured as robot.collides
says, and the server stays on the loopback without reaching the network (the gizmo drag:
test_viewer_drag.py)."""

from __future__ import annotations

import math
import socket
import urllib.request
from pathlib import Path

import numpy as np
import pytest
from viewer_helpers import PANDA, UR5, urdf_arm, viewing

import nutarm
from nutarm import lie
from nutarm.viewer.poses import pose_of

SCENES = Path(__file__).resolve().parent.parent / "scenes"
TOL = 1e-6  # m and rotation-matrix entries: viser keeps poses as float64 arrays


def world_pose(node_chain) -> np.ndarray:
    """A node's pose in the world, composed from its parents' (viser's scene tree)."""
    t = np.eye(4)
    for node in node_chain:
        t = t @ pose_of(node)
    return t


def random_q(robot, n, seed=0):
    lo, hi = robot.limits.T
    lo, hi = np.maximum(lo, -math.pi), np.minimum(hi, math.pi)
    return np.random.default_rng(seed).uniform(lo, hi, size=(n, robot.dof))


@pytest.fixture(scope="module")
def flange():
    return nutarm.Scene.load(SCENES / "flange.toml")


def test_setting_q_moves_every_link_node_to_fk(flange):
    arm = nutarm.nut_arm()
    with viewing(arm, flange) as v:
        for q in random_q(arm, 8):
            v.q = q
            np.testing.assert_array_equal(v.q, q)
            # link k's node against fk(q, link=link k) (the core's other entry point).
            for k, node in enumerate(v.robot_nodes.links):
                want = arm.fk(q, link=arm.link_names[k], limits="ignore")
                np.testing.assert_allclose(pose_of(node), want, atol=TOL)
            np.testing.assert_allclose(pose_of(v.robot_nodes.tool), arm.fk(q), atol=TOL)
            # A shape's mesh in the world: its link's pose times its placement.
            shapes = arm.collision_shapes
            assert len(shapes) == len(v.robot_nodes.meshes)
            for s, mesh in zip(shapes, v.robot_nodes.meshes, strict=True):
                want = arm.fk(q, link=arm.link_names[s["link"]]) @ np.asarray(s["pose"])
                np.testing.assert_allclose(
                    world_pose([v.robot_nodes.links[s["link"]], mesh]), want, atol=TOL
                )
            # The sliders show q in degrees and metres.
            for i, kind in enumerate(arm.joint_types):
                shown = v.joints.sliders[i].value
                assert shown == pytest.approx(q[i] if kind == "prismatic" else math.degrees(q[i]))


@pytest.mark.parametrize("which", [UR5, PANDA], ids=["ur5", "panda"])
def test_urdf_arm_without_geometry_is_a_stick_figure_through_the_joints(which):
    ur5 = urdf_arm(which)
    with viewing(ur5) as v:
        lo, hi = ur5.limits.T
        assert np.all(v.q >= lo) and np.all(v.q <= hi)  # starts within the limits
        q = random_q(ur5, 1, seed=3)[0]
        v.q = q
        frames = ur5.fk_frames(q)
        np.testing.assert_allclose(pose_of(v.robot_nodes.tool), ur5.fk(q), atol=TOL)
        ends = np.asarray(v.robot_nodes.stick.points)[:, 1]
        np.testing.assert_allclose(ends, frames[:, :3, 3], atol=1e-5)  # float32 points
        assert v.readout.distance is None


def test_a_slider_moved_by_the_user_moves_the_arm():
    arm = nutarm.nut_arm()
    with viewing(arm) as v:
        v.joints.sliders[2].value = 0.7  # what a browser's edit of the slider's box does
        assert v.q[2] == pytest.approx(0.7)
        np.testing.assert_allclose(pose_of(v.robot_nodes.tool), arm.fk(v.q), atol=TOL)
        # One control per joint: viser's slider has its own number box (issue 29, item 8).
        assert not hasattr(v.joints, "fields")


def test_the_candidate_table_does_not_contradict_itself():
    """A colliding candidate shows no clearance beside "hits"; an arm without effort
    limits shows no margin ratio of 1.00 (issue 29, item 8)."""
    from types import SimpleNamespace as Row

    from nutarm.viewer.task_panel import candidate_table

    hit = Row(label="front", feasible=False, failures=["collision"], clearance=0.058,
              margin_ratio=1.0)  # fmt: skip
    free = Row(label="back", feasible=True, failures=[], clearance=0.031, margin_ratio=0.4)
    result = Row(nut="nut0", feasible=True, candidates=[hit, free], reasons=[])
    unlimited = candidate_table(result, limited=False).splitlines()
    assert unlimited[4] == "| 0 | front | collision | in contact | no limits |"
    assert unlimited[5] == "| 1 | back | ok | 31.0 mm | no limits |"
    limited = candidate_table(result, limited=True).splitlines()
    assert limited[5] == "| 1 | back | ok | 31.0 mm | 0.40 |"


def test_contact_colouring_follows_robot_collides(flange):
    arm = nutarm.nut_arm()
    seen = set()
    with viewing(arm, flange) as v:
        for q in random_q(arm, 60, seed=7):
            v.q = q
            collides = bool(arm.collides(q, flange))
            seen.add(collides)
            red = v.robot_nodes.red_links()
            assert bool(red) == collides, q
            assert v.readout.collides == collides
            assert v.readout.distance == pytest.approx(float(arm.distance(q, flange)))
    assert seen == {True, False}  # both cases were visited


def test_the_witness_points_are_the_minimum_distance_apart(flange):
    arm = nutarm.nut_arm()
    with viewing(arm, flange) as v:
        for q in random_q(arm, 30, seed=11):
            v.q = q
            if v.readout.distance > 0:
                a, b = v.readout.witness
                assert np.linalg.norm(a - b) == pytest.approx(v.readout.distance, abs=1e-7)
                np.testing.assert_allclose(np.asarray(v.scene_nodes.witness.points)[0], [a, b],
                                           atol=1e-5)  # fmt: skip


def test_task_efforts_are_the_transposed_jacobian_times_the_nut_wrench():
    arm = nutarm.nut_arm()
    scene = nutarm.Scene()
    scene.add_nut("seized", [0.5, 0.1, 0.3], [0, 0, 1], torque=20, push=30, breakaway=1.5)
    nut = scene.nut("seized")
    # The socket's moment (torque · breakaway) and push both point into the joint (−axis).
    f = np.concatenate([-20 * 1.5 * np.array([0, 0, 1]), -30 * np.array([0, 0, 1])])
    with viewing(arm, scene) as v:
        v.q = [0.1, 0.3, 0.5, -0.3]
        assert not np.any(v.readout.task)
        v.select_nut(nut.name)
        jac = arm.jacobian(v.q, "world")
        np.testing.assert_allclose(v.readout.task, jac.T @ f, atol=1e-12)
        np.testing.assert_allclose(v.readout.gravity, arm.gravity_torques(v.q), atol=1e-12)


def test_effort_bars_read_the_share_of_the_limit():
    arm = nutarm.nut_arm(efforts=[20, 2, 50, 5])
    with viewing(arm) as v:
        v.q = [0.0, 0.2, 0.9, 0.1]
        for i, bar in enumerate(v.status.bars):
            share = abs(arm.gravity_torques(v.q)[i]) / arm.effort_limits[i]
            assert bar.value == pytest.approx(100 * min(share, 1.0))


def test_show_plan_takes_a_trajectory_or_a_pair():
    arm = nutarm.nut_arm()
    t = np.array([0.0, 1.0, 2.0])
    q = np.array([[0, 0, 0.1, 0], [0.5, 0.2, 0.3, 0.1], [1.0, 0.4, 0.5, 0.2]])

    class Trajectory:
        pass

    class Plan:
        trajectory = Trajectory()

    Plan.trajectory.t, Plan.trajectory.q = t, q
    with viewing(arm) as v:
        for plan in ((t, q), Plan()):
            v.show_plan(plan)
            np.testing.assert_allclose(v.q, q[0])
        with pytest.raises(nutarm.ShapeError):
            v.show_plan((t, q[:, :3]))
        with pytest.raises(nutarm.NonFiniteError):
            v.show_plan((t[::-1], q))


def test_bad_q_is_refused():
    with viewing(nutarm.nut_arm()) as v:
        with pytest.raises(nutarm.ShapeError):
            v.q = [0, 0, 0]
        with pytest.raises(nutarm.NonFiniteError):
            v.q = [0, float("nan"), 0, 0]


def listening_addresses(port: int) -> set[str]:
    """The local addresses of TCP sockets listening on `port` (Linux /proc/net/tcp*)."""
    found = set()
    for table in ("/proc/net/tcp", "/proc/net/tcp6"):
        try:
            lines = Path(table).read_text().splitlines()[1:]
        except OSError:
            continue
        for line in lines:
            local, state = line.split()[1], line.split()[3]
            addr, hexport = local.split(":")
            if state == "0A" and int(hexport, 16) == port:
                raw = bytes.fromhex(addr)
                if len(raw) == 4:
                    found.add(socket.inet_ntop(socket.AF_INET, raw[::-1]))
                else:
                    words = b"".join(raw[i : i + 4][::-1] for i in range(0, 16, 4))
                    found.add(socket.inet_ntop(socket.AF_INET6, words))
    return found


@pytest.mark.skipif(not Path("/proc/net/tcp").exists(), reason="needs Linux's /proc/net/tcp")
def test_binds_only_to_the_loopback_by_default():
    with viewing(nutarm.nut_arm()) as v:
        port = int(v.url.rsplit(":", 1)[1].strip("/"))
        assert v.url.startswith("http://127.0.0.1:")
        assert listening_addresses(port) == {"127.0.0.1"}


def test_serves_its_bundled_client_without_the_network(monkeypatch):
    """Only loopback connections are allowed; viser must neither build its client (no
    subprocess) nor reach a share server, and the page it serves is its wheel's."""
    import subprocess

    import viser

    real_connect = socket.socket.connect
    outbound = []

    def connect(self, address):
        host = address[0] if isinstance(address, tuple) else address
        if isinstance(host, str) and host not in ("127.0.0.1", "::1", "localhost"):
            outbound.append(address)
            raise OSError(f"test: no network ({address})")
        return real_connect(self, address)

    def no_subprocess(*args, **kwargs):
        raise AssertionError(f"viser tried to run {args}")

    monkeypatch.setattr(socket.socket, "connect", connect)
    monkeypatch.setattr(subprocess, "Popen", no_subprocess)
    monkeypatch.setattr(subprocess, "run", no_subprocess)
    monkeypatch.setattr(viser.ViserServer, "request_share_url", no_subprocess)
    with viewing(nutarm.nut_arm(), nutarm.Scene.load(SCENES / "flange.toml")) as v:
        with urllib.request.urlopen(v.url, timeout=10) as page:
            html = page.read().decode()
    bundled = Path(viser.__file__).parent / "client" / "build" / "index.html"
    assert "<title>" in html and html.strip() == bundled.read_text().strip()
    assert outbound == []


def test_the_rotation_helpers_round_trip():
    r = lie.rpy_to_rotation([0.3, -0.7, 1.9])
    t = np.eye(4)
    t[:3, :3] = r

    class Node:
        pass

    from nutarm.viewer.poses import place

    n = Node()
    place(n, t)
    np.testing.assert_allclose(pose_of(n), t, atol=1e-12)
    assert abs(n.wxyz[0]) == pytest.approx(math.cos(math.acos((np.trace(r) - 1) / 2) / 2))


def test_picking_a_nut_checks_the_task_poses_the_arm_and_lists_candidates(flange):
    arm = nutarm.nut_arm(efforts=[20, 20, 50, 5])
    nut = flange.nuts[0]
    with viewing(arm, flange) as v:
        v.task.pick.value = nut.name  # what the browser's dropdown does
        assert v._nut is not None and v._nut.name == nut.name
        result = v.task.check_task()
        want = arm.check_task(flange, nut.name)
        np.testing.assert_array_equal(v.q, want.q)
        for i, c in enumerate(want.candidates):
            assert f"| {i} | {c.label} |" in v.task.table.content
        for reason in want.reasons:
            assert reason in v.task.table.content
        # The viewer's efforts at the chosen posture are the task check's (gravity + JᵀF).
        np.testing.assert_allclose(v.readout.effort, result.efforts, rtol=1e-12, atol=1e-12)
        # Another candidate, picked in its dropdown, poses the arm there.
        v.task.candidate.value = v.task.candidate.options[-1]
        np.testing.assert_array_equal(v.q, want.candidates[-1].q)


def test_checking_without_a_nut_asks_for_one(flange):
    with viewing(nutarm.nut_arm(), flange) as v:
        assert v.task.check_task() is None
        assert "Pick a nut" in v.task.table.content


def test_the_reach_envelope_is_within_the_arms_outer_reach():
    arm = nutarm.nut_arm()
    with viewing(arm) as v:
        assert v.envelope.cloud is None  # computed on demand only
        v.envelope.toggle.value = True
        points = np.asarray(v.envelope.cloud.points, float)
    # Shoulder at (0, 0, L0); the farthest tool point is L1 + the slide's 1 m + L3 away.
    reach = np.linalg.norm(points - [0, 0, 0.5], axis=1)
    assert reach.max() <= 1.1 + 1.0 + 0.5 + 1e-6
    assert reach.max() > 2.4  # 10,000 samples come near it
    assert len(points) == 10_000


def test_save_writes_the_posture(tmp_path):
    import json

    arm = nutarm.nut_arm()
    with viewing(arm) as v:
        v.save_dir = tmp_path
        v.q = [0.1, 0.2, 0.3, 0.4]
        (path,) = v.save()  # no browser client: the posture alone
        saved = json.loads(path.read_text())
    assert saved["q"] == pytest.approx([0.1, 0.2, 0.3, 0.4])
    assert saved["units"] == ["rad", "rad", "m", "rad"]
    np.testing.assert_allclose(saved["tool"], arm.fk([0.1, 0.2, 0.3, 0.4]), atol=1e-12)
