import shutil
from pathlib import Path

import pytest

from headneck_cli import paths


@pytest.fixture
def spec_copy(tmp_path: Path) -> Path:
    """A writable copy of the shipped spec folder."""
    dst = tmp_path / "spec"
    shutil.copytree(paths.DEFAULT_SPEC_DIR, dst)
    return dst
