"""``nutarm view``: the browser viewer (viser), on the loopback unless ``--host`` says."""

from __future__ import annotations

import argparse
import sys
import threading

import numpy as np

from nutarm.cli import arm
from nutarm.cli.common import UsageError, add_command, add_model_option, base_link, q_in_si
from nutarm.cli.motion_common import add_limit_options, add_start_options, check_motion_limits

DRAWN = {
    "visual": "its URDF visual meshes",
    "collision": "its collision geometry",
    "stick": "a stick figure through its joints (no visual or collision geometry)",
}


def register(sub: argparse._SubParsersAction) -> None:
    p = add_command(
        sub,
        "view",
        help="an interactive viewer in the browser: drag the tool, watch clearance and efforts",
    )
    p.add_argument("--scene", metavar="FILE", help="a TOML scene file to show the arm in")
    p.add_argument(
        "--port",
        type=int,
        metavar="P",
        help="the TCP port to serve on, unitless (default: a free one)",
    )
    p.add_argument(
        "--host",
        default="127.0.0.1",
        help="the address to bind (default 127.0.0.1, this machine only; 0.0.0.0 = every "
        "interface, visible on the network)",
    )
    p.add_argument("--no-browser", action="store_true", help="do not open a browser")
    p.add_argument(
        "--job",
        nargs="?",
        const="",
        metavar="NAME|FILE.json",
        help="play a job: the scene's [[job]] NAME (alone: its first, else every nut in a "
        "star), planned from --from (needs --velocities and --accelerations), or a job.json "
        "that `nutarm job --out` wrote (default: no job)",
    )
    add_model_option(p)
    arm.add_arm_options(p)
    add_limit_options(p, efforts=False)
    add_start_options(p)
    p.set_defaults(run=run)


def run(args: argparse.Namespace, stop: threading.Event | None = None) -> int:
    """Serves until Ctrl-C (or until `stop` is set, for tests)."""
    import nutarm
    from nutarm.viewer import view

    if args.port is not None and not 0 <= args.port <= 65535:
        raise UsageError(f"--port {args.port}: a port is between 0 and 65535")
    scene = nutarm.Scene.load(args.scene) if args.scene else None
    if args.job is not None and not args.job.endswith(".json") and scene is None:
        raise UsageError("--job NAME plans the job of a scene: give --scene FILE (or a job.json)")
    robot = arm.mounted(arm.robot(args), scene, args)
    start = None
    if args.job is not None and not args.job.endswith(".json"):
        check_motion_limits(args, robot)
        start = (
            np.zeros(robot.dof)
            if args.start is None
            else q_in_si(robot, args.start, args.rad, "--from")
        )
    # A URDF arm is drawn with its <visual> meshes (a TOML model has none).
    urdf = args.model if args.model and not args.model.lower().endswith(".toml") else None
    viewer = view(robot, scene, port=args.port, open_browser=not args.no_browser, host=args.host,
                  urdf=urdf, base=base_link(args), tip=args.tip)  # fmt: skip
    try:
        print(f"nutarm view: drawing the arm with {DRAWN[viewer.drawn]}")
        if viewer.drawing_note:
            print(f"nutarm view: {viewer.drawing_note}", file=sys.stderr)
        if args.job is not None:
            play_job(viewer, robot, scene, args.job, start)
        print(f"nutarm view: serving {viewer.url} (Ctrl-C stops)", flush=True)
        if args.host not in ("127.0.0.1", "localhost", "::1"):
            print(f"nutarm view: warning: bound to {args.host}, not only this machine",
                  file=sys.stderr)  # fmt: skip
        (stop or threading.Event()).wait()
    finally:
        # Ctrl-C goes on to the command line's one-line "interrupted" (status 130).
        viewer.close()
    return 0


def play_job(viewer, robot, scene, job: str, start) -> None:
    """Plays the job file, or plans the scene's job from ``start`` (rad, m) and plays it."""
    from nutarm.cli.motion_common import file_job

    if job.endswith(".json"):
        viewer.show_job(job)
        return
    print("nutarm view: planning the job...", flush=True)
    plan = robot.plan_job(scene, start=start, **file_job(scene, job))
    viewer.show_job(plan)
    print(f"nutarm view: playing the job, cycle time {plan.duration:.2f} s")
