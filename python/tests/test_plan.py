"""plan, replay, Plan.save / Plan.load on the named scenes; the command line replays Python's plans."""
import csv
import json

import numpy as np
import pytest

import regrasp
from conftest import NAMED, ROOT, SAFETY_NET_S, run_cli, scene_path


@pytest.fixture(scope="module")
def results(scenes):
    """RMP, seed 1, on every named scene (about 0.1-1 s each)."""
    return {name: regrasp.plan(scenes[name], method="rmp", seed=1, time_limit=SAFETY_NET_S) for name in NAMED}


@pytest.mark.parametrize("name", NAMED)
def test_plan_and_replay_the_named_scenes(scenes, results, name):
    r = results[name]
    assert r.solved and r.status == "solved", r.message
    plan = r.plan
    assert plan.solved and plan.validated is None and plan.method == "rmp" and plan.seed == 1
    assert plan.scene == str(scene_path(name)) and plan.scene_name == name
    assert r.stats.regrasps == plan.regrasps >= 0 and r.stats.nlp_solves == plan.nlp_solves > 0
    assert r.stats.total_s > 0 and isinstance(r.stats.failures, dict)
    verdict = regrasp.replay(scenes[name], plan)
    assert verdict.validated, str(verdict)
    assert verdict.goal_reached and verdict.max_penetration_m <= 0.005 and verdict.failures == []
    assert str(verdict).startswith("validated: true")
    assert verdict.to_dict()["validated"] is True


def test_strict_replay_drags_the_held_object(scenes, results):
    """replay(strict=True): the held object keeps its floor friction; Cage's light object still validates, and
    'rmp+strict' plans with strict replays in the search (so named in the plan)."""
    verdict = regrasp.replay(scenes["cage"], results["cage"].plan, strict=True)
    assert verdict.validated, str(verdict)
    r = regrasp.plan(scenes["cage_small"], method="rmp+strict", seed=1, time_limit=SAFETY_NET_S)
    assert r.solved and r.plan.method == "rmp+strict", r.message
    assert regrasp.replay(scenes["cage_small"], r.plan, strict=True).validated


def test_phases_are_numpy_views(results):
    plan = results["tunnel"].plan
    assert [p.kind for p in plan.phases].count("transfer") == plan.regrasps + 1
    last_t = -1.0
    for p in plan.phases:
        path = p.path
        assert path.dtype == np.float64 and path.ndim == 2 and path.shape[1] == 3 and len(path) >= 1
        assert not path.flags.owndata and not path.flags.writeable
        assert np.all(np.diff(path[:, 0]) > 0) and path[0, 0] >= last_t
        last_t = path[-1, 0]
        if p.kind == "transfer":
            gx, gy = p.grasp
            assert np.allclose(p.object_path[:, 1:], path[:, 1:] - (gx, gy))
        else:
            assert p.grasp is None
    assert plan.duration == pytest.approx(last_t)
    # A 2-DoF agent never turns: its yaw is 0 everywhere and the object poses are the object paths.
    assert not plan.with_yaw and all(np.all(p.yaw == 0.0) for p in plan.phases)
    scene = regrasp.Scene.load(scene_path("tunnel"))
    for p, poses in zip(plan.phases, plan.object_poses(scene)):
        assert (poses is None) == (p.kind == "transit")
        if poses is not None:
            assert poses.shape == (len(p.path), 4) and np.allclose(poses[:, :3], p.object_path)
            assert np.all(poses[:, 3] == scene.object["yaw"])
    assert plan.picture(regrasp.Scene.load(scene_path("tunnel")), width=300).startswith(b"\x89PNG")


def test_stats_of_rmp(results):
    stats = results["cage"].stats
    assert stats.min_regrasps == 2 and stats.map_s > 0 and stats.regrasps >= 2


def test_saved_plan_replays_with_the_command_line(results, tmp_path):
    plan = results["tunnel"].plan
    path = tmp_path / "plan.json"
    plan.save(path)
    data = json.loads(path.read_text())
    assert data["method"] == "rmp" and data["scene"] == str(scene_path("tunnel")) and len(data["phases"]) > 0
    cli = run_cli("replay", path, "--json", tmp_path / "verdict.json")
    assert cli.returncode == 0, cli.stdout + cli.stderr
    assert "validated: true" in cli.stdout
    loaded = regrasp.Plan.load(path)
    assert loaded.to_dict() == plan.to_dict()
    assert [p.path.tolist() for p in loaded.phases] == [p.path.tolist() for p in plan.phases]


