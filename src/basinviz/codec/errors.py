"""Codec error type."""
from __future__ import annotations


class CodecError(ValueError):
    """A message is truncated, corrupt, of an unknown type/version, or cannot be encoded."""
