"""`nutarm report`: it builds, its figures are real PNGs, its HTML needs no network, and the
seed-vs-nutarm table is computed (each number checked against an independent computation
or shown to follow the model) — and the seed's errors, re-run, give the seed's numbers."""

from __future__ import annotations

import base64
import re
import struct
from pathlib import Path

import numpy as np
import pytest

import nutarm
from nutarm.cli import main
from nutarm.drawing import report_figures as figures
from nutarm.report import forensics, seed
from nutarm.report import seed_errors as se
from nutarm.report.build import build_report

EXPECTED_FIGURES = {
    "model_home.png",
    "fk_configurations.png",
    "ik_solutions.png",
    "ik_convergence.png",
    "velocity_ellipsoid.png",
    "statics.png",
    "workspace.png",
    "shoulder_torque.png",
}
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


@pytest.fixture(scope="module")
def quick_report(tmp_path_factory) -> tuple[Path, str]:
    out = tmp_path_factory.mktemp("report")
    import contextlib
    import io

    stdout = io.StringIO()
    with contextlib.redirect_stdout(stdout):
        assert main(["report", "--quick", "--out", str(out)]) == 0
    return out, stdout.getvalue()


def png_size(data: bytes) -> tuple[int, int]:
    assert data[:8] == PNG_SIGNATURE, "not a PNG"
    assert data[12:16] == b"IHDR"
    return struct.unpack(">II", data[16:24])


# --- the command builds -------------------------------------------------------------


def test_quick_report_writes_html_markdown_and_summary(quick_report):
    out, stdout = quick_report
    assert (out / "report.html").stat().st_size > 10_000
    md = (out / "report.md").read_text(encoding="utf-8")
    for title in (
        "Seed vs nutarm",
        "The model",
        "Forward kinematics",
        "Inverse kinematics",
        "Velocity kinematics",
        "Statics",
        "Workspace",
    ):
        assert f"## {title}" in md
    assert "seed vs nutarm:" in stdout and "report.html" in stdout
    assert "nutarm's numeric IK" in md and "unavailable" not in md
    # Both readings of the seed's stopping rule, with the engine's numbers.
    stated = se.seed_descent([16.0, 0.0, 6.0]).stop(se.THETA_STEP_RULE)
    assert f"read as a step on θ, stops at iteration {stated} " in md
    assert "only at iterations 1212–1221 (and p̂ with it at 1216–1221)" in md


def test_every_figure_is_a_png_of_the_expected_size(quick_report):
    out, _ = quick_report
    assert {p.name for p in out.glob("*.png")} == EXPECTED_FIGURES
    for name in EXPECTED_FIGURES:
        assert png_size((out / name).read_bytes()) == figures.SIZE, name


def test_markdown_references_exactly_the_figures_beside_it(quick_report):
    out, _ = quick_report
    md = (out / "report.md").read_text(encoding="utf-8")
    assert set(re.findall(r"!\[[^\]]*\]\(([^)]+)\)", md)) == EXPECTED_FIGURES


def test_html_is_self_contained(quick_report):
    out, _ = quick_report
    html = (out / "report.html").read_text(encoding="utf-8")
    # Nothing to fetch: no src/href to a URL or a file, no stylesheet or script links.
    refs = re.findall(r"""(?:src|href)\s*=\s*["']([^"']*)["']""", html, flags=re.I)
    assert refs, "the figures should be embedded as img src"
    assert all(r.startswith("data:image/png;base64,") for r in refs), refs[:3]
    assert not re.search(r"<(link|script|iframe|object)\b", html, flags=re.I)
    assert not re.search(r"url\(", html, flags=re.I)
    images = [base64.b64decode(r.split(",", 1)[1]) for r in refs]
    assert len(images) == len(EXPECTED_FIGURES)
    assert all(png_size(img) == figures.SIZE for img in images)


def test_report_for_another_arm_skips_the_seed_sections(tmp_path):
    home = np.eye(4)
    home[:3, 3] = (0.7, 0.0, 0.3)
    robot = nutarm.Robot.from_poe(
        [[0, 0, 1, 0, 0, 0], [0, -1, 0, 0.3, 0, 0], [0, -1, 0, 0.3, 0, -0.4]],
        home,
        masses=[(2, 0.2, (0.4, 0.0, 0.3)), (3, 0.1, (0.7, 0.0, 0.3))],
    )
    report = build_report(robot, tmp_path, is_nut_arm=False, quick=True, log=lambda _: None)
    titles = [s.title for s in report.sections]
    assert not any(t.startswith("Seed vs nutarm") for t in titles)
    assert "Statics" in titles and report.html.exists()


