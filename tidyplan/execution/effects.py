"""What a placement means to a person: inside the target, upright, at rest; judged from physics or perception.

The tolerances are stated once here. Upright: the object's own up axis within `UPRIGHT_DEG` of vertical
(every object is meant to stand on its base; books lie on their back, which is their base here), or
"lying as it was meant to": resting on another face (one of its axes within `UPRIGHT_DEG` of vertical)
that gives the same height and the same footprint as standing on its base, each within `SHAPE_TOL`
(a square-section brick rolled a quarter about its long axis; never upside down on its own top). At rest:
slower than `REST_SPEED` and `REST_SPIN` after settling (physics only: one image shows no motion).
Perception judges upright from the markers it sees: the tilt of the up axis the marker implies, and the
seen centre's height above the location's surface against half the object's height (an object lying on
its side shows a marker too low even when the marker itself looks level; higher is fine: a toy may
stand on another in a box).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

UPRIGHT_DEG = 15.0      # a person's "standing up": leaning less than this
REST_SPEED = 0.01       # m/s
REST_SPIN = 0.1         # rad/s
HEIGHT_TOL = 0.02       # m: seen centre height vs half the object's height
SHAPE_TOL = 0.005       # m: a resting pose's height and footprint sides vs the intended (standing) ones


@dataclass(frozen=True)
class Verdict:
    """One placement judged by one `judge` ("physics" or "perception"): `inside` the target, `upright`,
    `at_rest` (None where the judge cannot tell), and `ok` when all that is known holds."""

    name: str
    target: str
    judge: str
    inside: bool
    upright: bool
    at_rest: bool | None
    tilt_deg: float | None = None
    where: str | None = None

    @property
    def ok(self) -> bool:
        return self.inside and self.upright and self.at_rest is not False

    def reason(self) -> str:
        """Why it is not ok, in words ('' when it is)."""
        if self.ok:
            return ""
        why = []
        if not self.inside:
            why.append(f"it is on {self.where or 'no location'}, not in {self.target}")
        if not self.upright:
            tilt = f" (tilted {self.tilt_deg:.0f} deg)" if self.tilt_deg is not None else ""
            why.append(f"it is not upright{tilt}")
        if self.at_rest is False:
            why.append("it is still moving")
        return f"{self.name}: " + " and ".join(why) + f" ({self.judge})"

    def as_dict(self) -> dict:
        return {"judge": self.judge, "ok": self.ok, "inside": self.inside, "upright": self.upright,
                "at_rest": self.at_rest, "tilt_deg": None if self.tilt_deg is None else round(self.tilt_deg, 1),
                "where": self.where}


def as_meant(rotation, size) -> bool:
    """Whether an object of box `size` (x, y, z) with 3x3 `rotation` rests the way it was meant to: on
    its base (own z axis up within UPRIGHT_DEG), or on a face giving the same height and footprint as
    that (within SHAPE_TOL), its own z axis then lying level. Upside down on its top is not as meant."""
    r = np.asarray(rotation, dtype=float).reshape(3, 3)
    w, d, h = (float(v) for v in size)
    vertical = int(np.argmax(np.abs(r[2])))   # the own axis nearest to the world's vertical
    if np.degrees(np.arccos(min(1.0, abs(float(r[2, vertical]))))) > UPRIGHT_DEG:
        return False                          # leaning: on no face at all
    if vertical == 2:
        return bool(r[2, 2] > 0)              # on its base, not on its top
    extents = (w, d, h)
    foot = sorted(extents[i] for i in range(3) if i != vertical)
    return bool(abs(extents[vertical] - h) <= SHAPE_TOL
                and all(abs(a - b) <= SHAPE_TOL for a, b in zip(foot, sorted((w, d)))))


def judge_physics(rest, target: str) -> Verdict:
    """The physics state's verdict on a placement; `rest` is a `sim.world.RestState`. Upright when its
    own up axis is within UPRIGHT_DEG of vertical, or (given its rotation and size) it lies as meant."""
    upright = rest.tilt_deg <= UPRIGHT_DEG
    if not upright and getattr(rest, "rotation", ()) and getattr(rest, "size", None):
        upright = as_meant(rest.rotation, rest.size)
    return Verdict(rest.name, target, "physics", rest.location == target, upright,
                   rest.speed <= REST_SPEED and rest.spin <= REST_SPIN, rest.tilt_deg, rest.location)


def judge_seen(seen, target: str, surface_z: float | None, height: float) -> Verdict:
    """Perception's verdict on a placement from `seen` (a perception ObservedObject), the target's
    surface height and the object's catalog height; never says anything about motion."""
    tilt = getattr(seen, "tilt_deg", None)
    level = tilt is None or tilt <= UPRIGHT_DEG
    at_height = True
    if surface_z is not None and seen.location == target:
        # Too low for standing is lying over; higher is fine (it stands on something in the box).
        at_height = float(np.asarray(seen.position)[2]) - surface_z - height / 2 >= -HEIGHT_TOL
    return Verdict(seen.name, target, "perception", seen.location == target, bool(level and at_height), None,
                   tilt, seen.location)
