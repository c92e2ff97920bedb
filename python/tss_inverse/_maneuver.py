"""A maneuver as the compiled core takes it: YAML text, a label for messages, a directory
for the file's relative paths, and overrides as (dotted key, YAML value) pairs."""

from __future__ import annotations

import json
import os
from dataclasses import dataclass
from typing import Any, Mapping, Union

import yaml

ManeuverSource = Union[str, "os.PathLike[str]", Mapping[str, Any]]

# Errors about a maneuver given as a dict name this instead of a file.
DICT_LABEL = "<maneuver dict>"


@dataclass(frozen=True)
class ManeuverText:
    text: str
    label: str
    base_directory: str

    @classmethod
    def of(cls, maneuver: ManeuverSource) -> "ManeuverText":
        """Reads a maneuver YAML path, or writes a dict of the same shape as YAML."""
        if isinstance(maneuver, Mapping):
            text = yaml.safe_dump(_plain(maneuver), sort_keys=False)
            return cls(text, DICT_LABEL, os.getcwd())
        path = os.fspath(maneuver)
        try:
            with open(path, encoding="utf-8") as f:
                text = f.read()
        except OSError as e:
            raise ValueError(f"error: {path}:0: cannot read maneuver file: {e.strerror}") from None
        return cls(text, path, os.path.dirname(path))


def _plain(value: Any) -> Any:
    """Mappings and sequences of the standard types, so that YAML writes them plainly."""
    if isinstance(value, Mapping):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if hasattr(value, "item"):  # numpy scalars
        return value.item()
    return value


def override_pairs(overrides: Mapping[str, Any]) -> list[tuple[str, str]]:
    """Dotted keys and their values as YAML text (JSON is YAML, and it quotes strings)."""
    pairs = []
    for key, value in overrides.items():
        if not isinstance(key, str):
            raise ValueError(f"override key {key!r}: keys are dotted strings, e.g. 'trajectory.height'")
        try:
            pairs.append((key, json.dumps(_plain(value))))
        except (TypeError, ValueError) as e:
            raise ValueError(f"override {key}: the value cannot be written as YAML ({e})") from None
    return pairs
