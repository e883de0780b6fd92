"""A URDF's ``<visual>`` geometry, ready to draw: the core places each visual on the
model's links (``Robot.urdf_visuals``); here the mesh files are found and read
(trimesh: STL, OBJ and COLLADA, which the core does not read) and primitives
tessellated. Drawing only: no number the viewer shows depends on these meshes.

Mesh names resolve as ``from_urdf`` resolves them: ``package://pkg/rest`` through
``package_dirs`` {pkg: folder}, ``file://`` paths as they are, others relative to the
URDF file. A package not in ``package_dirs`` is looked for as a folder of that name
above the URDF file, where ROS's source layout and example-robot-data put it."""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

import nutarm
from nutarm.viewer import meshes

MAX_MESH_BYTES = 64 * 1024 * 1024
"""The largest mesh file read (arm visuals are a few MB)."""

PLAIN = (190, 190, 195)
"""The colour of a visual with neither a URDF material nor a coloured mesh."""


class VisualError(nutarm.NutarmError):
    """A visual that cannot be drawn: its mesh file is missing, too large or unreadable."""


@dataclass(frozen=True)
class VisualMesh:
    name: str
    link: int
    """The model link carrying it (0 the base, k + 1 moved by joint k)."""
    link_name: str
    pose: np.ndarray
    """(4, 4) in that link's frame."""
    vertices: np.ndarray
    faces: np.ndarray
    color: tuple[int, int, int]


def resolve(filename: str, urdf: Path, package_dirs: dict[str, str | os.PathLike]) -> Path:
    """The file a URDF mesh name points to (see the module's docstring)."""
    if filename.startswith("package://"):
        package, _, rest = filename[len("package://") :].partition("/")
        if package in package_dirs:
            return Path(package_dirs[package]) / rest
        for folder in urdf.resolve().parents:
            if folder.name == package:
                return folder / rest
        raise VisualError(
            f"'{filename}': the package '{package}' is not in package_dirs and no folder "
            f"of that name is above {urdf}"
        )
    if filename.startswith("file://"):
        return Path(filename[len("file://") :])
    return urdf.parent / filename


def mesh_file(path: Path, scale) -> tuple[np.ndarray, np.ndarray, tuple[int, int, int] | None]:
    """Vertices (scaled), faces and the main colour (None when uncoloured) of a mesh file."""
    import trimesh

    try:
        size = path.stat().st_size
    except OSError as e:
        raise VisualError(f"{path}: {e.strerror or e}") from None
    if size > MAX_MESH_BYTES:
        raise VisualError(f"{path}: {size} bytes, over the bound of {MAX_MESH_BYTES} for a mesh")
    data = path.read_bytes()
    if path.suffix.lower() == ".dae" and (b"<!DOCTYPE" in data or b"<!ENTITY" in data):
        raise VisualError(f"{path}: a COLLADA file with a DTD is refused (entities)")
    try:
        mesh = trimesh.load(trimesh.util.wrap_as_stream(data), file_type=path.suffix[1:].lower(),
                            force="mesh")  # fmt: skip
    except Exception as e:  # trimesh and its readers raise many kinds
        raise VisualError(f"{path}: cannot read the mesh ({type(e).__name__}: {e})") from None
    if not isinstance(mesh, trimesh.Trimesh) or len(mesh.faces) == 0:
        raise VisualError(f"{path}: no triangles in the file")
    color = None
    if mesh.visual.defined:
        main = np.asarray(mesh.visual.to_color().main_color).ravel()
        color = tuple(int(c) for c in np.resize(main, 3))
    vertices = np.asarray(mesh.vertices, float) * np.asarray(scale, float)
    return vertices, np.asarray(mesh.faces), color


def load_visuals(
    urdf: str | os.PathLike,
    base: str | None = None,
    tip: str | None = None,
    package_dirs: dict[str, str | os.PathLike] | None = None,
) -> list[VisualMesh]:
    """Every visual of the chain from `base` to `tip` of the URDF file, as meshes.
    Raises `VisualError` (a `NutarmError`) naming the first that cannot be drawn."""
    urdf = Path(urdf)
    out, cache = [], {}
    for v in nutarm.Robot.urdf_visuals(urdf, base=base, tip=tip):
        color = None
        if v["type"] == "mesh_file":
            path = resolve(v["filename"], urdf, package_dirs or {})
            key = (path, tuple(v["scale"]))
            if key not in cache:
                cache[key] = mesh_file(path, v["scale"])
            vertices, faces, color = cache[key]
        else:
            vertices, faces = meshes.shape_mesh(v)
        if v["rgba"] is not None:
            color = tuple(int(round(255 * c)) for c in v["rgba"][:3])
        out.append(
            VisualMesh(
                v["name"], v["link"], v["link_name"], np.asarray(v["pose"], float),
                np.asarray(vertices, np.float32), np.asarray(faces, np.uint32), color or PLAIN,
            )
        )  # fmt: skip
    return out
