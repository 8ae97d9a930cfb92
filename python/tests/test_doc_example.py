# The example of docs/python.md, also shown in the README, runs as printed.
import re

from conftest import SOURCE


def example(path):
    blocks = re.findall(r"```python\n(.*?)```", (SOURCE / path).read_text(), re.DOTALL)
    assert blocks, f"{path} has no python example"
    return blocks[0]


def test_the_readme_shows_the_docs_example():
    assert example("README.md") == example("docs/python.md")


def test_the_docs_example_runs():
    exec(compile(example("docs/python.md"), "docs/python.md", "exec"), {})
