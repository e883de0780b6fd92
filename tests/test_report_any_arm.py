"""`nutarm report` on arms other than the nut arm, and figures a reader can read
(issue items 14 and 15): UR5 and Panda from example-robot-data, a model without masses,
the statics at the user's pose and wrench, the manipulability index's normalisation."""

from __future__ import annotations

import contextlib
import io
import math
from importlib.metadata import distribution
from pathlib import Path

import numpy as np
import pytest

import nutarm
from nutarm.cli import main
from nutarm.drawing import report_figures as figures
from nutarm.report.build import build_report
from nutarm.report.sections.common import characteristic_length, manipulability_index, q_text


def robots() -> Path:
    where = distribution("example-robot-data").locate_file(
        "cmeel.prefix/share/example-robot-data/robots"
    )
    return Path(str(where))


UR5 = robots() / "ur_description/urdf/ur5_robot.urdf"
PANDA = robots() / "panda_description/urdf/panda.urdf"
Q_DEG = [10, -60, 80, -30, 45, 20]
WRENCH = [0.5, 0, 0, 5, 0, -10]

# Words of the seed's nut-arm analysis that must not reach another arm's report.
SEED_WORDS = ("seed's", "Seed", "nut arm", "the nut", "20 N", "Eqs.", "random (seed")


def report(out: Path, *argv) -> tuple[str, str]:
    stdout, stderr = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(stdout), contextlib.redirect_stderr(stderr):
        code = main(["report", "--quick", "--out", str(out), *map(str, argv)])
    assert code == 0, stderr.getvalue()
    return (out / "report.md").read_text(encoding="utf-8"), stdout.getvalue()


@pytest.fixture(scope="module")
def ur5_report(tmp_path_factory):
    out = tmp_path_factory.mktemp("ur5")
    md, _ = report(
        out,
        "--model",
        UR5,
        "--tip",
        "tool0",
        "--q",
        *Q_DEG,
        "--wrench",
        *WRENCH,
        "--frame",
        "body",
    )
    return md


def section(md: str, title: str) -> str:
    return md.split(f"## {title}")[1].split("\n## ")[0]


def test_ur5_report_is_the_ur5s_own(ur5_report):
    md = ur5_report
    assert md.startswith("# nutarm report: ur5_robot.urdf (tool link tool0)\n")
    for word in SEED_WORDS:
        assert word not in md, word
    titles = [line[3:] for line in md.splitlines() if line.startswith("## ")]
    assert titles == [
        "The model",
        "Forward kinematics",
        "Inverse kinematics",
        "Velocity kinematics",
        "Statics",
        "Workspace",
    ]


def test_statics_is_at_the_chosen_pose_and_wrench(ur5_report):
    robot = nutarm.Robot.from_urdf(UR5, tip="tool0")
    q = np.radians(Q_DEG)
    statics = section(ur5_report, "Statics")
    assert f"At the chosen pose, q = {q_text(robot, q)}" in statics
    assert "F = (m (0.500, 0.000, 0.000) N·m, f (5.000, 0.000, -10.000) N) in the body frame" in (
        statics
    )
    tau = robot.joint_torques(q, WRENCH, "body")
    gravity = robot.gravity_torques(q)
    for name, t, g in zip(robot.joint_names, tau, gravity, strict=True):
        row = next(line for line in statics.splitlines() if line.startswith(f"| {name} |"))
        cells = [c.strip() for c in row.split("|")[1:-1]]
        # gravity, its check, tool τ, its check, total
        assert [float(c) for c in cells[2:]] == pytest.approx([g, g, t, t, g + t], abs=1e-4), name


def test_ik_section_is_numeric_and_checked(ur5_report):
    ik = section(ur5_report, "Inverse kinematics")
    rows = [line for line in ik.splitlines() if line.startswith("| the chosen pose")]
    assert len(rows) == 4
    for row in rows:
        cells = [c.strip() for c in row.split("|")[1:-1]]
        assert cells[3] == "yes" and float(cells[4]) <= 1e-9, row


def test_panda_report_reads_as_the_pandas(tmp_path):
    md, summary = report(tmp_path, "--model", PANDA, "--tip", "panda_hand")
    assert md.startswith("# nutarm report: panda.urdf (tool link panda_hand)")
    for word in SEED_WORDS:
        assert word not in md, word
    assert "the default pose, q = (30°, 30°, 30°, -90°, 30°, 30°, 30°)" in md  # joint 4: mid
    assert "seed vs nutarm" not in summary


def test_a_model_without_masses_says_so(tmp_path):
    home = np.eye(4)
    home[:3, 3] = (0.7, 0.0, 0.3)
    robot = nutarm.Robot.from_poe(
        [[0, 0, 1, 0, 0, 0], [0, -1, 0, 0.3, 0, 0], [0, -1, 0, 0.3, 0, -0.4]], home
    )
    r = build_report(robot, tmp_path, is_nut_arm=False, quick=True, log=lambda _: None)
    md = r.markdown.read_text(encoding="utf-8")
    assert "The model has no masses, so gravity needs no joint effort" in section(md, "Statics")
    assert "The model has no masses: it needs no holding torque" in section(md, "Workspace")
    assert not (tmp_path / "shoulder_torque.png").exists()
    assert (tmp_path / "statics.png").exists()


