# Bad arrays: a Python exception naming the problem, never a crash.
import numpy as np
import pytest

import hcut

# A tetrahedron: the smallest closed surface.
V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=np.float64)
F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]], dtype=np.int32)

CALLS = {
    "geodesic": lambda V, F, s=0: hcut.geodesic(V, F, s),
    "geodesic_field": lambda V, F, s=0: hcut.geodesic_field(V, F, s),
    "edge_classes": lambda V, F, s=0: hcut.edge_classes(V, F, s),
    "cut": lambda V, F, s=0: hcut.cut(V, F, s),
    "isolines": lambda V, F, s=0: hcut.isolines(V, F, np.zeros(4 if V is None else np.shape(V)[0]), [0.5]),
}


@pytest.fixture(params=sorted(CALLS))
def call(request):
    return CALLS[request.param]


def test_good_arrays_work(call):
    call(V, F)


def test_wrong_shape_of_V(call):
    with pytest.raises(ValueError, match=r"V must have shape \(n, 3\), got \(4, 2\)"):
        call(V[:, :2], F)
    with pytest.raises(ValueError, match=r"V must have shape \(n, 3\), got \(12,\)"):
        call(V.ravel(), F)


def test_wrong_shape_of_F(call):
    with pytest.raises(ValueError, match=r"F must have shape \(m, 3\), got \(4, 4\)"):
        call(V, np.hstack([F, F[:, :1]]))


def test_wrong_dtype_of_V(call):
    with pytest.raises(TypeError, match="V must be a float64 .* got dtype int64"):
        call(V.astype(np.int64), F)
    with pytest.raises(TypeError, match="V must be a float64"):
        call(np.array([["a", "b", "c"]] * 4), F)


def test_wrong_dtype_of_F(call):
    with pytest.raises(TypeError, match="F must be an int32 .* got dtype float64"):
        call(V, F.astype(np.float64))
    with pytest.raises(TypeError, match="F must be an int32 .* got dtype uint8"):
        call(V, F.astype(np.uint8))


def test_none_arrays(call):
    with pytest.raises(TypeError, match="V is None"):
        call(None, F)
    with pytest.raises(TypeError, match="F is None"):
        call(V, None)


def test_nan_and_inf_coordinates(call):
    bad = V.copy()
    bad[2, 1] = np.nan
    with pytest.raises(hcut.InputError, match=r"\(V, F\): vertex 2 has a NaN coordinate"):
        call(bad, F)
    bad[2, 1] = np.inf
    with pytest.raises(hcut.InputError, match="vertex 2 has an infinite coordinate"):
        call(bad, F)


def test_indices_out_of_range(call):
    bad = F.copy()
    bad[3, 2] = 4
    with pytest.raises(hcut.InputError, match=r"face 3 uses vertex index 4, out of range \(the mesh has 4 vertices\)"):
        call(V, bad)
    bad[3, 2] = -1
    with pytest.raises(hcut.InputError, match="face 3 uses vertex index -1, out of range"):
        call(V, bad)
    big = F.astype(np.int64)
    big[0, 0] = 2**40
    with pytest.raises(hcut.InputError, match=f"face 0 uses vertex index {2**40}, out of range"):
        call(V, big)


def test_topology_errors_are_the_loaders(call):
    with pytest.raises(hcut.InputError, match="faces 0 and 4 are duplicates"):
        call(V, np.vstack([F, F[:1]]))
    with pytest.raises(hcut.InputError, match="face 1 repeats vertex 0"):
        call(V, np.array([[0, 2, 1], [0, 0, 3]], dtype=np.int32))
    with pytest.raises(hcut.InputError, match="the mesh has vertices but no faces"):
        call(V, np.zeros((0, 3), dtype=np.int32))
    # Three faces on edge 0-1.
    V5 = np.vstack([V, [[0, -1, 0]]])
    with pytest.raises(hcut.InputError, match="non-manifold edge at vertices 0-1"):
        call(V5, np.vstack([F, [[0, 1, 4]]]))


