"""Shared fixtures: the repository, its shipped scenarios, and the command line to compare with."""

import os
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[3]
SCENARIOS = sorted((REPO / "scenarios").glob("*.toml"))


@pytest.fixture(scope="session")
def cli() -> Path:
    """The `railnoise` binary of this checkout (RAILNOISE_CLI, else target/release), built if
    it is not there yet."""
    binary = Path(os.environ.get("RAILNOISE_CLI", REPO / "target" / "release" / "railnoise"))
    if not binary.exists():
        subprocess.run(
            ["cargo", "build", "--release", "-p", "railnoise-cli"], cwd=REPO, check=True
        )
    return binary


@pytest.fixture
def run_cli(cli, tmp_path):
    """Runs one command of the command line; returns (exit code, stderr, output directory)."""

    calls = iter(range(1_000_000))

    def run(*args: str):
        out = tmp_path / f"out-{next(calls)}"
        done = subprocess.run(
            [str(cli), *args, "--out", str(out)], cwd=REPO, capture_output=True, text=True
        )
        return done.returncode, done.stderr, out

    return run
