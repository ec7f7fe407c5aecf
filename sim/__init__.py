"""The pybullet world and the robot's body: scene files, furniture and marked objects, room cameras, the
mobile manipulator and its skills (the code that imports pybullet). Imports nothing of tidyplan: the brain
that perceives, plans, executes and checks is `tidyplan.execution` (tests/test_structure.py holds this).

Overview (each module holds one idea; `catalog`, `scene` and `layout` import no pybullet):

- `tidyplan.sim.errors`   — `SceneError` (a ValueError naming file and line) for files/values a world cannot be
  built from; the brain's CLI turns it into tidyplan's InputError (exit 3).
- `tidyplan.sim.catalog`  — object classes: box size, colour and ArUco id per name (`load_catalog()`, shipped in
  `sim/assets/catalog.yaml`); `Catalog.with_objects(names, looks)` gives unknown names a free id and default
  size (or the scene's size/colour/`like` for them).
- `tidyplan.sim.room`     — ROOM.yaml, a user's own room: furniture pieces (shelf units with any shelves,
  tables, boxes; sizes, places, facing) and objects with sizes/colours/`like`; `scene_from_dict` reads both forms.
- `tidyplan.sim.scene`    — `SceneSpec` (the planning SCENE.yaml plus `seed`, `world`, `placements`, `views`),
  `scene_from_dict(data)` (files are read by `tidyplan.execution.files`), `scene_from_arrangement({container: [objects]}, seed)`, `CameraSpec`.
- `tidyplan.sim.layout`   — geometry of the room as numbers: `locations(world)` -> `Location` (surface AABB,
  container volume, `approach` base pose on free floor, `front_yaw`), `default_views(world)`, and
  `object_spots(scene, catalog)` (seeded jitter of position and yaw).
- `tidyplan.sim.markers`  — marker textures drawn with cv2.aruco (shipped PNGs for catalog ids, cached otherwise).
- `tidyplan.sim.world`    — `build_world(client, scene) -> World`: body ids per object (`World.bodies`) and per
  furniture piece, `World.container_of(name)` / `World.arrangement()` (ground truth from physics),
  `World.saved_state()` context manager, `physics_client()` context manager (p.DIRECT by default).
- `tidyplan.sim.camera`   — `render(client, CameraSpec)` -> RGB + metric depth + `Pinhole` (plain arrays), with
  intrinsics/extrinsics derived exactly from pybullet's view and projection matrices.
- `tidyplan.sim.observe`  — `render_views(world)` and `visible_markers(world, render)` (ground truth of which printed
  markers a view shows whole, for tests and the benchmark); perception of them is
  `tidyplan.execution.observe.perceive_world`.
- `tidyplan.sim.robot`, `sim.primitives` — the mobile manipulator and its skills (navigate, grasp, place); the loop
  that sequences and checks them is `tidyplan.execution.executor`. `tidyplan.sim.motion`: OMPL arm motion.
- `tidyplan.sim.budget`  — `Budget` (a CPU-time allowance the robot's stepping, IK and planning check) and
  `BudgetExceeded`: the brain runs each step under one, so no skill runs unbounded.

Typical use::

    from tidyplan.sim.scene import scene_from_arrangement
    from tidyplan.sim.world import build_world, physics_client
    with physics_client() as client:
        world = build_world(client, scene_from_arrangement({"shelf_2": ["olive oil"]}))
        world.bodies["olive oil"], world.locations["shelf_2"].approach, world.container_of("olive oil")
"""
