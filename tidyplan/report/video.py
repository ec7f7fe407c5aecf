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
VIDEO_CAMERA = dict(eye=(1.4, -2.9, 2.2), target=(-0.2, 1.2, 0.7), fov=60.0, width=384, height=288)
DEFAULT_FPS = 10
DEFAULT_SPEED = 8.0


def _world_state(client: int) -> list:
    """Every body's base pose and joint positions in `client`: what a mirror needs to draw the scene."""
    import pybullet as p

    state = []
    for i in range(p.getNumBodies(physicsClientId=client)):
        body = p.getBodyUniqueId(i, physicsClientId=client)
        pos, orn = p.getBasePositionAndOrientation(body, physicsClientId=client)
        n = p.getNumJoints(body, physicsClientId=client)
        joints = tuple(js[0] for js in p.getJointStates(body, range(n), physicsClientId=client)) if n else ()
        state.append((body, pos, orn, joints))
    return state


def _lighter_arms(client: int) -> dict[int, int]:
    """In the renderer's copy of the world only: redraw each Franka Panda with its collision meshes (0.4 MB
    against 9 MB of visual meshes, about 20 ms less per frame); {original body: stand-in body}."""
    import tempfile

    import pybullet as p
    import pybullet_data

    swapped = {}
    meshes = Path(pybullet_data.getDataPath()) / "franka_panda" / "meshes"
    bodies = [p.getBodyUniqueId(i, physicsClientId=client) for i in range(p.getNumBodies(physicsClientId=client))]
    for body in bodies:
        if p.getBodyInfo(body, physicsClientId=client)[1] != b"panda" or not (meshes / "collision").is_dir():
            continue
        urdf = (meshes.parent / "panda.urdf").read_text(encoding="utf-8")
        urdf = urdf.replace("package://meshes/visual/", f"{meshes}/collision/").replace("package://meshes/", f"{meshes}/")
        with tempfile.NamedTemporaryFile("w", suffix=".urdf", delete=False) as fh:
            fh.write(urdf)
        try:
            stand_in = p.loadURDF(fh.name, useFixedBase=True, physicsClientId=client)
        finally:
            os.unlink(fh.name)
        p.removeBody(body, physicsClientId=client)
        swapped[body] = stand_in
    return swapped


def _render_loop(client: int, camera: dict, path: str, fps: int, queue, done) -> None:
    """The renderer process (forked, so it holds a copy of the world): set each state it is sent,
    render it, write it `repeat` times; at None, close the file and report (frames, render seconds)."""
    import imageio_ffmpeg
    import pybullet as p

    from tidyplan.sim.camera import render
    from tidyplan.sim.scene import CameraSpec

    spec = CameraSpec(**camera)
    lighter = _lighter_arms(client)
    writer = imageio_ffmpeg.write_frames(
        path, (spec.width, spec.height), fps=fps, codec="libx264", pix_fmt_out="yuv420p", quality=6,
        macro_block_size=16, ffmpeg_log_level="error", output_params=["-preset", "veryfast"])
    writer.send(None)
    frames, seconds = 0, 0.0
    try:
        while (msg := queue.get()) is not None:
            state, repeat = msg
            for body, pos, orn, joints in state:
                body = lighter.get(body, body)
                p.resetBasePositionAndOrientation(body, pos, orn, physicsClientId=client)
                for j, q in enumerate(joints):
                    p.resetJointState(body, j, q, physicsClientId=client)
            t0 = time.perf_counter()
            rgb = np.ascontiguousarray(render(client, spec, "video").view.rgb[..., :3], dtype=np.uint8)
            seconds += time.perf_counter() - t0
            for _ in range(repeat):
                writer.send(rgb)
                frames += 1
    finally:
        writer.close()
        done.send((frames, seconds))


class VideoRecorder:
    """Records `client` (a DIRECT pybullet client) through `camera` into the MP4 `path`, played at `fps`
    frames a second and `speed` x simulated time: one frame per `speed`/`fps` s of simulated time that
    the robot's clock reports (`tick`), plus `hold(seconds)` stills. The frames are rendered and encoded
    (H.264, yuv420p, imageio-ffmpeg's bundled ffmpeg) by a forked process that mirrors the world from
    the poses it is sent, so the episode does not wait for TinyRenderer. Use as a context manager;
    `frames` counts the frames written, `render_seconds` the renderer's time."""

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
        self._tmp = None
        self._queue = self._process = self._done = None

    def __enter__(self) -> "VideoRecorder":
        import multiprocessing

        try:
            import imageio_ffmpeg  # noqa: F401
        except ImportError as exc:  # declared in pyproject; missing only in a broken install
            raise InputError(f"--video needs imageio-ffmpeg ({exc})") from None
        if self.path.suffix.lower() != ".mp4":
            raise InputError("the video file must end in .mp4", path=str(self.path))
        self.path.parent.mkdir(parents=True, exist_ok=True)
        # Written beside the target under a temporary name, renamed when complete (an atomic write).
        self._tmp = self.path.with_name(f".{self.path.name}.{os.getpid()}.tmp.mp4")
        ctx = multiprocessing.get_context("fork")
        self._queue = ctx.Queue()
        self._done, child_end = ctx.Pipe(duplex=False)
        self._process = ctx.Process(target=_render_loop, daemon=True,
                                    args=(self.client, self.camera, str(self._tmp), self.fps, self._queue, child_end))
        self._process.start()
        child_end.close()
        return self

    def _send(self, repeat: int) -> None:
        self._queue.put((_world_state(self.client), repeat))
        self.frames += repeat

    def tick(self, seconds: float) -> None:
        """The robot's clock: `seconds` of simulated time passed; send the frames now due (a stretch
        longer than a frame repeats the frame, so the video keeps simulated time)."""
        self._sim_time += seconds
        if self._sim_time < self._next_frame:
            return
        repeat = 0
        while self._sim_time >= self._next_frame:
            repeat += 1
            self._next_frame += self.speed / self.fps
        self._send(repeat)

    def hold(self, seconds: float) -> None:
        """A still of the current scene for `seconds` of video (the start and the end)."""
        self._send(max(1, round(seconds * self.fps)))

    @property
    def simulated_seconds(self) -> float:
        return self._sim_time

    def __exit__(self, exc_type, exc, tb) -> None:
        if self._process is None:
            return
        self._queue.put(None)
        written = None
        if self._done.poll(600):  # the renderer finishes the frames still queued, then reports
            written, self.render_seconds = self._done.recv()
        self._process.join(10)
        if self._process.is_alive():
            self._process.kill()
        self._process = None
        ok = exc_type is None and written == self.frames and self.frames > 0
        if ok:
            os.replace(self._tmp, self.path)
        elif self._tmp.exists():
            self._tmp.unlink()
        if exc_type is None and not ok:
            raise OSError(f"the video renderer wrote {written} of {self.frames} frames; {self.path} not written")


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
