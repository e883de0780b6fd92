"""The arm moving along a timed plan, as an animated GIF: the scene's side and top views
(``scene_view.draw``) with the arm redrawn at each frame, the tool point's trail, and the
time and segment in the title. Frames are taken evenly in time (real speed at ``fps``,
or faster when the motion is long: at most ``max_frames``)."""

from __future__ import annotations

import io
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from nutarm import Robot, Scene
    from nutarm.motion import Plan


def frame_times(duration: float, fps: float, max_frames: int) -> np.ndarray:
    n = int(np.clip(np.ceil(duration * fps), 2, max_frames))
    return np.linspace(0.0, duration, n)


def phase_at(phases, t: np.ndarray) -> list[str]:
    """The segment name at each time (``Trajectory.phases``)."""
    ends = np.array([p[2] for p in phases])
    return [phases[min(np.searchsorted(ends, tk), len(phases) - 1)][0] for tk in t]


def gif(robot: Robot, scene: Scene, plan: Plan, fps: float = 12.0, max_frames: int = 90) -> bytes:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from PIL import Image

    from nutarm.drawing.scene_view import VIEWS, arm_shapes, draw, polygons

    tr = plan.trajectory
    times = frame_times(tr.duration, fps, max_frames)
    idx = np.minimum(np.searchsorted(tr.t, times), len(tr.t) - 1)
    qs = tr.q[idx]
    tool = robot.fk(tr.q, limits="ignore")[:, :3, 3]
    labels = phase_at(tr.phases, times) if tr.phases else ["at rest"] * len(times)
    fig = draw(scene, robot, qs[0])
    fig.set_dpi(60)
    # At 60 dpi the figure's default 10-point text is some 8 pixels high: too small to
    # read in a GIF shown at its size. Text goes up to about 15 pixels.
    for text in fig.findobj(lambda a: hasattr(a, "set_fontsize")):
        text.set_fontsize(max(text.get_fontsize() * 1.6, 14))
    # The arm is the second collection of each view (after the obstacles), the tool
    # point's marker its first line.
    arms = [ax.collections[1] for ax in fig.axes]
    marks = [ax.lines[0] for ax in fig.axes]
    trails = []
    for ax, (_, i, j, _, _) in zip(fig.axes, VIEWS, strict=True):
        ax.plot(tool[:, i], tool[:, j], color="#1f5fbf", lw=0.8, alpha=0.35)
        (trail,) = ax.plot([], [], color="#1f5fbf", lw=1.6)
        trails.append(trail)
    title = fig.suptitle(f"t = {tr.duration:.2f} s of {tr.duration:.2f} s: approach", fontsize=18)
    fig.tight_layout()  # room for the larger text, the title included
    moving = [*arms, *marks, *trails]
    # The scene is drawn once; each frame redraws only what moves on top of it (blitting).
    for a in [*moving, title]:
        a.set_animated(True)
    canvas = fig.canvas
    canvas.draw()
    background = canvas.copy_from_bbox(fig.bbox)
    frames = []
    for k in range(len(qs)):
        shapes = arm_shapes(robot, qs[k])
        here = tool[idx[k]]
        for arm, mark, trail, (_, i, j, _, _) in zip(arms, marks, trails, VIEWS, strict=True):
            arm.set_verts(polygons(shapes, i, j))
            mark.set_data([here[i]], [here[j]])
            trail.set_data(tool[: idx[k] + 1, i], tool[: idx[k] + 1, j])
        title.set_text(f"t = {times[k]:.2f} s of {tr.duration:.2f} s: {labels[k]}")
        canvas.restore_region(background)
        for a in moving:
            a.axes.draw_artist(a)
        fig.draw_artist(title)
        rgba = np.asarray(canvas.buffer_rgba())
        frames.append(Image.fromarray(rgba[..., :3].copy()))
    plt.close(fig)
    buf = io.BytesIO()
    frames[0].save(
        buf, format="GIF", save_all=True, append_images=frames[1:], duration=1000 / fps, loop=0
    )
    return buf.getvalue()
