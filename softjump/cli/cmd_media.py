"""`softjump video`, `softjump record` and `softjump replay`: films and recordings of a task."""

from __future__ import annotations

import argparse
import sys
from typing import Any

from softjump.cli import output


def register(subparsers) -> None:
    """Add the video, record and replay commands."""
    video = subparsers.add_parser(
        "video", help="render a task episode headless to an mp4 (tracking camera)"
    )
    _episode_arguments(video, ".mp4")
    add_video_flags(video)
    output.add_json_flag(video)
    video.set_defaults(func=_video)

    record = subparsers.add_parser(
        "record", help="record a task episode to a rerun .rrd (geometry, poses, channels)"
    )
    _episode_arguments(record, ".rrd")
    record.add_argument("--fps", type=float, default=60.0, help="samples per simulated second")
    output.add_json_flag(record)
    record.set_defaults(func=_record)

    replay = subparsers.add_parser("replay", help="open a rerun .rrd in the rerun viewer")
    replay.add_argument("file", metavar="FILE.rrd", help="recording written by softjump record")
    replay.set_defaults(func=_replay)


def add_video_flags(parser: argparse.ArgumentParser, width: int = 640, height: int = 480) -> None:
    """--width, --height, --fps, --slowdown, --camera: how `render` films (shared by commands)."""
    parser.add_argument("--width", type=int, default=width, help="frame width in px (even)")
    parser.add_argument("--height", type=int, default=height, help="frame height in px (even)")
    parser.add_argument("--fps", type=float, default=30.0, help="frames per second of video")
    parser.add_argument(
        "--slowdown", type=float, default=1.0, help="slow motion factor (1 = real time)"
    )
    parser.add_argument(
        "--camera",
        default="tracking",
        help="'tracking' (follows the robot, default) or a camera name of the model",
    )


def video_options(args: argparse.Namespace) -> dict[str, Any]:
    """The keyword arguments of `render`'s recorders that `add_video_flags` parsed."""
    return {k: getattr(args, k) for k in ("width", "height", "fps", "camera", "slowdown")}


def _episode_arguments(parser: argparse.ArgumentParser, suffix: str) -> None:
    parser.add_argument("domain", metavar="DOMAIN", help="suite domain, e.g. jumper")
    parser.add_argument("task", metavar="TASK", help="task of the domain, e.g. pillar")
    parser.add_argument("--out", required=True, metavar=f"F{suffix}", help=f"{suffix} to write")
    parser.add_argument("--seed", type=int, default=0, help="episode seed (default 0)")
    parser.add_argument(
        "--duration",
        type=float,
        default=None,
        metavar="S",
        help="simulated seconds to cover (default: the task's time limit)",
    )


def _video(args: argparse.Namespace) -> dict[str, Any]:
    from softjump import render

    return render.record_video(
        args.domain,
        args.task,
        args.out,
        seed=args.seed,
        duration_s=args.duration,
        **video_options(args),
    )


def _record(args: argparse.Namespace) -> dict[str, Any]:
    from softjump import replay

    return replay.record_rerun(
        args.domain,
        args.task,
        args.out,
        seed=args.seed,
        duration_s=args.duration,
        fps=args.fps,
    )


def _replay(args: argparse.Namespace) -> None:
    from softjump import replay

    process = replay.open_viewer(args.file)
    print(f"softjump replay: rerun viewer (pid {process.pid}) opened {args.file}", file=sys.stderr)
