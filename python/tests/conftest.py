"""Shared data of the geotraj tests: the paper's move and the repository's robot files."""

from pathlib import Path

import pytest

import geotraj

REPO = Path(__file__).resolve().parents[2]
ROBOTS = REPO / "crates" / "geotraj" / "tests" / "data" / "robots"

# The paper's move (Table 3 at t = 0 and t = 5 s), as `geotraj::paper::TABLE3_*`.
PAPER_START = [-1.73173, -0.43816, -1.93838, 0.06514, -0.53183, -0.65825]
PAPER_GOAL = [-1.33122, -0.38488, -1.89743, 0.05567, -0.52889, -0.55279]


@pytest.fixture(scope="session")
def rs06l():
    return geotraj.Robot.builtin("rs06l")
