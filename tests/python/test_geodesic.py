# hcut.geodesic, hcut.geodesic_field and hcut.isolines against the CLI and the geometry.
import numpy as np
import pytest

import hcut
from conftest import cli_json, run_cli


def cli_distances(path, source, tmp_path, *extra):
    out = tmp_path / "dist.txt"
    run_cli("geodesic", path, "--source", source, "--out", out, *extra)
    return np.array([float(x) for x in out.read_text().split()])


@pytest.mark.parametrize("name,source", [("eight.off", 0), ("rotor.off", 17), ("holes.off", 5)])
def test_distances_are_the_clis_bit_for_bit(models, tmp_path, name, source):
    V, F = hcut.load(models / name)
    d = hcut.geodesic(V, F, source)
    assert d.dtype == np.float64 and d.shape == (len(V),)
    assert np.array_equal(d, cli_distances(models / name, source, tmp_path))  # 17 digits round-trip


def test_approximate_is_the_clis_and_close_to_exact(models, tmp_path):
    V, F = hcut.load(models / "knot.off")
    exact = hcut.geodesic(V, F, 3)
    approx = hcut.geodesic(V, F, 3, approximate=1e-3)
    assert np.array_equal(approx, cli_distances(models / "knot.off", 3, tmp_path, "--approximate", 1e-3))
    diagonal = np.linalg.norm(V.max(0) - V.min(0))
    assert not np.array_equal(approx, exact)
    assert np.max(np.abs(approx - exact)) <= 25 * 1e-3 * diagonal


def test_field_matches_and_reports_windows(double_torus, tmp_path):
    V, F = hcut.load(double_torus)
    field = hcut.geodesic_field(V, F, 7)
    assert field.source == 7 and field.exact
    # hcut.geodesic (exact) is the distances-only wavefront engine, the field the MMP engine's:
    # the same distances to round-off.
    distances = hcut.geodesic(V, F, 7)
    assert np.max(np.abs(field.distances - distances)) <= 1e-12 * np.max(distances)
    assert field.windows >= len(F)  # every edge carries at least one window
    # The CLI counts the field's windows with --field (without it, the wavefront's propagated ones).
    info = cli_json("geodesic", double_torus, "--source", 7, "--out", "/dev/null", "--field",
                    tmp_path / "field.json", "--json")
    assert field.windows == info["windows"]
    assert not hcut.geodesic_field(V, F, 7, approximate=1e-3).exact


def test_unreached_vertices_are_inf():
    # Two separate triangles: the second is not reachable from vertex 0.
    V = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [5, 0, 0], [6, 0, 0], [5, 1, 0]], float)
    F = np.array([[0, 1, 2], [3, 4, 5]], np.int32)
    with pytest.warns(hcut.InputWarning, match="2 connected components"):
        d = hcut.geodesic(V, F, 0)
    assert np.all(np.isfinite(d[:3])) and np.all(np.isinf(d[3:]))


def test_linear_isolines_of_a_height_function(double_torus):
    V, F = hcut.load(double_torus)
    z = V[:, 2]
    level = 0.5 * (z.min() + z.max()) + 1e-3
    [lines] = hcut.isolines(V, F, z, [level])
    assert len(lines) >= 1
    for line in lines:
        assert line.shape[1] == 3 and len(line) >= 4
        assert np.allclose(line[:, 2], level, atol=1e-12)
        assert np.array_equal(line[0], line[-1])  # a closed surface: closed isolines
    # A level outside the range has no isoline; a scalar gives one list too.
    assert hcut.isolines(V, F, z, z.max() + 1) == [[]]


def test_exact_isolines_follow_the_linear_ones(models):
    V, F = hcut.load(models / "eight.off")
    field = hcut.geodesic_field(V, F, 0)
    d = field.distances
    values = [0.25 * d.max(), 0.5 * d.max()]
    exact = hcut.isolines(V, F, field, values)
    linear = hcut.isolines(V, F, d, values)
    edge = np.median(np.linalg.norm(V[F[:, 0]] - V[F[:, 1]], axis=1))
    for e, l in zip(exact, linear):
        assert len(e) >= 1 and len(l) >= 1
        pe, pl = np.vstack(e), np.vstack(l)
        nearest = np.min(np.linalg.norm(pe[:, None, :] - pl[None, :, :], axis=2), axis=1)
        assert nearest.max() < edge  # the exact curve stays within an edge of the interpolated one
    # The two values give different curves.
    assert not np.allclose(np.vstack(exact[0]).mean(0), np.vstack(exact[1]).mean(0))
