"""The README's two examples are the files that the tests run (examples/cpp: ctest example_cpp)."""
import pathlib
import subprocess
import sys

from conftest import ROOT, run_cli


def readme_blocks(language: str) -> list:
    text = (ROOT / "README.md").read_text()
    blocks, fence = [], f"```{language}\n"
    while fence in text:
        text = text.split(fence, 1)[1]
        block, text = text.split("```\n", 1)
        blocks.append(block)
    return blocks


def test_readme_shows_the_examples_verbatim():
    assert (ROOT / "examples/python/quickstart.py").read_text() in readme_blocks("python")
    assert (ROOT / "examples/cpp/main.cpp").read_text() in readme_blocks("cpp")
    assert (ROOT / "examples/cpp/CMakeLists.txt").read_text() in readme_blocks("cmake")


def test_python_example_runs(tmp_path):
    out = subprocess.run([sys.executable, str(ROOT / "examples/python/quickstart.py")], cwd=tmp_path,
                         capture_output=True, text=True, timeout=300)
    assert out.returncode == 0, out.stdout + out.stderr
    assert "validated: true" in out.stdout and "min_regrasps 1" in out.stdout
    assert pathlib.Path(tmp_path / "tunnel_plan.png").read_bytes().startswith(b"\x89PNG")
    cli = run_cli("replay", "tunnel_plan.json", cwd=tmp_path)
    assert cli.returncode == 0, cli.stdout + cli.stderr
