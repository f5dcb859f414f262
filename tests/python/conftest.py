"""Shared fixtures of the Python tests: the built sfgm CLI, the source tree's scenarios."""
import os
import subprocess

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def scenario(name):
    return os.path.join(ROOT, "scenarios", name)


@pytest.fixture(scope="module")
def sfgm_bin():
    path = os.environ.get("SFGM_BIN", os.path.join(ROOT, "build", "bin", "sfgm"))
    assert os.path.exists(path), "the sfgm CLI is built: " + path
    return path


def run_cli(sfgm_bin, *args, cwd=None):
    done = subprocess.run([sfgm_bin, *args], capture_output=True, text=True, cwd=cwd)
    assert done.returncode == 0, done.stderr
    return done.stdout
