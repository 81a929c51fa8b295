import regrasp

scene = regrasp.Scene.load(regrasp.data_dir() / "scenes" / "tunnel.yaml")
print(scene.name, "bounds", scene.bounds, "-", len(scene.obstacles), "obstacles")

# The regrasp map: area id per cell (ny, nx), signature per cell, phi per cell and grasp (ny, nx, K).
m = regrasp.build_map(scene, grasps=24, voxel=0.05)
print(len(m.areas), "areas;", "area", m.area.shape, "phi", m.phi.shape, "- min_regrasps", m.min_regrasps)

# Plan with RMP (the GIL is released meanwhile; Ctrl-C stops it), then replay in Bullet physics.
result = regrasp.plan(scene, method="rmp", seed=1, time_limit=60.0)
print(result.status, "-", len(result.plan.phases), "phases,", result.stats.regrasps, "regrasp(s)")
for phase in result.plan.phases:  # path: (n, 3) NumPy array [t, x, y]
    print(f"  {phase.kind:8} {len(phase.path):3} waypoints until t = {phase.path[-1, 0]:.2f} s")
verdict = regrasp.replay(scene, result.plan)
print(verdict)

result.plan.validated = verdict.validated
result.plan.save("tunnel_plan.json")  # PLAN.json: regrasp replay tunnel_plan.json
with open("tunnel_plan.png", "wb") as f:
    f.write(result.plan.picture(scene))
raise SystemExit(0 if verdict.validated else 1)
