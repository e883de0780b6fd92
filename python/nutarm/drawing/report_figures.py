"""The report's figures (matplotlib, Agg backend: no display needed).

Every figure has a fixed size in pixels (`SIZE`, checked by the tests), axis labels with
units and, for maps, a colour bar.
"""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402

from nutarm import Robot  # noqa: E402

DPI = 100
WIDE = (11.0, 4.6)
SIZE = (round(WIDE[0] * DPI), round(WIDE[1] * DPI))
"""(width, height) in pixels of every figure."""
COLOURS = plt.rcParams["axes.prop_cycle"].by_key()["color"]


def _figure(ncols: int = 2, three_d: tuple[int, ...] = ()):
    fig = plt.figure(figsize=WIDE, dpi=DPI, layout="constrained")
    axes = [
        fig.add_subplot(1, ncols, i + 1, projection="3d" if i in three_d else None)
        for i in range(ncols)
    ]
    return fig, axes


def _save(fig, path: Path) -> Path:
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    return path


def arm_points(robot: Robot, q: np.ndarray) -> np.ndarray:
    """Base origin, then each frame origin up to the tool, repeated points dropped."""
    frames = robot.fk_frames(q, limits="ignore")
    points = [np.zeros(3)] + [f[:3, 3] for f in frames]
    kept = [points[0]]
    for p in points[1:]:
        if np.linalg.norm(p - kept[-1]) > 1e-9:
            kept.append(p)
    return np.array(kept)


def draw_plane(ax, robot: Robot, q, colour, label=None, alpha=1.0):
    p = arm_points(robot, q)
    ax.plot(p[:, 0], p[:, 2], "-o", color=colour, label=label, alpha=alpha, lw=2.5, ms=5)
    ax.plot(p[-1, 0], p[-1, 2], "s", color=colour, ms=8, alpha=alpha)


def draw_3d(ax, robot: Robot, q, colour, label=None):
    p = arm_points(robot, q)
    ax.plot(p[:, 0], p[:, 1], p[:, 2], "-o", color=colour, label=label, lw=2.5, ms=4)


def _plane_axes(ax, title):
    ax.set_xlabel("x (m)")
    ax.set_ylabel("z (m)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(alpha=0.3)
    ax.set_title(title)


def _axes_3d(ax, title, reach):
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m)")
    ax.set_xlim(-reach, reach)
    ax.set_ylim(-reach, reach)
    ax.set_zlim(-0.2 * reach, reach)
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        axis.set_major_locator(MaxNLocator(5))
    ax.set_title(title)


def reach_of(robot: Robot) -> float:
    return float(max(np.linalg.norm(arm_points(robot, np.zeros(robot.dof)), axis=1).max(), 0.5))


def configurations(robot: Robot, configs: dict[str, np.ndarray], path: Path, title: str) -> Path:
    """The arm at each configuration, in 3-D and in the x–z plane."""
    fig, (a3, a2) = _figure(2, three_d=(0,))
    reach = 1.3 * max(np.linalg.norm(arm_points(robot, q), axis=1).max() for q in configs.values())
    for k, (name, q) in enumerate(configs.items()):
        draw_3d(a3, robot, q, COLOURS[k % len(COLOURS)], name)
        draw_plane(a2, robot, q, COLOURS[k % len(COLOURS)], name)
    _axes_3d(a3, f"{title}: 3-D", reach)
    _plane_axes(a2, f"{title}: x–z projection (side view)")
    a2.legend(fontsize=8, loc="best")
    return _save(fig, path)


def ik_convergence(
    curves: dict[str, tuple[np.ndarray, np.ndarray]],
    path: Path,
    ylabel: str = "tool position error (m)",
) -> Path:
    """Error against iteration for each curve (log scale); the legend below the panels."""
    fig, (ax, ax2) = _figure(2)
    for k, (name, (it, err)) in enumerate(curves.items()):
        style = "-" if len(it) > 1 else "o"
        width = 4 if k == 0 else 1.5  # the first curve is drawn wide so that others show on it
        for a, x in ((ax, it), (ax2, np.maximum(it, 1))):
            a.plot(
                x,
                np.maximum(err, 1e-17),
                style,
                color=COLOURS[k],
                label=name,
                lw=width,
                alpha=0.8 if k == 0 else 1.0,
            )
            if len(it) > 1:
                a.plot(x[-1], max(err[-1], 1e-17), "o", color=COLOURS[k])
    ax.set_yscale("log")
    ax2.set_xscale("log")
    ax2.set_yscale("log")
    for a, scale in ((ax, "linear"), (ax2, "log")):
        a.set_xlabel(f"iteration ({scale} scale)")
        a.set_ylabel(ylabel)
        a.grid(alpha=0.3, which="both")
    # One legend below both panels, where it cannot cover a curve.
    handles, labels = ax.get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside lower center", ncols=2, fontsize=8)
    ax.set_title("IK convergence")
    ax2.set_title("IK convergence, log–log")
    return _save(fig, path)


