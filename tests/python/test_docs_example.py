"""The worked example of docs/python.md, run as a user would: its code block, from the
repository's root, in a scratch folder for the picture; it must print what the page says and
draw a non-empty PNG."""

import os
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_the_worked_example_runs(tmp_path):
    page = (ROOT / "docs" / "python.md").read_text()
    block = re.search(r"run by tests/python/test_docs_example.py -->\n```python\n(.*?)```", page,
                      re.S).group(1)
    code = block.replace('"data/', f'"{ROOT}/data/')
    out = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, capture_output=True,
                         text=True, env=dict(os.environ))
    assert out.returncode == 0, out.stderr
    assert out.stdout.startswith("Verdict.ESCAPES ")
    assert "witness valid: True" in out.stdout
    png = tmp_path / "escape.png"
    assert png.exists() and png.stat().st_size > 1000
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
