"""build_map: areas, signatures and phi as NumPy arrays (views where the map has the buffer)."""
import numpy as np
import pytest

import regrasp
from conftest import MIN_REGRASPS, NAMED


@pytest.fixture(scope="module")
def tunnel_map(scenes):
    return regrasp.build_map(scenes["tunnel"], grasps=24, voxel=0.05)


@pytest.mark.parametrize("name", NAMED)
def test_min_regrasps_of_the_named_scenes(scenes, name):
    m = regrasp.build_map(scenes[name])
    assert m.min_regrasps == MIN_REGRASPS[name]
    assert m.found and m.path_regrasps >= m.min_regrasps


def test_shapes_and_dtypes(tunnel_map):
    m = tunnel_map
    K, ny, nx = m.grasps, m.ny, m.nx
    assert K == 24 and ny * nx == m.cells
    for name, shape, dtype in [("area", (ny, nx), np.int32), ("signature", (ny, nx), np.uint64),
                               ("phi", (ny, nx, K), np.float64), ("counts", (ny, nx, K), np.uint8),
                               ("anchors", (K, 2), np.float64)]:
        a = getattr(m, name)
        assert a.shape == shape and a.dtype == dtype, name
    assert m.nodes.shape[1] == 2 and m.nodes.dtype == np.int32
    assert m.edges.shape[1] == 2 and m.edges.dtype == np.int32
    assert m.path.shape == (len(m.path), 2) and len(m.path) > 0


def test_views_share_the_maps_buffers_and_are_read_only(tunnel_map):
    m = tunnel_map
    for name in ["area", "counts", "anchors", "nodes", "edges"]:
        a = getattr(m, name)
        assert not a.flags.owndata and not a.flags.writeable, name
        assert np.shares_memory(a, getattr(m, name)), f"{name}: a copy per access"
    with pytest.raises(ValueError):
        m.area[0, 0] = 7


def test_views_outlive_the_map_object(scenes):
    area = regrasp.build_map(scenes["cage_small"]).area
    counts = area.copy()
    import gc
    gc.collect()
    assert np.array_equal(area, counts) and area.max() >= 0


def test_values_agree(tunnel_map, scenes):
    m = tunnel_map
    assert np.allclose(m.phi, m.counts / m.samples)
    assert m.phi.min() >= 0.0 and m.phi.max() <= 1.0
    cells = m.area.ravel()
    assert len(m.areas) == cells.max() + 1
    assert set(np.unique(cells)) <= set(range(-2, len(m.areas)))
    for i, a in enumerate(m.areas):
        assert np.all(cells[a.cells] == i)
        assert np.all(m.signature.ravel()[a.cells] == a.signature)
        valid = (m.phi.reshape(-1, m.grasps)[a.cells] >= m.alpha).all(axis=0)
        assert a.signature == sum(1 << k for k in range(m.grasps) if valid[k])
        assert a.phi.shape == (m.grasps,)
    assert np.all(m.signature.ravel()[cells < 0] == 0)
    # Anchors touch the object: the 0.9 x 0.1 stick, agent radius 0.15.
    assert np.all(np.abs(m.anchors).max(axis=1) >= 0.15 + 0.05 - 1e-6)
    legs = m.regrasp_sequence
    assert len(legs) == m.path_regrasps + 1 and set(legs[0]) == {"grasp", "u", "areas", "place"}
    assert m.extent[1] - m.extent[0] == pytest.approx(m.nx * m.voxel)


def test_pictures(tunnel_map):
    for kind in ["segmentation", "graph", "grasps"]:
        assert tunnel_map.picture(kind, width=300).startswith(b"\x89PNG"), kind
    with pytest.raises(regrasp.InputError, match="kind 'nope'"):
        tunnel_map.picture("nope")


def test_bad_options_raise_input_error(scenes):
    with pytest.raises(regrasp.InputError, match="alpha"):
        regrasp.build_map(scenes["tunnel"], alpha=2.0)
    with pytest.raises(regrasp.InputError):
        regrasp.build_map(scenes["tunnel"], grasps=0)


def test_time_limit_raises_time_limit_reached(scenes):
    with pytest.raises(regrasp.TimeLimitReached):
        regrasp.build_map(scenes["maze3"], time_limit=1e-6)
    assert issubclass(regrasp.TimeLimitReached, RuntimeError)