def ik_solutions(
    robot: Robot, targets: dict[str, np.ndarray], solutions: dict[str, np.ndarray], path: Path
) -> Path:
    fig, (a3, a2) = _figure(2, three_d=(0,))
    reach = reach_of(robot) * 1.5
    for k, (name, q) in enumerate(solutions.items()):
        draw_3d(a3, robot, q, COLOURS[k % len(COLOURS)], name)
        draw_plane(a2, robot, q, COLOURS[k % len(COLOURS)], name)
    for name, p in targets.items():
        a3.scatter(*p, marker="x", s=80, color="k")
        a2.plot(p[0], p[2], "kx", ms=12, mew=2)
        a2.annotate(name, (p[0], p[2]), textcoords="offset points", xytext=(6, 6), fontsize=8)
    _axes_3d(a3, "IK solutions (× targets)", reach)
    _plane_axes(a2, "IK solutions, x–z plane (× targets)")
    a2.legend(fontsize=7, loc="best")
    return _save(fig, path)


def velocity_ellipse(
    robot: Robot, q: np.ndarray, jacobian_world: np.ndarray, pose: str, path: Path
) -> Path:
    """The tool's linear-velocity ellipsoid {J_v q̇ : ‖q̇‖ ≤ 1} on the arm at `pose`;
    arrows are the x–z ellipse's principal semi-axes."""
    fig, (a3, a2) = _figure(2, three_d=(0,))
    fig.suptitle(f"tool velocities for joint rates ‖q̇‖ ≤ 1 at {pose}", fontsize=9)
    jv = jacobian_world[3:, :]
    tool = robot.fk(q, limits="ignore")[:3, 3]
    scale = 0.25 / max(np.linalg.svd(jv, compute_uv=False).max(), 1e-12) * reach_of(robot)
    u, s, _ = np.linalg.svd(jv)
    a, b = np.meshgrid(np.linspace(0, 2 * np.pi, 40), np.linspace(0, np.pi, 20))
    sphere = np.stack([np.cos(a) * np.sin(b), np.sin(a) * np.sin(b), np.cos(b)])
    ell = np.einsum("ij,j,jkl->ikl", u, s * scale, sphere) + tool[:, None, None]
    draw_3d(a3, robot, q, COLOURS[0], "arm")
    a3.plot_wireframe(ell[0], ell[1], ell[2], color=COLOURS[1], lw=0.5, alpha=0.6)
    _axes_3d(a3, f"velocity ellipsoid at the tool (×{scale:.2g} s)", 1.3 * reach_of(robot))
    # The x–z section of the image of the unit ball: the ellipse of J_xz.
    jxz = jv[[0, 2], :]
    u2, s2, _ = np.linalg.svd(jxz)
    t = np.linspace(0, 2 * np.pi, 200)
    ellipse = u2 @ (s2[:, None] * scale * np.stack([np.cos(t), np.sin(t)])) + tool[[0, 2], None]
    draw_plane(a2, robot, q, COLOURS[0], "arm")
    a2.plot(ellipse[0], ellipse[1], color=COLOURS[1], label="x–z velocities for ‖q̇‖ ≤ 1")
    for k in range(2):
        d = u2[:, k] * s2[k] * scale
        a2.annotate("", tool[[0, 2]] + d, tool[[0, 2]], arrowprops={"arrowstyle": "->"})
        a2.annotate(f"{s2[k]:.3g} m/s", tool[[0, 2]] + d, fontsize=8)
    a2.plot([], [], "k-", label="arrows: principal semi-axes (fastest, slowest direction)")
    _plane_axes(a2, f"x–z section; 1 m/s drawn as {scale:.2g} m")
    a2.legend(fontsize=8, loc="best")
    return _save(fig, path)


