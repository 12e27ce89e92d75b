"""The Python module against the command line's semantics: arrays that round-trip
through HDF5, keyword settings as `rsec sparsify` takes them, the same roadmap
as the CLI for a seed, progress callbacks, and errors as exceptions."""
import json
import os
import subprocess

import numpy as np
import pytest

import rsec

RSEC = os.environ.get("RSEC_BINARY", "rsec")


@pytest.fixture(scope="module")
def prm():
    return rsec.generate("easy", vertices=300, seed=3)


def test_generate_gives_arrays_and_provenance(prm):
    assert prm.states.shape == (300, 7)
    assert prm.edges.shape == (prm.edge_count, 2)
    assert (prm.edges[:, 0] < prm.edges[:, 1]).all()
    assert np.allclose(np.linalg.norm(prm.states[:, 3:], axis=1), 1.0)
    assert prm.generator == "prm_star" and prm.parameters["seed"] == 3


def test_the_same_roadmap_as_the_command_line(prm, tmp_path):
    path = tmp_path / "cli.h5"
    subprocess.run([RSEC, "generate", "-s", "easy", "-n", "300", "--seed", "3", "-q", "-o", str(path)], check=True)
    cli = rsec.load(str(path))
    assert np.array_equal(cli.states, prm.states) and np.array_equal(cli.edges, prm.edges)


def test_ompls_phase_budgets_as_the_command_line_takes_them(tmp_path):
    path = tmp_path / "ompl.h5"
    subprocess.run([RSEC, "generate", "-s", "easy", "-n", "150", "--generator", "ompl", "--expansion-checks", "700",
                    "-q", "-o", str(path)], check=True)
    cli = rsec.load(str(path))
    ours = rsec.generate("easy", vertices=150, generator="ompl", expansion_checks=700)
    assert ours.parameters["expansion_checks"] == 700 and ours.parameters["growth_checks"] == 60000
    assert np.array_equal(cli.states, ours.states) and np.array_equal(cli.edges, ours.edges)
    with pytest.raises(rsec.SettingsError, match="only with the ompl generator"):
        rsec.generate("easy", vertices=10, expansion_checks=700)
    with pytest.raises(rsec.SettingsError, match="growth_checks .*: must be at least 1"):
        rsec.generate("easy", vertices=10, generator="ompl", growth_checks=0)


def test_hdf5_and_arrays_round_trip(prm, tmp_path):
    path = str(tmp_path / "p.h5")
    prm.save(path)
    back = rsec.load(path)
    assert np.array_equal(back.states, prm.states) and np.array_equal(back.edges, prm.edges)
    again = rsec.from_arrays("easy", back.states, back.edges)
    assert again.generator == "numpy" and np.array_equal(again.edges, prm.edges)


def test_sparsify_evaluate_plan(prm):
    stages = []
    sparse = rsec.sparsify(prm, drift=0.08, heuristic="deg_sum", progress=lambda s, d, t: stages.append(s))
    assert "contracting" in stages
    assert sparse.vertex_count < prm.vertex_count and sparse.parameters["drift"] == 0.08
    spanner = rsec.sparsify(prm, method="spanner", k=3)
    assert spanner.vertex_count == prm.vertex_count
    report = rsec.evaluate(prm, sparse, queries=20, connectivity=40, simplify=True)
    assert report["comparison"]["compression"] > 1
    assert len(report["comparison"]["queries"]) == report["comparison"]["common_answered"]
    assert "simplified_comparison" in report
    path = rsec.plan(sparse, simplify=True)
    assert path is not None and path.shape[1] == 7


def test_repair_alone_equals_sparsify_with_the_repair(prm):
    sparse = rsec.sparsify(prm, drift=0.16, seed=2)
    both = rsec.sparsify(prm, drift=0.16, seed=2, repair_stretch=1.1)
    assert both.vertex_count > sparse.vertex_count, "the bound must have something to repair"
    stages = []
    repaired = rsec.repair(prm, sparse, repair_stretch=1.1, progress=lambda s, d, t: stages.append(s))
    assert "repairing stretch" in stages
    assert np.array_equal(repaired.states, both.states) and np.array_equal(repaired.edges, both.edges)
    assert repaired.parameters == both.parameters
    with pytest.raises(rsec.InputError, match="already repaired"):
        rsec.repair(prm, repaired, repair_stretch=1.05)
    with pytest.raises(rsec.SettingsError, match="repair_stretch"):
        rsec.repair(prm, sparse, repair_stretch=0.5)


