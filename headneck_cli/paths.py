"""Where the shipped data live (the project is installed editable from its checkout)."""

from __future__ import annotations

import os
from pathlib import Path

PROJECT_ROOT = Path(os.environ.get("HEADNECK_HOME", Path(__file__).resolve().parents[1]))
MODEL_SPECS = PROJECT_ROOT / "model_specs"
DEFAULT_SPEC_DIR = MODEL_SPECS / "default"
REFERENCE_DATA = PROJECT_ROOT / "reference_data"
CITATIONS_FILE = PROJECT_ROOT / "citations.yaml"
DEFAULT_RESULTS_DIR = PROJECT_ROOT / "reports" / "latest"
