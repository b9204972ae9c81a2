# hcut.cut against `hcut cut --json`, and the arrays of its result.
import numpy as np
import pytest

import hcut
from conftest import cli_json


def cli_cut(path, source, method="crossing", param="square", *extra):
    return cli_json("cut", path, "--source", source, "--method", method, "--param", param, *extra, "--json")


def without_times(j):
    j = dict(j)
    times = j.pop("time_s")
    assert sorted(times) == ["classify", "cut", "geodesic", "param", "shorten", "total"]
    return j


def test_eight_is_the_clis(models):
    V, F = hcut.load(models / "eight.off")
    r = hcut.cut(V, F, 0)
    expected = cli_cut(models / "eight.off", 0)
    assert (r.disk_euler, r.boundary_loops) == (1, 1)
    assert r.l2 == expected["stretch"]["l2"]  # bit for bit: the same engine call
    assert without_times(r.as_json()) == without_times(expected)
    assert r.cut_edges.tolist() == expected["cut_edges"]
    assert r.genus == 2 and r.method == "crossing" and r.shape == "square"


@pytest.mark.parametrize("method,param,extra", [
    ("gu2002", "circle", {}),
    ("crossing", "none", {"classes": "locus", "shorten": False}),
    ("crossing", "square", {"approximate": 1e-4}),
])
def test_options_are_the_clis(double_torus, method, param, extra):
    V, F = hcut.load(double_torus)
    r = hcut.cut(V, F, 5, method=method, param=param, **extra)
    flags = []
    if extra.get("classes"):
        flags += ["--classes", extra["classes"]]
    if extra.get("shorten") is False:
        flags += ["--no-shorten"]
    if extra.get("approximate"):
        flags += ["--approximate", str(extra["approximate"])]
    expected = cli_cut(double_torus, 5, method, param, *flags)
    assert without_times(r.as_json()) == without_times(expected)
    assert r.as_json()["geodesic"] == ("approximate" if extra.get("approximate") else "exact")
    if param == "none":
        assert r.l2 is None and r.uv is None and r.face_stretch is None and "stretch" not in r.as_json()


def test_arrays_describe_the_disk(models):
    V, F = hcut.load(models / "eight.off")
    r = hcut.cut(V, F, 0)
    n, m = r.disk_vertices, r.disk_faces
    assert r.disk_V.shape == (n, 3) and r.disk_F.shape == (m, 3) == F.shape
    assert r.disk_to_input.shape == (n,) and r.disk_V.dtype == np.float64
    assert np.array_equal(r.disk_V, V[r.disk_to_input])  # each disk vertex is a copy of its input vertex
    assert np.array_equal(r.disk_face_to_input, np.arange(len(F)))
    # Disk face i is input face i, its corners split from that face's corners.
    assert np.array_equal(np.sort(r.disk_to_input[r.disk_F], axis=1), np.sort(F, axis=1))
    # Euler characteristic of the disk arrays.
    edges = {tuple(sorted(e)) for f in r.disk_F.tolist() for e in ((f[0], f[1]), (f[1], f[2]), (f[2], f[0]))}
    assert n - len(edges) + m == 1
    # Cut edges are input edges, each once; the cut vertices are split in the disk.
    input_edges = {tuple(sorted(e)) for f in F.tolist() for e in ((f[0], f[1]), (f[1], f[2]), (f[2], f[0]))}
    assert {tuple(e) for e in r.cut_edges.tolist()} <= input_edges
    assert n > len(V)
    # UV in the (slightly bulged) unit square; per-face stretch finite and >= 1 on average.
    assert r.uv.shape == (n, 2) and r.uv.min() > -0.1 and r.uv.max() < 1.1
    assert r.face_stretch.shape == (m,) and np.all(np.isfinite(r.face_stretch))
    a = r.uv[r.disk_F]
    signed = (a[:, 1, 0] - a[:, 0, 0]) * (a[:, 2, 1] - a[:, 0, 1]) - (a[:, 2, 0] - a[:, 0, 0]) * (a[:, 1, 1] - a[:, 0, 1])
    assert np.all(signed > 0) and r.flipped == 0
    assert abs(np.sqrt(np.sum(r.face_stretch ** 2 * area3d(r.disk_V, r.disk_F)) / np.sum(area3d(r.disk_V, r.disk_F)))
               - r.l2) < 1e-9 * r.l2


def area3d(V, F):
    return 0.5 * np.linalg.norm(np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]]), axis=1)


def test_several_components_are_cut_on_the_sources(double_torus):
    V, F = hcut.load(double_torus)
    # A shifted copy first, then the mesh itself (same coordinates, indices offset by len(V)).
    V2 = np.vstack([V + [10, 0, 0], V])
    F2 = np.vstack([F, F + len(V)]).astype(np.int32)
    with pytest.warns(hcut.InputWarning, match=r"\(V, F\): 2 connected components"):
        r = hcut.cut(V2, F2, len(V) + 5)
    single = hcut.cut(V, F, 5)
    assert r.l2 == single.l2
    assert np.array_equal(r.cut_edges, single.cut_edges + len(V))
    assert np.array_equal(r.disk_face_to_input, np.arange(len(F), 2 * len(F)))
    assert np.array_equal(r.disk_to_input, single.disk_to_input + len(V))


def test_repr_and_version():
    assert hcut.__version__.count(".") == 2
    V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], float)
    F = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]], np.int32)
    r = hcut.cut(V, F, 0)
    assert repr(r).startswith("<hcut.CutResult crossing source=0 genus=0")
