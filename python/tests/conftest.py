import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
BINARY = os.environ.get("NEUROLOOP_BINARY", str(ROOT / "build" / "neuroloop"))


def run_cli(*args):
    """Runs the neuroloop command line; returns the completed process (stdout, stderr, returncode)."""
    return subprocess.run([BINARY, *map(str, args)], capture_output=True, text=True, cwd=ROOT)


@pytest.fixture
def scene():
    return lambda name: str(ROOT / "scenes" / f"{name}.yaml")