def test_source_out_of_range():
    for source in (4, -1):
        with pytest.raises(hcut.InputError, match=f"source vertex {source} out of range \\(V has 4 vertices\\)"):
            hcut.cut(V, F, source)
        with pytest.raises(hcut.InputError, match=f"source vertex {source} out of range"):
            hcut.geodesic(V, F, source)
    with pytest.raises(TypeError):
        hcut.geodesic(V, F, "zero")


def test_bad_options():
    with pytest.raises(ValueError, match="method must be 'gu2002' or 'crossing', got 'tree'"):
        hcut.cut(V, F, 0, method="tree")
    with pytest.raises(ValueError, match="param must be"):
        hcut.cut(V, F, 0, param="disk")
    with pytest.raises(ValueError, match="rule must be 'paper' or 'locus'"):
        hcut.edge_classes(V, F, 0, rule="red")
    with pytest.raises(ValueError, match="approximate must be None or a tolerance T > 0"):
        hcut.geodesic(V, F, 0, approximate=-1)
    with pytest.raises(TypeError, match="progress must be None or a callable"):
        hcut.geodesic(V, F, 0, progress=3)
    with pytest.raises(TypeError):
        hcut.geodesic(V, F, 0, cancel="yes")
    with pytest.raises(TypeError, match="cancel must be None or an hcut.CancelToken"):
        hcut.geodesic(V, F, 0, cancel="yes")


def test_isolines_values_and_field_checks():
    with pytest.raises(ValueError, match=r"one value per vertex \(shape \(4,\)\)"):
        hcut.isolines(V, F, np.zeros(3), 0.5)
    with pytest.raises(ValueError, match="values must be finite"):
        hcut.isolines(V, F, np.zeros(4), [np.nan])
    with pytest.raises(ValueError, match="is NaN"):
        hcut.isolines(V, F, np.array([0, np.nan, 0, 0]), 0.5)
    field = hcut.geodesic_field(V, F, 0)
    with pytest.raises(ValueError, match="computed on another mesh"):
        hcut.isolines(V * 2, F, field, 0.5)
    # The arrays are compared with the field's mesh in place: the same triangles with their corners
    # rotated are the same mesh, another triangle is not.
    assert len(hcut.isolines(V, np.roll(F, 1, axis=1), field, 0.5)[0]) == len(hcut.isolines(V, F, field, 0.5)[0])
    other = F.copy()
    other[0] = [0, 1, 3]
    with pytest.raises(ValueError, match="computed on another mesh"):
        hcut.isolines(V, other, field, 0.5)


def test_strided_and_listed_inputs_read_the_same():
    d = hcut.geodesic(V, F, 0)
    wide = np.zeros((4, 6))
    wide[:, ::2] = V
    assert np.array_equal(hcut.geodesic(wide[:, ::2], F, 0), d)          # non-contiguous columns
    assert np.array_equal(hcut.geodesic(np.asfortranarray(V), F, 0), d)  # column-major
    assert np.array_equal(hcut.geodesic(V.tolist(), F.astype(np.int64).tolist(), 0), d)
    assert np.array_equal(hcut.geodesic(V.astype(np.float32), F, 0), d)  # exact in float32 here
    assert d[0] == 0 and np.allclose(d[1:], 1, rtol=1e-15)


def test_repairs_of_arrays_are_warnings():
    flipped = F.copy()
    flipped[3] = flipped[3, ::-1]  # one face against its neighbours
    with pytest.warns(hcut.InputWarning, match=r"\(V, F\): inconsistent face orientation: 1 faces re-oriented"):
        d = hcut.geodesic(V, flipped, 0)
    assert np.array_equal(d, hcut.geodesic(V, F, 0))
    with pytest.warns(hcut.InputWarning, match="re-oriented"):
        assert hcut.cut(V, flipped, 0).disk_euler == 1
