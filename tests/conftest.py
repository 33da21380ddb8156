import os

import pytest

os.environ.setdefault("MUJOCO_GL", "egl")


@pytest.fixture(scope="session")
def suite_dir(tmp_path_factory):
    """The public suite, rendered once per test session."""
    from sim.suite import build_suite
    out = tmp_path_factory.mktemp("suite")
    build_suite(out, seed=0)
    return out
