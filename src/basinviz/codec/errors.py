"""Codec error type, and the messages of the kernels' error codes."""
from __future__ import annotations


class CodecError(ValueError):
    """A message is truncated, corrupt, of an unknown type/version, or cannot be encoded."""


#: codes returned by the encoder / decoder kernels (they never raise inside numba) → messages
ERRORS = {
    1: "range-coded stream does not start with a 0 byte",
    2: "more cells in the removed-cell tree than the header declares",
    3: "more cells in the added-cell tree than the header declares",
    4: "palette is not strictly increasing or leaves the int16 range",
    5: "palette index out of range",
    6: "corner label index out of range",
    7: "implied (table) cell without two labels or without tables",
    8: "more triangles than the header declares",
    9: "vertex index out of range",
    10: "too many vertices in one cell",
    11: "invalid line id",
    12: "invalid segment selector",
    13: "vertex offset outside its line",
    14: "vertex outside the domain",
    15: "triangle label index out of range",
    16: "patch id out of range or not increasing",
    17: "patch vertex back-reference out of range",
    18: "stream overrun (truncated or corrupt payload)",
    19: "cell count does not match the header",
    20: "triangle count does not match the header",
    21: "patch counts do not match the header",
    22: "invalid cell kind",
    23: "cell level deeper than max_level",
    24: "fan centre without line vertices",
    25: "invalid transition pattern (implied transition cell)",
    # encoder-side
    101: "encoder buffer overflow",
    106: "(internal) vertex positions are not consistent across cells",
    107: "(internal) corner labels are not consistent across cells",
    108: "(internal) an implied-present optional sample is absent",
    109: "(internal) removed cells cannot be coded against the live cells",
    102: "cell set is not an antichain (a cell and its descendant / a duplicate id)",
    103: "a cell has more than 256 distinct vertices",
    104: "value too large to encode",
    105: "label not in palette",
}