def test_errors_carry_the_command_lines_message(prm, tmp_path):
    with pytest.raises(rsec.SettingsError, match="drift"):
        rsec.sparsify(prm, drift=-1)
    with pytest.raises(rsec.SettingsError, match="no such parameter"):
        rsec.sparsify(prm, nonsense=1)
    with pytest.raises(rsec.InputError, match="missing.h5"):
        rsec.load(str(tmp_path / "missing.h5"))
    broken = tmp_path / "broken.h5"
    broken.write_bytes(b"not hdf5")
    with pytest.raises(rsec.InputError, match="broken.h5"):
        rsec.load(str(broken))
    with pytest.raises(rsec.SettingsError, match="states"):
        rsec.from_arrays("easy", np.zeros((3, 6)), np.zeros((0, 2)))


def test_a_robots_roadmap_in_its_joint_space(tmp_path):
    arm = rsec.generate("panda_shelf", vertices=100, seed=2)
    assert arm.states.shape == (100, 7)  # the Panda's seven joint values
    path = tmp_path / "arm.h5"
    subprocess.run([RSEC, "generate", "-s", "panda_shelf", "-n", "100", "--seed", "2", "-q", "-o", str(path)], check=True)
    cli = rsec.load(str(path))
    assert np.array_equal(cli.states, arm.states) and np.array_equal(cli.edges, arm.edges)
    sparse = rsec.sparsify(arm, drift=0.16)
    assert sparse.vertex_count < arm.vertex_count
    report = rsec.evaluate(arm, sparse, queries=10, connectivity=10)
    assert report["comparison"]["compression"] > 1
    start = np.array([0, -0.785, 0, -2.356, 0, 1.571, 0.785])
    goal = start.copy()
    goal[6] = 0.9
    assert rsec.plan(sparse, start=start, goal=goal).shape == (2, 7)  # the goal joins the start directly
    assert np.array_equal(rsec.from_arrays("panda_shelf", arm.states, arm.edges).edges, arm.edges)
    with pytest.raises(rsec.SettingsError, match="hybrid takes a rigid body's roadmap"):
        rsec.sparsify(arm, method="hybrid")
    with pytest.raises(rsec.SettingsError, match="start: 7 joint values"):
        rsec.plan(sparse, start=np.zeros(3))
    with pytest.raises(rsec.InputError, match="built for another scenario"):
        rsec.evaluate(arm, rsec.generate("easy", vertices=50), queries=5, connectivity=5)


def test_the_module_refuses_what_the_command_line_refuses():
    easy = rsec.generate("easy", vertices=60, seed=1)
    cubicles = rsec.generate("cubicles", vertices=60, seed=1)
    with pytest.raises(rsec.InputError, match="built for another scenario"):
        rsec.evaluate(cubicles, easy)
    with pytest.raises(rsec.SettingsError, match="queries: at least 1"):
        rsec.evaluate(easy, easy, queries=0)
    with pytest.raises(rsec.SettingsError, match="vertices: not a whole number"):
        rsec.generate("easy", vertices=-1)
    with pytest.raises(rsec.SettingsError, match="stretch: renamed repair_stretch"):
        rsec.repair(easy, easy, stretch=1.2)
    with pytest.raises(rsec.SettingsError, match="planner: renamed generator"):
        rsec.generate("easy", vertices=10, planner="ompl-prmstar")
    with pytest.raises(rsec.SettingsError, match=r"drift: 5.0 is outside \(0, 1\]"):
        rsec.sparsify(easy, drift=5)


def test_from_arrays_checks_every_state_and_motion():
    ends = np.array([[-200, -150, 50, 0, 0, 0, 1.0], [200, 150, -60, 0, 0, 0, 1.0]])  # cubicles' start and goal
    inside = np.array([[0, 0, 0, 0, 0, 0, 1.0]])  # in the middle of a wall
    with pytest.raises(rsec.InputError, match="vertex 0 is in collision"):
        rsec.from_arrays("cubicles", inside, np.zeros((0, 2)))
    with pytest.raises(rsec.InputError, match=r"the motion of edge \(0, 1\) is in collision"):
        rsec.from_arrays("cubicles", ends, np.array([[0, 1]]))
    kept = rsec.from_arrays("cubicles", np.vstack([ends, inside]), np.array([[0, 1], [1, 2]]), drop_invalid=True)
    assert (kept.vertex_count, kept.edge_count) == (2, 0)


