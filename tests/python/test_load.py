# hcut.load: arrays of the file, the loaders' checks, the CLI's messages.
import numpy as np
import pytest

import hcut
from conftest import cli_json, run_cli


def test_load_gives_the_files_vertices_and_triangles(models):
    V, F = hcut.load(models / "eight.off")
    assert V.dtype == np.float64 and V.shape == (315, 3)
    assert F.dtype == np.int32 and F.shape == (634, 3)
    lines = (models / "eight.off").read_text().split("\n")
    first = [float(x) for x in lines[2].split()]
    assert V[0].tolist() == first
    info = cli_json("info", models / "eight.off", "--json")
    assert (info["vertices"], info["faces"]) == V.shape[:1] + F.shape[:1]


def test_polygons_are_triangulated(models):
    V, F = hcut.load(str(models / "double-torus-example.off"))
    info = cli_json("info", models / "double-torus-example.off", "--json")
    assert F.shape == (info["faces"], 3) and V.shape == (info["vertices"], 3)
    assert F.min() >= 0 and F.max() < len(V)


BAD_FILES = {
    "missing.off": None,
    "nan.off": "OFF\n3 1 0\n0 0 0\n1 0 nan\n0 1 0\n3 0 1 2\n",
    "out_of_range.off": "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n",
    "truncated.off": "OFF\n4 2 0\n0 0 0\n1 0 0\n",
    "nonmanifold.off": "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n0 -1 0\n3 0 1 2\n3 1 0 3\n3 0 1 4\n",
    "empty.obj": "\n",
    "unknown.xyz": "hello\n",
}


@pytest.mark.parametrize("name", sorted(BAD_FILES))
def test_bad_files_raise_input_error_with_the_cli_message(tmp_path, name):
    path = tmp_path / name
    if BAD_FILES[name] is not None:
        path.write_text(BAD_FILES[name])
    with pytest.raises(hcut.InputError) as error:
        hcut.load(path)
    _, stderr = run_cli("info", path, "--json", expect=1)
    assert stderr.strip() == f"hcut: error: {error.value}"
    assert str(path) in str(error.value)
    assert isinstance(error.value, ValueError)


def test_repairs_are_warnings(tmp_path):
    # Two triangles sharing edge 1-2, the second one facing the other way: re-oriented.
    path = tmp_path / "flipped.off"
    path.write_text("OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 1 2 3\n")
    with pytest.warns(hcut.InputWarning, match="re-oriented"):
        V, F = hcut.load(path)
    assert F.shape == (2, 3)


def test_path_must_be_a_path():
    with pytest.raises(TypeError):
        hcut.load(42)
