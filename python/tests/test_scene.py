"""Scene.load: the fields as Python values, pictures, and errors as on the command line."""
import pytest

import regrasp
from conftest import NAMED, run_cli, scene_path


@pytest.mark.parametrize("name", NAMED)
def test_named_scenes_load_with_their_fields(scenes, name):
    s = scenes[name]
    assert s.name == name
    assert s.file == str(scene_path(name))
    xmin, ymin, xmax, ymax = s.bounds
    assert xmin < xmax and ymin < ymax
    assert set(s.goal) == {"center", "size"} and all(v > 0 for v in s.goal["size"])
    assert len(s.agent_start) == 2 and s.agent["radius"] > 0 and s.agent["urdf"].endswith(".urdf")
    assert set(s.object) == {"name", "shape", "start", "yaw", "mass"} and s.object["yaw"] == 0.0
    assert s.agent["yaw"] is None and s.movables == []
    assert s.obstacles and all(set(o) == {"shape", "pose"} and len(o["pose"]) == 3 for o in s.obstacles)


def test_tunnel_fields_match_the_file(scenes):
    s = scenes["tunnel"]
    assert s.bounds == (-2.0, -1.2, 2.0, 1.2)
    assert s.agent_start == (-1.5, -0.8)
    assert s.object["shape"] == {"box": (0.9, 0.1, 0.1)} and s.object["start"] == (-1.2, 0.6)
    assert s.goal["center"] == pytest.approx((1.4, 0.6)) and s.goal["size"] == pytest.approx((0.3, 0.3))
    assert len(s.obstacles) == 5 and s.obstacles[0] == {"shape": {"box": (0.7, 0.81, 0.3)}, "pose": (0.0, -0.795, 0.0)}
    assert s.agent["radius"] == pytest.approx(0.15)


def test_picture_is_png(scenes):
    png = scenes["cage"].picture(width=300)
    assert isinstance(png, bytes) and png.startswith(b"\x89PNG\r\n\x1a\n")
    assert scenes["cage"]._repr_png_().startswith(b"\x89PNG")


def test_malformed_scene_raises_input_error_with_the_command_line_message(malformed_scene):
    with pytest.raises(regrasp.InputError) as e:
        regrasp.Scene.load(malformed_scene)
    assert "obstacles[1].shape.box" in str(e.value)
    cli = run_cli("info", malformed_scene)
    assert cli.returncode == 2
    assert cli.stderr.strip() == f"error: {e.value}"


def test_missing_scene_file_is_an_input_error(tmp_path):
    with pytest.raises(regrasp.InputError, match="nothing.yaml"):
        regrasp.Scene.load(tmp_path / "nothing.yaml")
    assert issubclass(regrasp.InputError, ValueError)


def test_turned_object_goal_yaw_and_yaw_joint_are_fields():
    """The orientation fields of the scene contract (DESIGN.md 2b): start yaw, goal yaw, the agent's yaw joint."""
    s = regrasp.Scene.load(scene_path("test/turned_bar_goal_turned_yaw"))
    assert s.object["start"] == pytest.approx((-1.0, 0.5)) and s.object["yaw"] == pytest.approx(0.6)
    assert s.goal["yaw"] == 0.0 and s.goal["yaw_tolerance"] == pytest.approx(0.1)
    joint = s.agent["yaw"]
    assert set(joint) == {"name", "continuous", "lower", "upper", "max_velocity", "max_effort"}
    assert joint["lower"] < 0.0 < joint["upper"] and joint["max_velocity"] > 0.0
    two_dof = regrasp.Scene.load(scene_path("test/turned_bar_goal_turned"))
    assert two_dof.agent["yaw"] is None and two_dof.object["yaw"] == pytest.approx(0.6)


def test_movables_besides_the_target_are_listed():
    s = regrasp.Scene.load(scene_path("test/boxes_in_row"))
    assert [m["name"] for m in s.movables] == ["box1", "box2", "box3"]
    assert s.object["name"] not in {m["name"] for m in s.movables}
    for m in s.movables:
        assert set(m) == {"name", "shape", "start", "yaw", "mass"} and m["mass"] > 0 and len(m["start"]) == 2
