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
    assert set(s.object) == {"shape", "start", "mass"}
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
