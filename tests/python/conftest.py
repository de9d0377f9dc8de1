"""Session-wide fixtures: the objects many test files need, built once per run. Tasks and
results are immutable, so sharing them between tests cannot couple the tests."""

import pytest

import timejerk as tj


@pytest.fixture(scope="session")
def paper() -> tj.Task:
    """Task.paper(): the UR10 glue bead of the README (IK of 101 waypoints, built once)."""
    return tj.Task.paper()


@pytest.fixture(scope="session")
def paper_uniform(paper) -> tj.Result:
    """optimize(Task.paper(), "uniform"): the baseline every swarm result is compared with."""
    return tj.optimize(paper, "uniform")