def test_plan_says_why_it_found_no_path():
    cubicles = rsec.generate("cubicles", vertices=60, seed=1)
    with pytest.warns(RuntimeWarning, match=r"the start is in collision \(robot - world\)"):
        assert rsec.plan(cubicles, start=np.array([0, 0, 0, 0, 0, 0, 1.0])) is None
    with pytest.warns(RuntimeWarning, match="no path"):
        assert rsec.plan(rsec.from_arrays("cubicles", cubicles.states[:2], np.zeros((0, 2)))) is None


def test_the_thread_count_leaves_the_roadmap_as_it_is():
    rsec.set_threads(1)
    one = rsec.generate("easy", vertices=80, seed=3)
    rsec.set_threads(2)
    two = rsec.generate("easy", vertices=80, seed=3)
    assert np.array_equal(one.states, two.states) and np.array_equal(one.edges, two.edges)
    with pytest.raises(rsec.SettingsError, match="threads: at least 1"):
        rsec.set_threads(0)


def test_evaluate_under_each_query_protocol():
    prm = rsec.generate("easy", vertices=200, seed=1)
    sparse = rsec.sparsify(prm, drift=0.1)
    for protocol in ("joined", "graph", "vertices"):
        report = rsec.evaluate(prm, sparse, queries=20, connectivity=20, protocol=protocol)
        assert report["protocol"] == protocol and report["comparison"]["common_answered"] > 0
    with pytest.raises(rsec.SettingsError, match="protocol"):
        rsec.evaluate(prm, sparse, protocol="nearest")


def test_a_roadmap_in_another_scene(tmp_path):
    # cubicles with a box in the middle, as a .cfg of its own
    data = os.path.join(os.path.dirname(__file__), "..", "..", "data", "scenarios")
    with open(os.path.join(data, "cubicles_env.obj")) as f:
        env = f.read()
    corners = [(x, y, z) for x in (-40, 40) for y in (-40, 40) for z in (-60, 60)]
    faces = [(1, 2, 4), (1, 4, 3), (5, 7, 8), (5, 8, 6), (1, 5, 6), (1, 6, 2), (3, 4, 8), (3, 8, 7), (1, 3, 7),
             (1, 7, 5), (2, 6, 8), (2, 8, 4)]
    env += "".join("v %d %d %d\n" % c for c in corners) + "".join("f %d %d %d\n" % tuple(448 + i for i in t) for t in faces)
    (tmp_path / "box_env.obj").write_text(env)
    with open(os.path.join(data, "cubicles.cfg")) as f:
        cfg = f.read().replace("robot=cubicles_robot.obj", "robot=" + os.path.abspath(os.path.join(data, "cubicles_robot.obj")))
    (tmp_path / "box.cfg").write_text(cfg.replace("world=cubicles_env.obj", "world=box_env.obj"))
    box = str(tmp_path / "box.cfg")

    prm = rsec.generate("cubicles", vertices=400, seed=2)
    same = rsec.revalidate(prm, "cubicles")
    assert np.array_equal(same.states, prm.states) and np.array_equal(same.edges, prm.edges)
    changed = rsec.revalidate(prm, box)
    lost = changed.parameters["revalidation"]
    assert changed.generator == "revalidate" and lost["lost_edges"] > 0
    assert changed.vertex_count == prm.vertex_count - lost["lost_vertices"]
    start, goal = np.array([-200, -150, 50, 0, 0, 0, 1.0]), np.array([200, 150, -60, 0, 0, 0, 1.0])
    lazy = rsec.plan(prm, start=start, goal=goal, scenario=box, lazy=True)
    assert lazy is not None and np.array_equal(lazy, rsec.plan(changed, start=start, goal=goal))
    with pytest.raises(rsec.SettingsError, match="lazy=True"):
        rsec.plan(prm, scenario=box)
    with pytest.raises(rsec.SettingsError, match="a robot's"):
        rsec.revalidate(prm, "panda_shelf")
