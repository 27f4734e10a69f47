"""geoskel.extract on a cylinder: the arrays' shapes and types, and real values (the axis,
the radius, one chain) so that a wrong conversion fails."""

import numpy as np
import pytest

import geoskel


def check_cylinder_skeleton(result, count):
    nodes = result.nodes
    assert nodes.shape == (len(result), 3) and nodes.dtype == np.float64
    assert len(result) > 20
    # On the axis (x = y = 0) and within the tube's length.
    assert np.abs(nodes[:, :2]).max() < 0.3
    assert nodes[:, 2].min() > -0.5 and nodes[:, 2].max() < 8.5
    assert abs(np.median(result.radii) - 1.0) < 0.1
    # One chain from one root: parents point backwards, edges are (parent, child).
    parents = result.parents
    assert parents.dtype == np.int32 and parents.shape == (len(result),)
    assert (parents == -1).sum() == 1 and parents[0] == -1
    assert np.all(parents[1:] < np.arange(1, len(result)))
    assert result.edges.shape == (len(result) - 1, 2)
    assert np.array_equal(result.edges[:, 0], parents[1:])
    assert result.branch_nodes == 0
    labels = result.labels
    for name in ("node", "distance", "level", "component"):
        assert labels[name].shape == (count,)
    assert labels["node"].max() < len(result)
    assert (labels["node"] >= 0).mean() > 0.9


def test_extract_gives_the_axis_of_a_cylinder(cylinder):
    result = geoskel.extract(cylinder)
    check_cylinder_skeleton(result, len(cylinder))
    assert result.point_count == len(cylinder)
    assert result["nodes"] is result.nodes or np.array_equal(result["nodes"], result.nodes)
    assert set(result.to_dict()) >= {"nodes", "radii", "parents", "edges", "labels", "params"}


def test_any_dtype_order_and_array_like_gives_the_same_skeleton(cylinder):
    reference = geoskel.extract(cylinder, threads=1)
    as_f32 = geoskel.extract(cylinder.astype(np.float32))
    check_cylinder_skeleton(as_f32, len(cylinder))
    for variant in (np.asfortranarray(cylinder), cylinder.tolist(),
                    np.hstack([cylinder, cylinder])[:, 3:]):  # a strided view
        result = geoskel.extract(variant, threads=2)
        assert np.array_equal(result.nodes, reference.nodes)
        assert np.array_equal(result.parents, reference.parents)


def test_keywords_reach_the_library_and_come_back_as_used(cylinder):
    result = geoskel.extract(cylinder, neighbor_count=12, level_count=40, source="lowest-z",
                             sections="radius", spur_length=0.0, alpha=0.05, beta=0.95)
    params = result.params
    assert params["neighbor_count"] == 12
    assert params["level_count"] == 40
    assert params["source"] == "lowest-z"
    assert params["sections"] == "radius"
    assert params["alpha"] == 0.05 and params["beta"] == 0.95
    # lowest-z: the root is at the bottom.
    assert result.nodes[0, 2] < 1.0
    assert result.components[0]["level_count"] == 40
    top = geoskel.extract(cylinder, source=(0.0, 0.0, 9.0))
    assert top.nodes[0, 2] > 7.0
    assert geoskel.extract(cylinder, source=int(np.argmax(cylinder[:, 2]))).nodes[0, 2] > 7.0


def test_automatic_choices_are_reported(cylinder):
    result = geoskel.extract(cylinder)
    assert result.params["neighbor_count"] == 10  # chosen, not the 0 given
    assert result.join_count == 0  # one piece at n = 10: nothing joined
    assert result.params["level_count"] > 0
    assert geoskel.default_params()["neighbor_count"] == 0
    assert "neighbor_count (int, default 0)" in geoskel.extract.__doc__


def test_paper_keyword_applies_the_method_as_published(cylinder):
    paper = geoskel.extract(cylinder, paper=True)
    assert paper.params["sections"] == "paper"
    assert paper.params["spur_length"] == 0.0
    assert len(paper) > 5 * len(geoskel.extract(cylinder))  # the literal rule shatters rings


def test_preset_keyword_applies_first_and_keywords_win(cylinder):
    params = geoskel.extract(cylinder, preset="tree").params
    assert params["source"] == "lowest-z" and params["max_edge_ratio"] == 1.5
    assert params["twig_neighbor_count"] == 5
    params = geoskel.extract(cylinder, preset="scan", min_neighbor_count=11).params
    assert params["min_neighbor_count"] == 11
    assert geoskel.extract(cylinder, preset="vessel").params["keep_loops"] is True
    with pytest.raises(geoskel.Error, match="expected tree, vessel or scan"):
        geoskel.extract(cylinder, preset="forest")
    with pytest.raises(TypeError):
        geoskel.extract(cylinder, preset=3)
    with pytest.raises(ValueError, match="exclude each other"):
        geoskel.extract(cylinder, preset="tree", paper=True)


def test_two_clouds_give_two_trees(cylinder):
    both = np.vstack([cylinder, cylinder + [50.0, 0.0, 0.0]])
    result = geoskel.extract(both)
    assert (result.parents == -1).sum() == 2
    assert len(result.components) == 2
    assert set(np.unique(result.node_components)) == {0, 1}


def test_the_fit_score_is_reported_unless_turned_off(cylinder):
    result = geoskel.extract(cylinder)
    assert result.fit is not None and result.fit["median_r"] < 0.2
    assert result.labels["fit_distance"].shape == (len(cylinder),)
    unfit = geoskel.extract(cylinder, compute_fit=False)
    assert unfit.fit is None and "fit_distance" not in unfit.labels
    assert np.array_equal(unfit.nodes, result.nodes)
