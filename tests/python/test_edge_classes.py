# hcut.edge_classes against `hcut cut --classes-out`.
import json

import numpy as np
import pytest

import hcut
from conftest import run_cli


@pytest.mark.parametrize("rule", ["paper", "locus"])
def test_classes_are_the_clis(double_torus, tmp_path, rule):
    V, F = hcut.load(double_torus)
    classes = hcut.edge_classes(V, F, 11, rule=rule)
    out = tmp_path / "classes.json"
    run_cli("cut", double_torus, "--source", 11, "--method", "crossing", "--classes", rule,
            "--classes-out", out, "--json")
    expected = json.loads(out.read_text())
    assert sorted(classes) == ["blue", "green", "red", "yellow"]
    for name, edges in classes.items():
        assert edges.dtype == np.int32 and edges.ndim == 2 and edges.shape[1] == 2
        assert edges.tolist() == expected[name], name
    assert len(classes["red"]) > 0


def test_locus_red_differs_from_paper_red(models):
    V, F = hcut.load(models / "eight.off")
    paper = hcut.edge_classes(V, F, 0)
    locus = hcut.edge_classes(V, F, 0, rule="locus")
    assert paper["red"].tolist() != locus["red"].tolist()
    assert len(locus["blue"]) == 0  # the locus rule has no blue edges
