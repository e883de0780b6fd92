"""Type stubs of the Rust extension ``nutarm._core``."""

from collections.abc import Sequence
from typing import Literal

import numpy as np
import numpy.typing as npt

ArrayLike = npt.ArrayLike
FloatArray = npt.NDArray[np.float64]
Frame = Literal["space", "body", "world"]
LimitPolicy = Literal["raise", "warn", "ignore"]
PointMassSpec = tuple[int, float, tuple[float, float, float]]

class NutarmError(ValueError): ...
class ShapeError(NutarmError): ...
class NonFiniteError(NutarmError): ...
class JointLimitError(NutarmError): ...
class ModelError(NutarmError): ...
class ConventionError(ModelError): ...
class JointLimitWarning(UserWarning): ...

class Robot:
    """A serial chain of revolute, prismatic and helical joints."""

    @property
    def dof(self) -> int: ...
    @property
    def joint_names(self) -> list[str]: ...
    @property
    def joint_types(self) -> list[Literal["revolute", "prismatic", "helical"]]: ...
    @property
    def limits(self) -> FloatArray:
        """(dof, 2) of [lower, upper], rad or m."""
    @property
    def pitches(self) -> list[float]: ...
    @property
    def home(self) -> FloatArray:
        """The tool pose at q = 0, (4, 4)."""
    @property
    def masses(self) -> list[tuple[int, float, tuple[float, float, float]]]:
        """(link, kg, position in the link's frame); link 0 is the base."""
    def screws(self, frame: Literal["space", "body"] = "space") -> FloatArray:
        """(dof, 6) screw axes (ω, v) at home."""
    def fk(self, q: ArrayLike, *, limits: LimitPolicy = "warn") -> FloatArray:
        """(..., 4, 4) tool poses for q of shape (..., dof)."""
    def fk_frames(self, q: ArrayLike, *, limits: LimitPolicy = "warn") -> FloatArray:
        """(..., dof + 1, 4, 4): every link frame, then the tool."""
    def jacobian(
        self, q: ArrayLike, frame: Frame = "space", *, limits: LimitPolicy = "warn"
    ) -> FloatArray:
        """(..., 6, dof), rows (ω, v)."""
    def joint_torques(
        self,
        q: ArrayLike,
        wrench: ArrayLike,
        frame: Frame = "space",
        *,
        limits: LimitPolicy = "warn",
    ) -> FloatArray:
        """(..., dof): τ = Jᵀ F for the wrench (m, f) the tool applies."""
    def gravity_torques(
        self,
        q: ArrayLike,
        g: float | ArrayLike | None = None,
        *,
        limits: LimitPolicy = "warn",
    ) -> FloatArray:
        """(..., dof) efforts holding the point masses; g along −z or a 3-vector."""
    def potential_energy(
        self,
        q: ArrayLike,
        g: float | ArrayLike | None = None,
        *,
        limits: LimitPolicy = "warn",
    ) -> FloatArray: ...
    def with_masses(
        self, masses: Sequence[PointMassSpec], frame: Literal["home", "link"] = "home"
    ) -> Robot:
        """The same chain with these point masses; positions in the base frame at home
        or in each link's frame."""
    @staticmethod
    def from_poe(
        screws: ArrayLike,
        home: ArrayLike,
        *,
        limits: ArrayLike | None = None,
        names: Sequence[str] | None = None,
        masses: Sequence[PointMassSpec] | None = None,
    ) -> Robot: ...
    @staticmethod
    def from_dh(
        rows: ArrayLike | Sequence[dict[str, float]],
        *,
        convention: Literal["standard", "modified"],
        joint_types: str | Sequence[str],
        offsets: Sequence[float] | None = None,
        degrees: bool = False,
        tool: ArrayLike | None = None,
        limits: ArrayLike | None = None,
        names: Sequence[str] | None = None,
        masses: Sequence[PointMassSpec] | None = None,
    ) -> Robot: ...

def nut_arm(
    lengths: tuple[float, float, float] = (0.5, 1.1, 0.5),
    masses: tuple[float, float, float] = (0.05, 0.10, 0.05),
) -> Robot: ...
