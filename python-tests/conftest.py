"""Fixtures locating the FMUs under test: $FMU_DIR, else <target>/fmu where fmu-build writes
them (`cargo run --release -p fmu-build -- all`), <target> being $CARGO_TARGET_DIR or
<repo>/target."""

import os
import pathlib

import pytest

REPO = pathlib.Path(__file__).resolve().parent.parent
BUILD_HINT = "build them with: cargo run --release -p fmu-build -- all"


def fmu_dir() -> pathlib.Path:
    if os.environ.get("FMU_DIR"):
        return pathlib.Path(os.environ["FMU_DIR"])
    return REPO / os.environ.get("CARGO_TARGET_DIR", "target") / "fmu"


def fmu_paths() -> list[pathlib.Path]:
    return sorted(fmu_dir().glob("*.fmu"))


def pytest_generate_tests(metafunc):
    """Tests taking `fmu_path` run once per FMU found."""
    if "fmu_path" in metafunc.fixturenames:
        paths = fmu_paths()
        if not paths:
            raise pytest.UsageError(f"no FMUs (*.fmu) in {fmu_dir()}; {BUILD_HINT}")
        metafunc.parametrize("fmu_path", paths, ids=[p.stem for p in paths])


def named_fmu(name: str) -> pathlib.Path:
    path = fmu_dir() / f"{name}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} not found; {BUILD_HINT}")
    return path


@pytest.fixture(scope="session")
def inertia_fmu() -> pathlib.Path:
    return named_fmu("Inertia")


@pytest.fixture(scope="session")
def shaft_fmu() -> pathlib.Path:
    return named_fmu("Shaft")
