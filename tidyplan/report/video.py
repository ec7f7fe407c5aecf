"""Watching the robot: frames from a room camera at a steady rate of simulated time, written as MP4,
and a pacer that slows pybullet's GUI to real time. Both listen to the robot's clock (`robot.clock`)."""

from __future__ import annotations

import os
import time
from pathlib import Path

import numpy as np

from tidyplan.errors import InputError

# The room overview at video size (width and height multiples of 16, as H.264 likes them). Each frame
# costs a TinyRenderer pass (about 0.05-0.1 s here, mostly fixed cost), so the size is modest and the
# video is a time-lapse: one frame per DEFAULT_SPEED / DEFAULT_FPS simulated seconds (bench_episode.py).
VIDEO_CAMERA = dict(eye=(1.4, -2.9, 2.2), target=(-0.2, 1.2, 0.7), fov=60.0, width=448, height=336)
DEFAULT_FPS = 10
DEFAULT_SPEED = 8.0


class VideoRecorder:
    """Records `client` through `camera` into the MP4 `path`, played at `fps` frames a second and `speed`
    x simulated time: one frame per `speed`/`fps` s of simulated time that the robot's clock reports
    (`tick`), plus `hold(seconds)` stills; the file is written by
    imageio-ffmpeg's bundled ffmpeg (H.264, yuv420p). Use as a context manager; `frames` counts frames
    written, `render_seconds` the wall time spent rendering."""

    def __init__(self, client: int, path: str | Path, *, fps: int = DEFAULT_FPS, speed: float = DEFAULT_SPEED,
                 camera: dict | None = None):
        if fps <= 0 or speed <= 0:
            raise InputError(f"video frame rate and speed must be positive, got fps {fps}, speed {speed}")
        self.client, self.path, self.fps, self.speed = client, Path(path), int(fps), float(speed)
        self.camera = dict(camera or VIDEO_CAMERA)
        self.frames = 0
        self.render_seconds = 0.0
        self._sim_time = 0.0
        self._next_frame = 0.0
        self._writer = None
        self._tmp = None

    def __enter__(self) -> "VideoRecorder":
        try:
            import imageio_ffmpeg
        except ImportError as exc:  # declared in pyproject; missing only in a broken install
            raise InputError(f"--video needs imageio-ffmpeg ({exc})") from None
        if self.path.suffix.lower() != ".mp4":
            raise InputError("the video file must end in .mp4", path=str(self.path))
        self.path.parent.mkdir(parents=True, exist_ok=True)
        # Written beside the target under a temporary name, renamed when complete (an atomic write).
        self._tmp = self.path.with_name(f".{self.path.name}.{os.getpid()}.tmp.mp4")
        self._writer = imageio_ffmpeg.write_frames(
            str(self._tmp), (self.camera["width"], self.camera["height"]), fps=self.fps, codec="libx264",
            pix_fmt_out="yuv420p", quality=6, macro_block_size=16, ffmpeg_log_level="error",
            output_params=["-preset", "veryfast"])
        self._writer.send(None)
        return self

    def _frame(self) -> np.ndarray:
        from sim.camera import render
        from sim.scene import CameraSpec

        t0 = time.perf_counter()
        rgb = render(self.client, CameraSpec(**self.camera), "video").view.rgb
        self.render_seconds += time.perf_counter() - t0
        return np.ascontiguousarray(rgb[..., :3], dtype=np.uint8)

    def tick(self, seconds: float) -> None:
        """The robot's clock: `seconds` of simulated time passed; write the frames now due (a stretch
        longer than a frame repeats the rendered frame, so the video keeps simulated time)."""
        self._sim_time += seconds
        if self._sim_time < self._next_frame:
            return
        frame = self._frame()
        while self._sim_time >= self._next_frame:
            self._writer.send(frame)
            self.frames += 1
            self._next_frame += self.speed / self.fps

    def hold(self, seconds: float) -> None:
        """A still of the current scene for `seconds` of video (the start and the end), rendered once."""
        frame = self._frame()
        for _ in range(max(1, round(seconds * self.fps))):
            self._writer.send(frame)
            self.frames += 1

    @property
    def simulated_seconds(self) -> float:
        return self._sim_time

    def __exit__(self, exc_type, exc, tb) -> None:
        if self._writer is None:
            return
        try:
            self._writer.close()
        finally:
            self._writer = None
        if exc_type is None and self.frames:
            os.replace(self._tmp, self.path)
        elif self._tmp.exists():
            self._tmp.unlink()


class GuiPacer:
    """A robot clock for pybullet's GUI: sleeps so that simulated motion plays at `speed` x real time."""

    def __init__(self, speed: float = 1.0):
        self.speed = speed
        self._owed = 0.0
        self._t0 = time.perf_counter()

    def __call__(self, seconds: float) -> None:
        self._owed += seconds / self.speed
        ahead = self._owed - (time.perf_counter() - self._t0)
        if ahead > 0.01:
            time.sleep(ahead)


def require_display() -> None:
    """Raise InputError unless an X display is there for pybullet's GUI (DISPLAY set)."""
    if not os.environ.get("DISPLAY"):
        raise InputError("--gui needs a display, and DISPLAY is not set (no X server here); "
                         "use --video run.mp4 to watch the episode headless")
