# The inputs are read in place: the module adds no numpy copy of V or F (whatever their dtype or
# layout), and the result arrays it does not build itself are the engine's own vectors.
# tracemalloc sees every numpy data buffer, so a copy of an input would show in the peak.
import tracemalloc

import numpy as np
import pytest

import hcut


def numpy_owned_bytes(arrays):
    """Bytes of the arrays whose data numpy allocated (not views on the engine's vectors)."""
    return sum(a.nbytes for a in arrays if isinstance(a, np.ndarray) and a.base is None)


def traced_peak(call):
    tracemalloc.start()
    try:
        result = call()
        return result, tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()


LAYOUTS = {
    "float64/int32": lambda V, F: (V, F),
    "float32/int64": lambda V, F: (V.astype(np.float32), F.astype(np.int64)),
    "fortran order": lambda V, F: (np.asfortranarray(V), np.asfortranarray(F)),
    "strided views": lambda V, F: (np.repeat(V, 2, axis=1)[:, ::2], np.repeat(F, 2, axis=1)[:, ::2]),
}


@pytest.mark.parametrize("layout", LAYOUTS)
def test_the_inputs_are_not_copied(generated_mesh, layout):
    V, F = LAYOUTS[layout](*hcut.load(generated_mesh(24)))
    budget = min(V.nbytes, F.nbytes) / 4  # far below one copy of either input

    d, peak = traced_peak(lambda: hcut.geodesic(V, F, 0))
    assert d.shape == (len(V),) and d.base is not None  # the engine's own distances, not a copy
    assert peak < budget, f"hcut.geodesic allocated {peak} bytes in numpy (V {V.nbytes}, F {F.nbytes})"

    classes, peak = traced_peak(lambda: hcut.edge_classes(V, F, 0))
    peak -= numpy_owned_bytes(classes.values())
    assert peak < budget, f"hcut.edge_classes allocated {peak} bytes beyond its result"

    r, peak = traced_peak(lambda: hcut.cut(V, F, 0))
    arrays = [r.cut_edges, r.disk_V, r.disk_F, r.disk_to_input, r.disk_face_to_input, r.uv, r.face_stretch,
              r.face_stretch_linf]
    for a in (r.uv, r.face_stretch, r.face_stretch_linf, r.disk_face_to_input):
        assert a.base is not None  # moved out of the engine's result, not copied
    peak -= numpy_owned_bytes(arrays)
    assert peak < budget, f"hcut.cut allocated {peak} bytes beyond its result arrays"


def test_result_arrays_outlive_their_call(double_torus):
    V, F = hcut.load(double_torus)
    r = hcut.cut(V, F, 0)
    uv, stretch = r.uv, r.face_stretch
    expected_uv, expected_stretch = uv.copy(), stretch.copy()
    del r
    d = hcut.geodesic(V, F, 3)
    hcut.cut(V, F, 7)  # reuses the freed memory, if anything still pointed there
    assert np.array_equal(uv, expected_uv) and np.array_equal(stretch, expected_stretch)
    assert uv.shape == (len(uv), 2) and uv.dtype == np.float64 and uv.flags.c_contiguous
    assert np.all(np.isfinite(d))