# --- the seed-vs-nutarm table is computed ---------------------------------------------


@pytest.fixture(scope="module")
def table():
    return forensics.seed_vs_nutarm()


def test_table_covers_every_printed_block(table):
    seen = {r.item.split(":")[0] for r in table}
    for block in (
        "Fig. 7 case 1",
        "Fig. 7 case 2",
        "Sec. III-A",
        "Eq. 12 at Fig. 6's θ",
        "Eq. 16–18",
        "Eq. 18",
        "Eq. 23",
        "Sec. III-B text",
        "Eq. 21",
        "Eq. 22",
    ):
        assert block in seen, block
    assert {r.status for r in table} <= {
        forensics.AGREES,
        forensics.REPRODUCED,
        forensics.UNEXPLAINED,
    }


def u(a, b):
    return np.array([np.cos(a) * np.cos(b), np.sin(a) * np.cos(b), np.sin(b)])


def closed_form_tool(q, lengths=seed.SEED_LENGTHS):
    """The nut arm's tool position by docs/conventions.md's closed form (independent of nutarm)."""
    l0, l1, l3 = lengths
    return np.array([0, 0, l0]) + (l1 + q[2]) * u(q[0], q[1]) + l3 * u(q[0], q[1] + q[3])


def row(table, item):
    (r,) = [r for r in table if r.item == item]
    return r


def test_our_fk_and_ik_values_match_the_closed_form(table):
    for label, q in (("case 1", seed.FIG7_CASE1), ("case 2", seed.FIG6)):
        ours = row(table, f"Fig. 7 {label}: FK position p").ours
        np.testing.assert_allclose(ours, closed_form_tool(q), atol=1e-12)
        theta_hat = row(table, f"Fig. 7 {label}: IK θ̂")
        target = seed.FK_T_CASE1.value[:3, 3] if label == "case 1" else seed.FK_T_CASE2.value[:3, 3]
        np.testing.assert_allclose(closed_form_tool(theta_hat.ours), target, atol=1e-12)
        p_hat = row(table, f"Fig. 7 {label}: p̂ = FK(θ̂)").ours
        np.testing.assert_allclose(p_hat, closed_form_tool(theta_hat.seed), atol=1e-12)


def test_our_jacobian_columns_match_finite_differences_of_the_closed_form(table):
    q = seed.FIG6
    h = 1e-6
    for j in range(4):
        col = row(table, f"Eq. 12 at Fig. 6's θ: J_s column {j}").ours
        dq = np.zeros(4)
        dq[j] = h
        # Space-frame linear part: v = ṗ − ω × p at the tool position p.
        p = closed_form_tool(q)
        pdot = (closed_form_tool(q + dq) - closed_form_tool(q - dq)) / (2 * h)
        np.testing.assert_allclose(col[3:], pdot - np.cross(col[:3], p), atol=1e-6)


def test_our_statics_values_follow_from_the_masses_and_virtual_work(table):
    q = seed.STATICS
    l0, l1, l3 = seed.SEED_LENGTHS
    shoulder = np.array([0, 0, l0])
    elbow = shoulder + (l1 + q[2]) * u(q[0], q[1])
    tool = closed_form_tool(q)
    weights = np.array(nutarm.builtin.DEFAULT_MASSES) * 9.81
    for k, point, w in ((1, shoulder, weights[0]), (3, elbow, weights[1]), (4, tool, weights[2])):
        f = np.array([0, 0, w])
        np.testing.assert_allclose(row(table, f"Eq. 18: F{k} force (N)").ours, f, atol=1e-12)
        np.testing.assert_allclose(
            row(table, f"Eq. 18: F{k} moment r{k} × f{k} (N·u)").ours,
            np.cross(point, f),
            atol=1e-12,
        )

    # Gravity torques by virtual work: τ = ∂V/∂q with V = Σ m g z.
    def potential(q):
        e = shoulder + (l1 + q[2]) * u(q[0], q[1])
        return weights[1] * e[2] + weights[2] * closed_form_tool(q)[2]

    h = 1e-6
    tau = [
        (potential(q + h * np.eye(4)[i]) - potential(q - h * np.eye(4)[i])) / (2 * h)
        for i in range(4)
    ]
    np.testing.assert_allclose(row(table, "Eq. 23: τ (N·u; slider N)").ours, tau, atol=1e-6)


