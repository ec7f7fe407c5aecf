"""The pybullet world: scenes, robot, camera, primitives. The only code that imports pybullet."""
