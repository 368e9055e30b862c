"""Shared fixtures of the Python package's tests (ctest runs each file: tests/python/CMakeLists.txt
sets PYTHONPATH to the build's package, OWCOMM_CLI to the build's owcomm, OWCOMM_SOURCE_DIR)."""

import os

import pytest

import owcomm


@pytest.fixture(scope="session")
def source_dir():
    return os.environ["OWCOMM_SOURCE_DIR"]


@pytest.fixture(scope="session")
def cli():
    return os.environ["OWCOMM_CLI"]


@pytest.fixture(scope="session")
def humanoid_urdf():
    return os.path.join(owcomm.data_dir(), "models", "owcomm_humanoid.urdf")


@pytest.fixture(scope="session")
def humanoid(humanoid_urdf):
    return owcomm.load_urdf(humanoid_urdf)
