"""SFGM Studio's simulator for Python.

GuideEnv: one guided episode with the Gymnasium API (the learner picks the 12 Table II levels of
every decision). VectorEnv: n episodes stepped together on C++ threads. evaluate/train: the
`sfgm evaluate` / `sfgm train` commands. `python3 -m sfgm.sweep`: those on a Dask cluster.
docs/PYTHON.md describes all of it.
"""
import os as _os


def _find_beside(*relative):
    """The first existing path of `relative` (each relative to this package's folder)."""
    here = _os.path.dirname(_os.path.abspath(__file__))
    for r in relative:
        path = _os.path.normpath(_os.path.join(here, r))
        if _os.path.exists(path):
            return path
    return None


# The CMA-ES/GA tuning module and the shipped data sit beside the binaries, which the core finds
# relative to the running program: under Python that is python3, so name them here. In a build
# tree the package is build/python/sfgm; installed, PREFIX/lib/python3/dist-packages/sfgm.
_tuning = _find_beside("../../lib/sfgm/libsfgm_pagmo_tuning.so", "../../../sfgm/libsfgm_pagmo_tuning.so")
if _tuning and not _os.environ.get("SFGM_TUNING_MODULE"):
    _os.environ["SFGM_TUNING_MODULE"] = _tuning
_data = _find_beside("../../../../share/sfgm/scenarios")
_data = _os.path.dirname(_data) if _data else None
if _data and not _os.environ.get("SFGM_DATA_DIR"):
    _os.environ["SFGM_DATA_DIR"] = _data

from ._sfgm import FileError, LEVEL_COUNT, STATE_COUNT, STATUS_NAMES, mid_levels, parameter_names  # noqa: E402
from .spaces import Box, Dict  # noqa: E402
from .env import GuideEnv, gymnasium_env  # noqa: E402
from .vector import VectorEnv  # noqa: E402
from .cli import evaluate, train, Result  # noqa: E402

ScenarioError = FileError

__all__ = ["GuideEnv", "VectorEnv", "evaluate", "train", "Result", "Box", "Dict", "FileError", "ScenarioError",
           "mid_levels", "parameter_names", "gymnasium_env", "LEVEL_COUNT", "STATE_COUNT", "STATUS_NAMES"]
