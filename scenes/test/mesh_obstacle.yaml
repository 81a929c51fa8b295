# Test scene with mesh obstacles: an STL rock in millimetres (scale 0.001) and an OBJ L-shaped corner in
# metres (two parts), plus a box wall and a cylinder post. Used by the loader, collision and CLI tests.
name: mesh_obstacle
bounds: [-1.5, -1.5, 1.5, 1.5]
robot: ../../robots/disc_agent.urdf
agent_start: [-1.0, -1.0]
object:
  shape: {box: [0.4, 0.1, 0.1]}
  start: [0.0, -0.9]
goal: {center: [1.0, 1.0], size: [0.3, 0.3]}
obstacles:
  - {shape: {mesh: {file: ../meshes/rock.stl, scale: 0.001}}, pose: [0.6, 0.2, 0.5]}
  - {shape: {mesh: {file: ../meshes/ell.obj}}, pose: [-0.7, 0.7]}
  - {shape: {box: [1.0, 0.1, 0.3]}, pose: [0.2, -0.4, 0.3]}
  - {shape: {cylinder: [0.08, 0.3]}, pose: [-0.5, -0.2]}