def test_a_plan_of_the_command_line_loads_and_replays(scenes, tmp_path):
    path = tmp_path / "cli.json"
    cli = run_cli("plan", scene_path("cage_small"), "--seed", "2", "-o", path)
    assert cli.returncode == 0, cli.stdout + cli.stderr
    plan = regrasp.Plan.load(path)
    assert plan.validated is True and plan.seed == 2
    assert regrasp.replay(scenes["cage_small"], plan).validated


def test_replay_in_another_scene_is_the_command_lines_input_error(scenes, results, tmp_path):
    path = tmp_path / "tunnel.json"
    results["tunnel"].plan.save(path)
    with pytest.raises(regrasp.InputError) as e:
        regrasp.replay(scenes["cage"], regrasp.Plan.load(path))
    cli = run_cli("replay", path, "--scene", scene_path("cage"))
    assert cli.returncode == 2 and cli.stderr.strip() == f"error: {e.value}"


def test_malformed_plan_file_is_the_command_lines_input_error(tmp_path):
    path = tmp_path / "bad.json"
    path.write_text('{"scene": "x.yaml", "method": "rmp", "phases": [{"kind": "fly"}]}')
    with pytest.raises(regrasp.InputError) as e:
        regrasp.Plan.load(path)
    cli = run_cli("replay", path)
    assert cli.returncode == 2 and cli.stderr.strip() == f"error: {e.value}"


def test_unsolved_is_a_result_and_bad_input_an_error(scenes):
    r = regrasp.plan(scenes["cage"], method="rmpfix", seed=1, max_nlp_solves=1)
    assert not r.solved and r.status == "timeout" and r.plan.phases == []
    with pytest.raises(regrasp.InputError, match="nope"):
        regrasp.plan(scenes["cage"], method="nope")
    with pytest.raises(regrasp.InputError, match="unknown option 'nope'"):
        regrasp.plan(scenes["cage"], method="rmp+nope")
    with pytest.raises(regrasp.InputError, match="time_limit"):
        regrasp.plan(scenes["cage"], time_limit=0)
    assert regrasp.methods() == ["rmp", "rmpfix", "rmpfree", "rnd", "rndh"]


def test_plan_moves_a_blocker_out_of_the_way():
    """A scene with a movable in the target's corridor: plan() parks it first, as `regrasp plan`."""
    scene = regrasp.Scene.load(scene_path("test/blocked_corridor"))
    result = regrasp.plan(scene, time_limit=SAFETY_NET_S)
    assert result.status == "solved"
    carried = [ph.object for ph in result.plan.phases if ph.kind == "transfer"]
    assert carried[0] == "block" and carried[-1] == "target"
    assert result.plan.fixed_movables == []
    assert regrasp.replay(scene, result.plan).validated
    with pytest.raises(regrasp.InputError, match="'block'"):
        result.plan.object_poses(regrasp.Scene.load(scene_path("cage")))


def test_a_yaw_agent_plan_gives_the_yaw_and_the_turned_object_poses():
    """bar_corner_side: the yaw disc turns the 1 m bar round the corner. Phase.yaw is the joint's path;
    Plan.object_poses follows the turned bar to where the physics replay finds it at the end."""
    scene = regrasp.Scene.load(scene_path("test/bar_corner_side"))
    result = regrasp.plan(scene, seed=1, time_limit=SAFETY_NET_S)
    assert result.solved, result.message
    plan = result.plan
    assert plan.with_yaw
    transfers = [p for p in plan.phases if p.kind == "transfer"]
    assert max(abs(p.yaw[-1] - p.yaw[0]) for p in transfers) > 0.5  # it turns what it carries
    assert not plan.phases[0].yaw.flags.writeable and plan.phases[0].yaw.shape == (len(plan.phases[0].path),)
    poses = [q for q in plan.object_poses(scene) if q is not None]
    assert all(np.array_equal(q[:, 0], p.path[:, 0]) for q, p in zip(poses, transfers))
    verdict = regrasp.replay(scene, plan)
    assert verdict.validated, str(verdict)
    x, y, yaw = verdict.final_object_pose
    assert poses[-1][-1, 1:3] == pytest.approx((x, y), abs=5e-3) and poses[-1][-1, 3] == pytest.approx(yaw, abs=1e-2)


