"""The viewer in a real browser: Debian's headless chromium driven by Playwright opens the
page, the WebGL canvas draws the arm (a screenshot that is not blank and shows the arm's
colour), and a joint slider moved in the page moves the robot on the server.

Skipped, with the reason, only where no chromium is installed (`.ci/run` installs it).
NUTARM_VIEWER_SCREENSHOT=path keeps the screenshot (the README's docs/viewer.png)."""

from __future__ import annotations

import io
import os
import shutil
import time
from pathlib import Path

import numpy as np
import pytest
from viewer_helpers import viewing

import nutarm
from nutarm.viewer.poses import pose_of
from nutarm.viewer.robot_nodes import LINK_COLOR

SCENES = Path(__file__).resolve().parent.parent / "scenes"
CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"
FLAGS = ["--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader"]
VIEWPORT = {"width": 1200, "height": 800}
PANEL_LEFT = 780
"""Pixels right of this hold viser's control panel: the 3-D view is judged left of it."""
VARIANCE_FLOOR = 100.0
"""Grey-level variance (0–255 scale) of the 3-D view: a blank or one-colour canvas is ~0."""


def chromium_or_skip() -> str:
    if not Path(CHROMIUM).exists():
        pytest.skip(
            f"no chromium at {CHROMIUM}: install Debian's package (apt-get install -y "
            "chromium, which .ci/run does as root)"
        )
    pytest.importorskip("playwright.sync_api", reason="playwright (requirements/viewer.txt)")
    return CHROMIUM


def wait_until(condition, seconds: float = 15.0) -> bool:
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        if condition():
            return True
        time.sleep(0.1)
    return condition()


def test_the_page_draws_the_arm_and_its_slider_moves_the_robot(tmp_path):
    import matplotlib.image
    from playwright.sync_api import sync_playwright

    executable = chromium_or_skip()
    arm = nutarm.nut_arm(efforts=[20, 20, 50, 5])
    scene = nutarm.Scene.load(SCENES / "flange.toml")
    with viewing(arm, scene) as v, sync_playwright() as p:
        v.q = [0.05, 0.35, 0.6, -0.35]
        v.task.pick.value = scene.nuts[0].name  # the picture shows a task check's posture
        assert v.task.check_task() is not None
        browser = p.chromium.launch(executable_path=executable, args=FLAGS)
        try:
            page = browser.new_page(viewport=VIEWPORT)
            page.goto(v.url)
            page.wait_for_selector("canvas", timeout=30_000)
            time.sleep(4)  # the scene streams over the websocket, then renders
            for close in page.locator(".mantine-Notification-closeButton").all():
                close.click()  # viser's "software WebGL" toast: harmless, in the way
            time.sleep(0.5)
            shot = tmp_path / "viewer.png"
            page.screenshot(path=str(shot))

            image = matplotlib.image.imread(io.BytesIO(shot.read_bytes()))[..., :3]
            view3d = image[:, :PANEL_LEFT] * 255
            grey = view3d.mean(axis=2)
            print(f"3-D view grey-level variance {grey.var():.1f} (floor {VARIANCE_FLOOR})")
            assert grey.var() > VARIANCE_FLOOR
            # The arm's own colour is on screen (lit, so within a margin of it).
            near = np.abs(view3d - np.array(LINK_COLOR)).max(axis=2) < 60
            assert near.sum() > 200, "no pixels of the arm's colour in the 3-D view"

            before_q = v.q
            before_pose = pose_of(v.robot_nodes.links[1])
            slider = page.get_by_role("slider").first  # the base yaw's thumb
            slider.focus()
            for _ in range(20):
                page.keyboard.press("ArrowRight")
            assert wait_until(lambda: not np.allclose(v.q, before_q)), "the server saw no move"
            assert v.q[0] > before_q[0]
            np.testing.assert_array_equal(v.q[1:], before_q[1:])
            moved = pose_of(v.robot_nodes.links[1])
            assert not np.allclose(moved, before_pose)
            np.testing.assert_allclose(moved, arm.fk(v.q, link="link1"), atol=1e-9)

            # The save button's work: the posture and the browser's render of it.
            v.save_dir = tmp_path / "saved"
            (client,) = v.server.get_clients().values()
            posture, render = v.save(client=client)
            assert posture.exists()
            pixels = matplotlib.image.imread(render)[..., :3]
            assert pixels.shape[:2] == (720, 1080) and (pixels * 255).mean(axis=2).var() > 1
        finally:
            browser.close()
    keep = os.environ.get("NUTARM_VIEWER_SCREENSHOT")
    if keep:
        Path(keep).parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(shot, keep)
