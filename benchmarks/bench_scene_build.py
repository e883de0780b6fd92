"""Building a scene from Python, part by part: `add_box` and `add_nut` n times (n =
1,000, 2,000, 4,000) against `Scene.load` reading the same parts from a TOML file in
the same run, and the growth per doubling of n (linear building gives 2). Medians of
`repeat` runs; `--quick` shortens them."""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

from timing import median_seconds

import nutarm


def build(n: int, kind: str) -> None:
    scene = nutarm.Scene()
    if kind == "box":
        for i in range(n):
            scene.add_box(f"b{i}", [0.1, 0.1, 0.1], [0.2 * i, 5.0, 0.0])
    else:
        for i in range(n):
            scene.add_nut(f"n{i}", [0.2 * i, 5.0, 0.0], [0.0, 0.0, 1.0])


def scene_file(n: int, kind: str, folder: Path) -> Path:
    if kind == "box":
        parts = [
            f'[[obstacle]]\nname = "b{i}"\ntype = "box"\nsize = [0.1, 0.1, 0.1]\n'
            f"position = [{0.2 * i}, 5.0, 0.0]\n"
            for i in range(n)
        ]
    else:
        parts = [
            f'[[nut]]\nname = "n{i}"\nposition = [{0.2 * i}, 5.0, 0.0]\naxis = [0.0, 0.0, 1.0]\n'
            for i in range(n)
        ]
    path = folder / f"{kind}{n}.toml"
    path.write_text('units = { length = "m", angle = "deg" }\n\n' + "\n".join(parts))
    return path


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="short timings (a smoke run)")
    args = parser.parse_args()
    repeat = 3 if args.quick else 7
    sizes = (1000, 2000, 4000)
    print(f"{'parts':>16} {'add_* calls':>12} {'Scene.load':>11} {'ratio':>6} {'growth':>7}")
    with tempfile.TemporaryDirectory() as tmp:
        for kind in ("box", "nut"):
            last = None
            for n in sizes:
                path = scene_file(n, kind, Path(tmp))
                adds = median_seconds(lambda n=n, k=kind: build(n, k), repeat)
                load = median_seconds(lambda p=path: nutarm.Scene.load(p), repeat)
                growth = f"{adds / last:6.2f}x" if last else f"{'':>7}"
                label = f"{n} {'boxes' if kind == 'box' else 'nuts'}"
                print(f"{label:>16} {adds:10.4f} s {load:9.4f} s {adds / load:6.2f} {growth}")
                last = adds
            print()


if __name__ == "__main__":
    main()