def test_nut_arm_report_opens_with_its_own_results_and_ends_with_the_seed_table(tmp_path):
    r = build_report(nutarm.nut_arm(), tmp_path, quick=True, log=lambda _: None)
    titles = [s.title for s in r.sections]
    assert titles[0] == "The model" and titles[-1].startswith("Seed vs nutarm")


def test_figures_name_their_pose_and_wrench_and_explain_arrows_and_scale(ur5_report, tmp_path):
    robot = nutarm.Robot.from_urdf(UR5, tip="tool0")
    r = build_report(
        robot, tmp_path, is_nut_arm=False, quick=True, log=lambda _: None, q=np.radians(Q_DEG)
    )
    captions = {
        b.path.name: b.caption
        for s in r.sections
        for b in s.blocks
        if isinstance(b, nutarm.report.document.Figure)
    }
    statics, velocity = captions["statics.png"], captions["velocity_ellipsoid.png"]
    pose = f"q = {q_text(robot, np.radians(Q_DEG))}"
    assert pose in statics and "F = (m (0.000, 0.000, 0.000) N·m, f (0.000, 0.000, -10.000)" in (
        statics
    )
    assert pose in velocity and "arrows are" in velocity and "scale" in velocity
    assert "dimensionless" in captions["workspace.png"]


def test_maps_get_a_unitless_index_and_absolute_torques(monkeypatch, tmp_path):
    seen = []
    original = figures.maps

    def spy(panels, path, bins, robot=None):
        seen.extend(panels)
        return original(panels, path, bins, robot)

    monkeypatch.setattr(figures, "maps", spy)
    build_report(nutarm.nut_arm(), tmp_path, quick=True, log=lambda _: None)
    index = [p for p in seen if "manipulability" in p[5]]
    torque = [p for p in seen if "τ" in p[5]]
    assert len(index) == 2 and all("dimensionless" in p[5] and "m³" not in p[5] for p in index)
    assert len(torque) == 2 and all("|τ|" in p[5] for p in torque)
    # The best posture is the smallest magnitude, not the most negative torque.
    assert all(np.all(p[2] >= 0) for p in torque)
    assert {p[7] for p in torque} == {"max", "min"}


def test_ik_convergence_legend_is_outside_the_axes(monkeypatch, tmp_path):
    kept = []
    monkeypatch.setattr(figures, "_save", lambda fig, path: kept.append(fig) or path)
    curves = {"a": (np.arange(1, 50), np.logspace(0, -10, 49)), "b": (np.array([3]), [1e-3])}
    figures.ik_convergence(curves, tmp_path / "c.png")
    fig = kept[0]
    fig.canvas.draw()
    assert all(ax.get_legend() is None for ax in fig.axes) and len(fig.legends) == 1
    box = fig.legends[0].get_window_extent()
    for ax in fig.axes:
        assert not box.overlaps(ax.get_window_extent())


# --- the manipulability index --------------------------------------------------------


def two_link(a1: float, a2: float) -> nutarm.Robot:
    home = np.eye(4)
    home[:3, 3] = (a1 + a2, 0, 0)
    return nutarm.Robot.from_poe([[0, 0, 1, 0, 0, 0], [0, 0, 1, 0, -a1, 0]], home)


@pytest.mark.parametrize("q2", [0.0, 0.3, -1.2, math.pi / 2, 3.0])
def test_index_of_a_planar_two_link_arm_is_its_normalised_jacobian_determinant(q2):
    # det J = a1 a2 sin q2 for the planar 2R arm (any textbook); L = a1 + a2.
    a1, a2 = 0.7, 0.4
    robot = two_link(a1, a2)
    length = characteristic_length(robot)
    assert length == pytest.approx(a1 + a2, abs=1e-15)
    w = manipulability_index(robot, np.array([0.4, q2]), length)
    assert w == pytest.approx(a1 * a2 * abs(math.sin(q2)) / (a1 + a2) ** 2, abs=1e-15)


def test_index_does_not_change_when_the_arm_is_scaled():
    rng = np.random.default_rng(9)
    small, big = nutarm.nut_arm(), nutarm.nut_arm((5.0, 11.0, 5.0))
    q = rng.uniform(*small.limits.T, size=(200, 4))
    q_big = q * [1, 1, 10, 1]  # the slider's length scales with the arm
    w_small = manipulability_index(small, q, characteristic_length(small))
    w_big = manipulability_index(big, q_big, characteristic_length(big))
    np.testing.assert_allclose(w_big, w_small, rtol=1e-12)