def statics(
    robot: Robot,
    q: np.ndarray,
    points: np.ndarray,
    forces: np.ndarray,
    torques: dict[str, np.ndarray],
    title: str,
    path: Path,
) -> Path:
    """Holding forces on the arm (none without masses), and the joint efforts as bars;
    `title` names the pose and the wrench."""
    fig, (ax, bars) = _figure(2)
    fig.suptitle(title, fontsize=9)
    draw_plane(ax, robot, q, COLOURS[0], "arm")
    biggest = max(np.abs(forces[:, 2]).max(), 1e-12) if len(forces) else 1.0
    scale = 0.3 * reach_of(robot) / biggest
    for p, f in zip(points, forces, strict=True):
        tip = (p[0], p[2] + f[2] * scale)
        ax.annotate(
            "",
            tip,
            (p[0], p[2]),
            annotation_clip=False,
            arrowprops={"arrowstyle": "-|>", "color": COLOURS[3], "lw": 2},
        )
        ax.annotate(f"{f[2]:.3g} N", tip, fontsize=8, annotation_clip=False)
        ax.plot(*tip, alpha=0)  # so that the limits include the arrow
    _plane_axes(
        ax,
        f"holding forces +m·g (arrows: 1 N = {scale:.2g} m)" if len(forces) else "no masses",
    )
    names = robot.joint_names
    width = 0.8 / len(torques)
    x = np.arange(len(names))
    for k, (label, tau) in enumerate(torques.items()):
        bars.bar(
            x + (k - (len(torques) - 1) / 2) * width, tau, width, label=label, color=COLOURS[k]
        )
    bars.set_xticks(
        x,
        [
            f"{n}\n({'N' if t == 'prismatic' else 'N·m'})"
            for n, t in zip(names, robot.joint_types, strict=True)
        ],
        fontsize=8,
        rotation=0 if len(names) <= 4 else 30,
        ha="center" if len(names) <= 4 else "right",
    )
    bars.set_ylabel("joint effort (N·m; N for prismatic joints)")
    bars.axhline(0, color="k", lw=0.8)
    bars.grid(alpha=0.3, axis="y")
    bars.legend(fontsize=8)
    bars.set_title("joint efforts that hold the pose")
    return _save(fig, path)


def grid_max(u, v, values, bins: int, extent) -> np.ndarray:
    """Largest value per cell of a bins × bins grid over extent (NaN where none falls)."""
    (u0, u1), (v0, v1) = extent
    i = np.clip(((u - u0) / (u1 - u0) * bins).astype(int), 0, bins - 1)
    j = np.clip(((v - v0) / (v1 - v0) * bins).astype(int), 0, bins - 1)
    grid = np.full((bins, bins), -np.inf)
    np.maximum.at(grid, (j, i), values)
    grid[np.isinf(grid)] = np.nan
    return grid


def _extent(a, b, pad=0.05):
    span = max(a.max() - a.min(), b.max() - b.min()) * (1 + pad)
    ca, cb = (a.max() + a.min()) / 2, (b.max() + b.min()) / 2
    return ((ca - span / 2, ca + span / 2), (cb - span / 2, cb + span / 2))


def maps(
    panels: list[tuple[np.ndarray, np.ndarray, np.ndarray, str, str, str, str, str]],
    path: Path,
    bins: int,
    robot: Robot | None = None,
) -> Path:
    """Side-by-side maps; each panel is (u, v, value, u label, v label, colour label, title,
    "max" or "min": which value a cell shows)."""
    fig, axes = _figure(len(panels))
    for ax, (u, v, value, ulabel, vlabel, clabel, title, reduce) in zip(axes, panels, strict=True):
        ext = _extent(u, v)
        sign = 1.0 if reduce == "max" else -1.0
        grid = sign * grid_max(u, v, sign * value, bins, ext)
        im = ax.imshow(
            grid,
            origin="lower",
            extent=(*ext[0], *ext[1]),
            cmap="viridis",
            aspect="equal",
            interpolation="nearest",
        )
        fig.colorbar(im, ax=ax, label=clabel, shrink=0.9)
        if robot is not None and vlabel.startswith("z"):
            draw_plane(ax, robot, np.zeros(robot.dof), "w", "arm at home", alpha=0.9)
            ax.legend(fontsize=7, loc="lower left", facecolor="0.6")
        ax.set_xlabel(ulabel)
        ax.set_ylabel(vlabel)
        ax.set_title(title, fontsize=10)
    return _save(fig, path)
