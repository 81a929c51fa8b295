# serpentine_block: a 2-corner serpentine (`regrasp scenes --family serpentine --corners 2`, dev seed 3)
# whose L-shaped object fills the corridor: the agent cannot pass it, so which grasps it can walk to
# decides every regrasp (PlannerOptions::agent_reach).
# serpentine seed 3: agent_radius=0.150 corridor=1.46 cell=0.438 shape=ell object=0.298x0.298 corners=2 run=6
# Layout ('#' wall cell, '.' free):
#   ############
#   #..#########
#   #..........#
#   #########..#
#   ##########.#
#   #########..#
#   #..........#
#   #..#########
#   ############
name: serpentine_block
bounds: [-2.628, -1.971, 2.628, 1.971]
robot: ../../robots/disc_agent.urdf
agent_start: [-1.971, -0.876]
object:
  shape: {mesh: {file: ../meshes/ell.obj, scale: 0.496667}}
  start: [-1.533, -0.876]
goal: {center: [-1.971, 0.876], size: [0.263, 0.263]}
obstacles:
  - {shape: {box: [5.256, 0.438, 0.4]}, pose: [0.000, -1.752]}
  - {shape: {box: [0.438, 0.876, 0.4]}, pose: [-2.409, -1.095]}
  - {shape: {box: [3.942, 0.438, 0.4]}, pose: [0.657, -1.314]}
  - {shape: {box: [0.438, 2.190, 0.4]}, pose: [2.409, 0.000]}
  - {shape: {box: [3.942, 0.438, 0.4]}, pose: [-0.657, -0.438]}
  - {shape: {box: [4.380, 0.438, 0.4]}, pose: [-0.438, 0.000]}
  - {shape: {box: [3.942, 0.438, 0.4]}, pose: [-0.657, 0.438]}
  - {shape: {box: [0.438, 0.876, 0.4]}, pose: [-2.409, 1.095]}
  - {shape: {box: [3.942, 0.438, 0.4]}, pose: [0.657, 1.314]}
  - {shape: {box: [5.256, 0.438, 0.4]}, pose: [0.000, 1.752]}
