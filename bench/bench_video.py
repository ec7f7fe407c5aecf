"""Benchmark: what `tidyplan episode --video` costs. Goal: a 5-object episode with video in <= 1.5x the
time of the same episode without it.

Each seeded O = 5 episode runs without video and with video (the default 384x288 room camera at 10 fps,
8x simulated time), interleaved so both see the same machine load; the model cache is warmed first.
Prints wall and CPU seconds (this process plus its children: planners, ffmpeg) per pair and the
ratios, the frames written and the render time per frame, and the load average. Synthetic scenario.

    PYTHONPATH=. python bench/bench_video.py [--episodes 3] [--speed 8] [--fps 10]
"""

from __future__ import annotations

import argparse
import os
import resource
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from tidyplan.episode import EpisodeConfig, run_episode


def cpu() -> float:
    own = resource.getrusage(resource.RUSAGE_SELF)
    kids = resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + kids.ru_utime + kids.ru_stime


def timed(cfg: EpisodeConfig) -> tuple[float, float, object]:
    w0, c0 = time.perf_counter(), cpu()
    res = run_episode(cfg, progress=lambda msg: None)
    return time.perf_counter() - w0, cpu() - c0, res


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--episodes", type=int, default=3)
    ap.add_argument("--speed", type=float, default=8.0)
    ap.add_argument("--fps", type=int, default=10)
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        cache = str(Path(tmp) / "cache")
        base = dict(n_table=5, images=False, cache_dir=cache)
        run_episode(EpisodeConfig(user=0, seed=0, n_table=1, images=False, cache_dir=cache), progress=lambda m: None)
        rows = []
        load0 = os.getloadavg()
        for i in range(args.episodes):
            user, seed = 3 + i, 1 + i
            plain = EpisodeConfig(user=user, seed=seed, **base)
            video = EpisodeConfig(user=user, seed=seed, video=str(Path(tmp) / f"run{i}.mp4"), video_fps=args.fps,
                                  video_speed=args.speed, **base)
            w_plain, c_plain, r_plain = timed(plain)
            w_video, c_video, r_video = timed(video)
            import imageio_ffmpeg

            reader = imageio_ffmpeg.read_frames(video.video)
            meta = next(reader)
            frames = sum(1 for _ in reader)
            rows.append({"user": user, "seed": seed, "ok": r_plain.execution["ok"] and r_video.execution["ok"],
                         "wall": (w_plain, w_video), "cpu": (c_plain, c_video), "frames": frames,
                         "size": tuple(meta["size"])})
            print(f"  episode {i + 1}/{args.episodes}: user {user} seed {seed}: {w_plain:.1f} s / {w_video:.1f} s "
                  f"with video ({frames} frames)", file=sys.stderr, flush=True)
        load1 = os.getloadavg()
    print(f"\nvideo cost, O = 5 (synthetic groceries), {args.fps} fps at {args.speed:g}x simulated time, "
          f"frame {rows[0]['size'][0]}x{rows[0]['size'][1]}; load average {load0[0]:.1f} -> {load1[0]:.1f}")
    print("| user/seed | wall s: no video / video | ratio | CPU s: no video / video | ratio | frames |")
    print("|---|---|---|---|---|---|")
    for r in rows:
        (wp, wv), (cp, cv) = r["wall"], r["cpu"]
        print(f"| {r['user']}/{r['seed']} | {wp:.1f} / {wv:.1f} | {wv / wp:.2f} | {cp:.1f} / {cv:.1f} | {cv / cp:.2f} "
              f"| {r['frames']} |")
    wall_ratio = float(np.median([r["wall"][1] / r["wall"][0] for r in rows]))
    cpu_ratio = float(np.median([r["cpu"][1] / r["cpu"][0] for r in rows]))
    print(f"median ratio: wall {wall_ratio:.2f}, CPU {cpu_ratio:.2f} (goal <= 1.5: "
          f"{'met' if wall_ratio <= 1.5 else 'NOT met'} in wall time)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
