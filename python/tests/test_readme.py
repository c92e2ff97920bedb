"""The README's Python example runs as printed (from a directory where data/ is the
repository's), and writes what it says it writes."""

import os
import re

from conftest import ROOT


def test_readme_python_example_runs(tmp_path, monkeypatch, capsys):
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    match = re.search(r"<!-- readme-python-example[^>]*-->\s*```python\n(.*?)```", readme, re.S)
    assert match, "README: the marked Python example is missing"
    os.symlink(ROOT / "data", tmp_path / "data")
    monkeypatch.chdir(tmp_path)
    exec(compile(match.group(1), "README.md", "exec"), {})
    printed = capsys.readouterr().out.splitlines()
    assert printed[0].startswith("True ok 0.1")
    assert printed[1].startswith("saturated delta_C ")
    assert (tmp_path / "hop.csv").stat().st_size > 0
    assert (tmp_path / "figures" / "hurdle_hop_controls.png").exists()
