# Test scene with a mesh object: the OBJ L-shaped corner (two convex parts, metres) as the movable
# object in an open arena with one wall. Used by the grasp-timing and `map` CLI tests (issue 16: grasp
# generation for a mesh object took 156 s).
name: mesh_object
bounds: [-1.5, -1.5, 1.5, 1.5]
robot: ../../robots/disc_agent.urdf
agent_start: [-1.0, -1.0]
object:
  shape: {mesh: {file: ../meshes/ell.obj}}
  start: [0.0, 0.0]
goal: {center: [0.9, 0.9], size: [0.4, 0.4]}
obstacles:
  - {shape: {box: [1.0, 0.1, 0.3]}, pose: [-0.6, 0.6]}
