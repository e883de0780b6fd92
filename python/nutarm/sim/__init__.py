"""The robot in a physics engine: MJCF out (``mjcf``; no MuJoCo needed) and the plan run
in MuJoCo (``run``; it imports the optional ``mujoco`` package, ``pip install
nutarm[sim]``, when called)."""

from nutarm.sim.mjcf import to_mjcf
from nutarm.sim.run import SimResult, run

__all__ = ["SimResult", "run", "to_mjcf"]
