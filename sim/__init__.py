"""The pybullet world: scene files, furniture and marked objects, room cameras (the code that imports pybullet).

Overview (each module holds one idea; `catalog`, `scene` and `layout` import no pybullet):

- `sim.catalog`  — object classes: box size, colour and ArUco id per name (`load_catalog()`, shipped in
  `sim/assets/catalog.yaml`); `Catalog.with_objects(names)` gives unknown names a free id and default size.
- `sim.scene`    — `SceneSpec` (the planning SCENE.yaml plus `seed`, `world`, `placements`, `views`),
  `load_scene(path)`, `scene_from_arrangement({container: [objects]}, seed)`, `CameraSpec`.
- `sim.layout`   — geometry of the room as numbers: `locations(world)` -> `Location` (surface AABB,
  container volume, `approach` base pose on free floor, `front_yaw`), `default_views(world)`, and
  `object_spots(scene, catalog)` (seeded jitter of position and yaw).
- `sim.markers`  — marker textures drawn with cv2.aruco (shipped PNGs for catalog ids, cached otherwise).
- `sim.world`    — `build_world(client, scene) -> World`: body ids per object (`World.bodies`) and per
  furniture piece, `World.container_of(name)` / `World.arrangement()` (ground truth from physics),
  `World.saved_state()` context manager, `physics_client()` context manager (p.DIRECT by default).
- `sim.camera`   — `render(client, CameraSpec)` -> RGB + metric depth as a `tidyplan.perception.View`,
  with intrinsics/extrinsics derived exactly from pybullet's view and projection matrices.
- `sim.observe`  — the bridge to `tidyplan.perception`: `render_views(world)`, `containers(world)`,
  `perceive_world(world) -> (Perception, renders)`, and `visible_markers(world, render)` (ground truth of
  which printed markers a view shows whole, for tests and the benchmark).
- `sim.robot`, `sim.primitives`, `sim.executor` — the mobile manipulator and its actions (episode's part).

Typical use::

    from sim.scene import load_scene
    from sim.world import build_world, physics_client
    with physics_client() as client:
        world = build_world(client, load_scene("scene.yaml"))
        world.bodies["olive oil"], world.locations["shelf_2"].approach, world.container_of("olive oil")
"""
