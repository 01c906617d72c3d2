"""The README's Python example runs as printed."""

import re

from conftest import REPO


def test_readme_python_example_runs(capsys):
    text = (REPO / "README.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, flags=re.S)
    assert blocks, "the README has a Python example"
    exec(compile(blocks[0], "README.md", "exec"), {})
    shape_line, deviation_line = capsys.readouterr().out.splitlines()
    assert shape_line == "(5001, 6) (5001, 3)"
    assert float(deviation_line) < 1e-9