def test_an_object_that_starts_in_the_goal_is_solved_by_an_empty_plan(tmp_path):
    """Nothing to do is a success: plan() and bench say solved with 0 regrasps, the replay validates."""
    text = (ROOT / "scenes/test/basic.yaml").read_text()
    text = text.replace("goal: {center: [0.5, 0.6], size: [0.2, 0.2]}", "goal: {center: [0.0, -0.5], size: [0.3, 0.3]}")
    text = text.replace("../../robots/", str(ROOT / "robots") + "/")
    folder = tmp_path / "scenes"
    folder.mkdir()
    path = folder / "in_goal.yaml"
    path.write_text(text)
    scene = regrasp.Scene.load(str(path))
    result = regrasp.plan(scene, time_limit=SAFETY_NET_S)
    assert result.solved and result.status == "solved", result.message
    assert result.plan.phases == [] and result.stats.regrasps == 0
    assert regrasp.replay(scene, result.plan).validated
    saved = tmp_path / "plan.json"
    result.plan.save(saved)
    cli = run_cli("replay", saved, "--scene", path)
    assert cli.returncode == 0 and "validated: true" in cli.stdout, cli.stdout + cli.stderr
    out = tmp_path / "bench"
    bench = run_cli("bench", "--scenes", folder, "--methods", "rmp", "--time-limit", SAFETY_NET_S, "--quiet",
                    "--out", out)
    assert bench.returncode == 0, bench.stdout + bench.stderr
    rows = list(csv.DictReader((out / "results.csv").open()))
    assert len(rows) == 1 and rows[0]["status"] == "solved" and rows[0]["regrasps"] == "0", rows


def test_plan_takes_the_clearance_model(scenes):
    """clearance='contact' plans touching (`regrasp plan --clearance contact`); the method says so."""
    r = regrasp.plan(scenes["cage"], method="rmp", seed=1, time_limit=SAFETY_NET_S, clearance="contact")
    assert r.solved, r.message
    assert r.plan.method == "rmp+contact"
    assert regrasp.replay(scenes["cage"], r.plan).validated
    with pytest.raises(regrasp.InputError, match="clearance: unknown model 'touch'"):
        regrasp.plan(scenes["cage"], clearance="touch")


def test_plan_reaches_every_goal():
    """A YAML scene with two goals into one pocket: both objects end in it, the replay checks both."""
    scene = regrasp.Scene.load(scene_path("test/two_goals"))
    assert [g["object"] for g in scene.goals] == ["a", "b"]
    result = regrasp.plan(scene, time_limit=SAFETY_NET_S)
    assert result.status == "solved", result.message
    carried = {ph.object for ph in result.plan.phases if ph.kind == "transfer"}
    assert carried == {"a", "b"}
    verdict = regrasp.replay(scene, result.plan)
    assert verdict.validated and verdict.goal_reached, str(verdict)


def test_plan_takes_the_blocker_search_options():
    """boxes_in_row within 40 NLP solves: the grid reasoning (and the NAMO search) clear the three boxes nearest
    first; without both (as `regrasp plan --no-grid-reasoning --no-namo`) the budget runs out with nothing moved."""
    scene = regrasp.Scene.load(scene_path("test/boxes_in_row"))
    on = regrasp.plan(scene, seed=1, time_limit=SAFETY_NET_S, max_nlp_solves=40, validate=False)
    assert on.solved and on.plan.fixed_movables == []
    off = regrasp.plan(scene, seed=1, time_limit=SAFETY_NET_S, max_nlp_solves=40, validate=False, grid_reasoning=False,
                       namo=False)
    assert not off.solved and off.plan.fixed_movables == ["box1", "box2", "box3"]
    with pytest.raises(regrasp.InputError, match="blocker_depth"):
        regrasp.plan(scene, blocker_depth=9)
