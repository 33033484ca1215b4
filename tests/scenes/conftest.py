"""Shared fixtures for the scene tests."""

from pathlib import Path

import pytest


@pytest.fixture
def write_xml(tmp_path):
    """Write an XML text into tmp_path and return its path."""

    def write(text: str, name: str = "scene.xml") -> Path:
        path = tmp_path / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text, encoding="utf-8")
        return path

    return write