def test_our_column_changes_with_the_model(monkeypatch, table):
    """Every non-trivial 'nutarm' value comes from the arm, not from a literal: another arm
    (lengths and masses changed) changes each of them."""
    other = nutarm.nut_arm((4.0, 10.0, 6.0), (0.07, 0.13, 0.03))
    monkeypatch.setattr(forensics, "described_arm", lambda: other)
    changed = forensics.seed_vs_nutarm()
    assert [r.item for r in changed] == [r.item for r in table]
    for before, after in zip(table, changed, strict=True):
        trivial = np.all(np.isin(np.round(np.abs(before.ours), 12), (0.0, 1.0)))
        if not trivial:
            assert not np.allclose(before.ours, after.ours), before.item


# --- the seed's errors, re-run, give the seed's numbers --------------------------------


def test_the_seeds_fk_error_reproduces_fig7_exactly():
    wrong = se.seed_fk_robot()
    assert seed.FK_T_CASE1.matches(wrong.fk(seed.FIG7_CASE1))
    assert seed.FK_T_CASE2.matches(wrong.fk(seed.FIG6))
    # … and the described arm does not.
    assert not seed.FK_T_CASE2.matches(forensics.described_arm().fk(seed.FIG6))


def test_the_seeds_fk_error_is_the_elbow_turning_about_the_shoulder():
    """Plain-numpy closed form of the erroneous arm: both pitches about (0, 0, L0)."""
    l0, l1, l3 = seed.SEED_LENGTHS
    rng = np.random.default_rng(7)
    wrong = se.seed_fk_robot()
    for q in rng.uniform(-2, 2, size=(20, 4)):
        p = np.array([0, 0, l0]) + q[2] * u(q[0], q[1]) + (l1 + l3) * u(q[0], q[1] + q[3])
        np.testing.assert_allclose(wrong.fk(q)[:3, 3], p, atol=1e-9)


def test_the_seeds_gradient_descent_reproduces_its_ik_results():
    for target, theta, p_hat in (
        ((-16.0, 0.0, 6.0), seed.IK_THETA_CASE1, seed.IK_P_CASE1),
        ((16.0, 0.0, 6.0), seed.IK_THETA_CASE2, seed.IK_P_CASE2),
    ):
        gd = se.seed_descent(target)
        at_stop = gd.q[gd.seed_stop]
        assert theta.matches(at_stop)
        assert p_hat.matches(se.seed_fk_robot().fk(at_stop)[:3, 3])
        assert seed.REPROJECTION_ERROR.matches([gd.squared[gd.seed_stop]])


def test_the_seeds_descent_is_gradient_descent_on_eq1():
    """The run the forensics read (nutarm's gradient method) against the closed form: its
    planar positions are Eq. 1's, and each step is −0.001 ∇E with ∇E by central
    differences of E = ½‖x(θ) − X‖² (tolerance 1e-9 on the step)."""
    target = (-16.0, 0.0, 6.0)  # yaw π: the radial reading matters
    gd = se.seed_descent(target, iterations=400)
    goal = np.array([16.0, 6.0])

    def planar(q):
        p = closed_form_tool(q)
        return np.array([np.hypot(p[0], p[1]), p[2]])

    def energy(q):
        return 0.5 * np.sum((planar(q) - goal) ** 2)

    np.testing.assert_array_equal(gd.goal, goal)
    for k in range(0, 400, 37):
        q = gd.q[k]
        np.testing.assert_allclose(gd.planar[k], planar(q), atol=1e-12)
        grad = [(energy(q + 1e-6 * e) - energy(q - 1e-6 * e)) / 2e-6 for e in np.eye(4)[1:]]
        np.testing.assert_allclose(gd.q[k + 1, 1:], q[1:] - 1e-3 * np.array(grad), atol=1e-9)
    np.testing.assert_allclose(gd.q[:, 0], np.pi)


