"""A user's own room (ROOM.yaml): furniture of any shape and place, objects by name, size, colour or like."""

import pytest

from tidyplan.sim import layout
from tidyplan.sim.catalog import load_catalog
from tidyplan.sim.errors import SceneError
from tidyplan.errors import InputError
from tidyplan.execution.files import load_scene
from tidyplan.sim.world import build_world, physics_client

ROOM = """\
seed: 3
furniture:
  - {shelf: rack, shelves: [Rack Low, Rack High], at: [2.4, 0.5], facing: -x, width: 0.9, pitch: 0.3}
  - {table: desk, at: [0.0, -1.6], size: [0.9, 0.6], height: 0.7}
objects:
  WD-40: {on: desk, size: [0.065, 0.065, 0.2], colour: [0.1, 0.3, 0.8]}
  Gizmo 3000: Rack Low
  Earl Grey: {on: Rack High, like: tea}
"""


def test_a_room_file_builds_its_own_furniture_and_keeps_names_as_written(tmp_path):
    path = tmp_path / "room.yaml"
    path.write_text(ROOM)
    scene = load_scene(path)
    assert scene.objects == {"WD-40": "desk", "Gizmo 3000": "Rack Low", "Earl Grey": "Rack High"}
    assert scene.locations == ("Rack Low", "Rack High", "desk")
    assert [scene.kind_of(n) for n in scene.locations] == ["shelf", "shelf", "table"]
    locs = layout.locations(scene.world)
    low, high = locs["Rack Low"], locs["Rack High"]
    assert high.surface_z - low.surface_z == pytest.approx(0.3)
    # the rack stands against the +x wall, open to -x: the robot approaches from -x, facing +x
    assert low.approach.x < low.volume_lo[0] and low.approach.yaw == pytest.approx(0.0)
    assert low.volume_hi[1] - low.volume_lo[1] == pytest.approx(0.9)
    with physics_client() as client:
        world = build_world(client, scene)
        assert world.arrangement() == {"Rack High": ["Earl Grey"], "Rack Low": ["Gizmo 3000"], "desk": ["WD-40"]}
        shipped = load_catalog()
        # an unknown name: the default size and a marker id no catalog class uses
        gizmo = world.catalog["Gizmo 3000"]
        assert gizmo.size == shipped.default_size and shipped.by_marker(gizmo.marker_id) is None
        assert world.catalog["WD-40"].size == (0.065, 0.065, 0.2)
        grey = world.catalog["Earl Grey"]
        assert grey.size == shipped["tea"].size and grey.marker_id != shipped["tea"].marker_id
        assert "rack_1_2" in world.views and "desk" in world.views


@pytest.mark.parametrize("text, message", [
    ("furniture:\n  - {shelf: a, shelves: 2, at: [0, 2.4]}\n  - {shelf: b, shelves: 2, at: [0.3, 2.4]}\n"
     "objects: {x: a_1}\n", r"room.yaml:2: shelf 'a' overlaps shelf 'b'"),
    ("furniture:\n  - {table: t, at: [0, 2.8]}\nobjects: {x: t}\n", r"room.yaml:2: table 't': its footprint .* leaves the room"),
    ("furniture:\n  - {table: t, at: [0, 0], facing: north}\nobjects: {x: t}\n", r"room.yaml:2: .*facing 'north'"),
    ("furniture:\n  - {shelf: s, shelves: 9, at: [0, 2.4]}\nobjects: {x: s_1}\n", r"room.yaml:2: top shelf 2.16 m"),
    ("furniture:\n  - {table: t, at: [0, 0], legs: 4}\nobjects: {x: t}\n", r"room.yaml:2: table 't': unknown key 'legs'"),
    ("furniture:\n  - {table: t, at: [0, 0]}\nobjects:\n  x: t\n  y: cupboard\n",
     r"room.yaml:5: object 'y' is on 'cupboard', which this room lacks \(it has t\)"),
    ("furniture:\n  - {table: t, at: [0, 0]}\nobjects:\n  x: {on: t, like: unicorn}\n", r"like 'unicorn' is not in the catalog"),
    ("furniture:\n  - {table: t, at: [0, 0]}\nobjects:\n  x: {on: t, colour: [2, 0, 0]}\n", r"room.yaml:4: .*colour components"),
])
def test_a_bad_room_file_names_its_line_and_value(tmp_path, text, message):
    path = tmp_path / "room.yaml"
    path.write_text(text)
    with pytest.raises((SceneError, InputError), match=message):
        scene = load_scene(path)
        with physics_client() as client:
            build_world(client, scene, settle=False)


def test_the_shipped_example_room_reads():
    scene = load_scene(layout.__file__.replace("layout.py", "scenes/my_room.yaml"))
    assert "WD-40" in scene.objects and "Duct Tape" in scene.objects
    assert {scene.kind_of(l) for l in scene.locations} == {"shelf", "table"}
