"""The README shows the bundled files as they are."""

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_yaml_listings_are_the_files():
    """A YAML listing introduced by a sentence that names `specs/NAME.yaml` and ends with "as it
    is:" is that file, character for character."""
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    found = 0
    for intro, body in re.findall(r"([^\n]*(?:\n[^\n]+)*?as it is:)\n\n```yaml\n(.*?)```", text, re.S):
        name = re.findall(r"`(specs/[\w.-]+\.yaml)`", intro)[-1]
        assert body == (ROOT / name).read_text(encoding="utf-8"), name
        found += 1
    assert found >= 2
