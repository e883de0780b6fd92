"""Figures of a capability map (`robot.capability_map(...)`, computed in the core): the
reachability index in the vertical section through the base, and seen from above at one
height (the map is the same at every yaw, so the top view is the section turned)."""

from __future__ import annotations

import numpy as np

import nutarm


def top_view_height(cmap: nutarm.CapabilityMap, floor: float | None = 0.0) -> float:
    """The height (m) whose row holds the most capability (where the top view says
    most), among the rows above `floor` (m; None: every row)."""
    weight = (cmap.index * cmap.r).sum(axis=1)
    if floor is not None and (cmap.z >= floor).any():
        weight = np.where(cmap.z >= floor, weight, -1.0)
    return float(cmap.z[int(np.argmax(weight))])


def figure(
    cmap: nutarm.CapabilityMap,
    height: float | None = None,
    title: str = "",
    floor: float | None = 0.0,
):
    """A matplotlib figure: the vertical section (r, z) above `floor` (the base stands
    on z = 0; None draws every row) and the top view at `height` (default
    `top_view_height`). The colour scale runs from 0 to the map's largest index, and its
    label says so."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    r, z, index, res = cmap.r, cmap.z, cmap.index, cmap.resolution
    if floor is not None and (z >= floor).any():
        keep = z >= floor
        z, index = z[keep], index[keep]
    height = top_view_height(cmap, floor) if height is None else height
    row = index[int(np.clip(np.floor((height - (z[0] - res / 2)) / res), 0, len(z) - 1))]
    top = np.concatenate([-r[::-1], r])
    x, y = np.meshgrid(top, top)
    cells = np.floor(np.hypot(x, y) / res).astype(int)
    plan = np.where(cells < len(r), row[np.minimum(cells, len(r) - 1)], np.nan)
    vmax = max(float(index.max()), 1e-9)
    fig, axes = plt.subplots(1, 2, figsize=(12, 5.2), constrained_layout=True)
    extent = [-r[-1] - res / 2, r[-1] + res / 2, z[0] - res / 2, z[-1] + res / 2]
    section = np.concatenate([index[:, ::-1], index], axis=1)
    im = axes[0].imshow(section, origin="lower", extent=extent, vmin=0, vmax=vmax, cmap="magma")
    axes[0].axhline(height, color="c", lw=0.8, ls="--", label=f"top view height {height:.2f} m")
    axes[0].set(xlabel="radial distance from the base axis (m)", ylabel="z (m)")
    axes[0].set_title("vertical section through the base axis")
    axes[0].legend(loc="upper right", fontsize=8)
    span = [-r[-1] - res / 2, r[-1] + res / 2] * 2
    axes[1].imshow(plan, origin="lower", extent=span, vmin=0, vmax=vmax, cmap="magma")
    axes[1].set(xlabel="x (m)", ylabel="y (m)", title=f"top view at z = {height:.2f} m")
    for ax in axes:
        ax.set_aspect("equal")
        ax.plot([0], [0], "w+", ms=10)  # the base
    top = "1, every direction" if vmax >= 1 else f"stops at the map's largest, {vmax:.3g}"
    fig.colorbar(
        im, ax=axes, label=f"reachability index (fraction of bolt directions)\nscale: 0 to {top}"
    )
    if floor is not None:
        axes[0].axhline(floor, color="c", lw=2)
        axes[0].text(0.02, 0.02, f"floor z = {floor:g} m (nothing drawn below)",
                     transform=axes[0].transAxes, color="w", fontsize=8,
                     bbox={"fc": "k", "alpha": 0.6, "lw": 0})  # fmt: skip
    fig.suptitle(
        title
        or f"capability map: {res * 100:g} cm cells, {len(cmap.directions)} directions, "
        f"tolerance {np.degrees(cmap.tolerance):g}°"
    )
    return fig
