"""One frame of the simulation by MuJoCo's offscreen renderer, in a child process:
MuJoCo picks its OpenGL back end (``MUJOCO_GL``) once, at import, so each back end is
tried in a fresh interpreter: EGL, then OSMesa.

    python -m nutarm.sim.render MODEL.xml OUT.png LOOKAT_X LOOKAT_Y LOOKAT_Z Q...
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np

BACKENDS = ("egl", "osmesa")
WIDTH, HEIGHT = 800, 600


def frame(model: Path, out: Path, q: np.ndarray, lookat: np.ndarray) -> str | None:
    """Renders the arm at ``q`` into ``out``; the back end that worked, or None (then
    the frame is skipped: no offscreen OpenGL here)."""
    args = [str(model), str(out), *map(repr, map(float, lookat)), *map(repr, map(float, q))]
    for backend in BACKENDS:
        env = os.environ | {"MUJOCO_GL": backend, "PYOPENGL_PLATFORM": backend}
        done = subprocess.run(
            [sys.executable, "-m", "nutarm.sim.render", *args],
            env=env,
            capture_output=True,
            timeout=120,
        )
        if done.returncode == 0 and out.exists():
            return backend
    return None


def main(argv: list[str]) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import mujoco

    model = mujoco.MjModel.from_xml_path(argv[0])
    data = mujoco.MjData(model)
    lookat = np.array([float(x) for x in argv[2:5]])
    data.qpos[:] = [float(x) for x in argv[5:]]
    mujoco.mj_forward(model, data)
    camera = mujoco.MjvCamera()
    camera.lookat[:] = lookat
    camera.distance, camera.azimuth, camera.elevation = 2.6, 120.0, -12.0
    with mujoco.Renderer(model, HEIGHT, WIDTH) as renderer:
        renderer.update_scene(data, camera=camera)
        pixels = renderer.render()
    plt.imsave(argv[1], pixels)


if __name__ == "__main__":
    main(sys.argv[1:])
