"""Shared fixtures and independent references for the Python tests.

Every reference here is written in plain NumPy, apart from the Rust code it checks:
the nut arm's closed form, Rodrigues' formula and the literal product of exponentials.
"""

import numpy as np
import pytest
from hypothesis import HealthCheck, settings

import nutarm

settings.register_profile(
    "nutarm", derandomize=True, deadline=None, suppress_health_check=[HealthCheck.too_slow]
)
settings.load_profile("nutarm")

LENGTHS = (0.5, 1.1, 0.5)
N_RANDOM = 10_000


@pytest.fixture(scope="session")
def arm() -> nutarm.Robot:
    return nutarm.nut_arm()


@pytest.fixture(scope="session")
def random_q(arm) -> np.ndarray:
    """10,000 configurations uniform within the nut arm's limits (seeded)."""
    rng = np.random.default_rng(20261215)
    lo, hi = arm.limits.T
    return rng.uniform(lo, hi, size=(N_RANDOM, arm.dof))


def closed_form_pose(q: np.ndarray, lengths=LENGTHS) -> np.ndarray:
    """The nut arm's tool pose by trigonometry, for q of shape (..., 4).

    Position: shoulder (0, 0, L0) + (L1 + q2) along the boom u(q0, q1) + L3 along the
    forearm u(q0, q1 + q3), with u(a, b) = (cos a cos b, sin a cos b, sin b).
    Rotation: Rz(q0) R_{−y}(q1 + q3), so the tool's x axis is the forearm.
    """
    l0, l1, l3 = lengths
    q0, q1, q2, q3 = np.moveaxis(q, -1, 0)
    phi = q1 + q3
    cy, sy, cp, sp = np.cos(q0), np.sin(q0), np.cos(phi), np.sin(phi)
    r = l1 + q2
    t = np.zeros(q.shape[:-1] + (4, 4))
    t[..., 0, 3] = r * cy * np.cos(q1) + l3 * cy * cp
    t[..., 1, 3] = r * sy * np.cos(q1) + l3 * sy * cp
    t[..., 2, 3] = l0 + r * np.sin(q1) + l3 * sp
    t[..., 0, :3] = np.stack([cy * cp, -sy, -cy * sp], -1)
    t[..., 1, :3] = np.stack([sy * cp, cy, -sy * sp], -1)
    t[..., 2, :3] = np.stack([sp, np.zeros_like(sp), cp], -1)
    t[..., 3, 3] = 1.0
    return t


def skew(w: np.ndarray) -> np.ndarray:
    return np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])


def exp6(screw: np.ndarray, theta: float) -> np.ndarray:
    """e^{[S]θ} by Lynch & Park eq. 3.88 (revolute/helical) and 3.89 (prismatic)."""
    w, v = screw[:3], screw[3:]
    t = np.eye(4)
    if np.linalg.norm(w) < 1e-12:
        t[:3, 3] = v * theta
        return t
    W = skew(w)
    t[:3, :3] = np.eye(3) + np.sin(theta) * W + (1 - np.cos(theta)) * W @ W
    g = np.eye(3) * theta + (1 - np.cos(theta)) * W + (theta - np.sin(theta)) * W @ W
    t[:3, 3] = g @ v
    return t


def poe(screws: np.ndarray, home: np.ndarray, q: np.ndarray) -> np.ndarray:
    """T(q) = e^{[S0]q0} ⋯ e^{[Sn]qn} M, literally."""
    t = np.eye(4)
    for s, qi in zip(screws, q, strict=True):
        t = t @ exp6(s, qi)
    return t @ home


def adjoint(t: np.ndarray) -> np.ndarray:
    r, p = t[:3, :3], t[:3, 3]
    ad = np.zeros((6, 6))
    ad[:3, :3] = r
    ad[3:, 3:] = r
    ad[3:, :3] = skew(p) @ r
    return ad