def test_the_stated_rule_read_as_a_step_on_theta_is_nutarms_default_stop():
    """The report's reading of `gradient_stop="step"` on the recorded run is where the
    engine itself stops, far before the printed θ̂."""
    target = [16.0, 0.0, 6.0]
    engine = se.seed_ik_robot().ik_gradient(target)
    gd = se.seed_descent(target)
    assert gd.stop(se.THETA_STEP_RULE) == engine.iterations
    np.testing.assert_allclose(gd.q[engine.iterations], engine.q, atol=1e-15)
    assert not seed.IK_THETA_CASE2.matches(engine.q)


def test_the_seeds_statics_reproduces_its_wrenches_and_torques():
    w = se.seed_wrenches(seed.STATICS)
    for k in (1, 2, 4):
        assert seed.WRENCHES[f"F{k}"].matches(w[k])
    assert seed.WRENCHES["F3"].part(np.s_[:3]).matches(w[3, :3])
    net = se.seed_net_wrench(seed.STATICS)
    assert seed.WRENCHES["Fnet"].matches(net)
    assert seed.TAU_EQ23.matches(se.seed_torques(seed.JACOBIAN_T_EQ21.value, net))


def test_eq12_and_eq21_print_the_same_columns_in_opposite_orders():
    np.testing.assert_array_equal(seed.JACOBIAN_T_EQ21.value, seed.JACOBIAN_EQ12.value[:, ::-1].T)


def test_only_the_elbow_about_the_shoulder_among_the_printed_screws_gives_fig7():
    verdicts = {name: ok for name, _, _, ok in forensics.fk_hypotheses()}
    assert verdicts.pop("elbow about the shoulder (finding 1)")
    assert not any(verdicts.values()), verdicts


def test_printed_numbers_match_within_one_unit_of_their_last_digit():
    block = seed.printed([-8.4852, 0.5], [1e-4, 0.1])
    assert block.matches([-8.48528, 0.4905])  # truncated, rounded
    assert not block.matches([-8.4864, 0.5])
    assert not block.matches([-8.4852, 0.61])
    assert not block.matches([-8.4852])  # shape
    assert not block.matches([np.nan, 0.5])


def test_the_printed_ik_results_pin_the_seeds_stop_to_iterations_1216_to_1221():
    """The docstring's claim: θ̂ prints as the seed's for iterations 1212–1221, θ̂ and p̂
    both only for 1216–1221, which the inferred stop rule (iteration 1218) falls in and
    the stated 1e-4 rules miss. Computed here from the engine's iterates directly."""
    target = np.array([16.0, 0.0, 6.0])
    run = se.seed_ik_robot().ik_gradient(
        target,
        threshold=0,
        max_iterations=1300,
        record_q_history=True,
    )
    theta = run.q_history
    p_hat = se.seed_fk_robot().fk(theta)[:, :3, 3]

    def rounds_to(x, printed):  # numpy's 4-decimal printing, strictly
        return np.array_equal(np.round(x, 4) + 0.0, printed.value)

    at_theta = [k for k in range(len(theta)) if rounds_to(theta[k], seed.IK_THETA_CASE2)]
    window = [k for k in at_theta if rounds_to(p_hat[k], seed.IK_P_CASE2)]
    assert at_theta == list(range(1212, 1222))
    assert window == list(range(1216, 1222))
    readings, windows = forensics.stop_readings()
    assert (windows.theta, windows.both) == (at_theta, window)
    stops = {r.rule: r.iteration for r in readings}
    assert stops[se.INFERRED_RULE.name] == 1218 and readings[-1].prints_as_seed
    assert [r.prints_as_seed for r in readings] == [False, False, False, True]
    # The stated 1e-4, on the squared residual (from the engine's own error history) and
    # on its sum squared (from the closed form's planar positions): outside the window.
    first = int(np.flatnonzero(np.asarray(run.history) ** 2 < 1e-4)[0])
    assert first == stops[se.STOP_RULES[1].name] == 1154
    tool = np.array([closed_form_tool(q) for q in theta])
    residual = tool[:, [0, 2]] - [16.0, 6.0]
    slip = int(np.flatnonzero(residual.sum(axis=1) ** 2 < 1e-4)[0])
    assert slip == stops[se.STOP_RULES[2].name] == 1214
    step = np.abs(np.diff(tool[:, [0, 2]], axis=0)).sum(axis=1)
    assert int(np.flatnonzero(step < 1e-5)[0]) + 1 == 1218
    assert {first, slip}.isdisjoint(window)
