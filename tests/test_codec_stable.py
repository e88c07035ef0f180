"""The wire format is stable: the committed cross-language vectors (tests/js/vectors, written by
tests/js/make_vectors.py) decode to change sets that the encoder turns back into exactly the
committed bytes — standalone messages and continuing streams (flags CONTINUE / LIVE), table-implied,
implied-transition and explicit cells. A changed byte in the encoder or decoder kernels fails here
(the JS decoder is held to the same messages by tests/js/decoder.test.mjs)."""
from __future__ import annotations

from pathlib import Path

import pytest

from basinviz import codec
from basinviz.codec.changes_codec import FLAG_CONTINUE, FLAG_TABLES, DecodedChanges, StreamState

VECTORS = Path(__file__).resolve().parent / "js" / "vectors"
STANDALONE = ("spheres", "random", "fallback")
STREAMS = ("torusStream", "game3dC20Stream")


def _messages(name):
    files = sorted(VECTORS.glob(f"{name}.*.msg"))
    assert files, f"no committed vectors {name}.*.msg in {VECTORS}"
    return [f.read_bytes() for f in files]


def _flags(msg) -> int:
    """The flags byte of a changes message (after the framing's length varint and the type byte)."""
    from basinviz.codec.framing import get_varint

    _, body = get_varint(msg, 4, len(msg), "length")
    return msg[body + 1]


@pytest.mark.parametrize("name", STANDALONE)
def test_committed_messages_reencode_byte_for_byte(name):
    msgs = _messages(name)
    n = 0
    for i, msg in enumerate(msgs):
        d = codec.decode(msg)
        if not isinstance(d, DecodedChanges):
            if isinstance(d, codec.Tables):
                assert codec.encode_tables() == msg, f"{name}.{i:03d}: tables message differs"
            continue
        implied = bool(_flags(msg) & FLAG_TABLES)
        assert codec.encode_changes(d, implied=implied) == msg, f"{name}.{i:03d}: re-encoded bytes differ"
        n += 1
    assert n >= 2


@pytest.mark.parametrize("name", STREAMS)
def test_committed_streams_reencode_byte_for_byte(name):
    state = StreamState()
    enc = codec.ChangesEncoder()
    n = 0
    for i, msg in enumerate(_messages(name)):
        d = codec.decode(msg, state=state)
        if not isinstance(d, DecodedChanges):
            continue
        if n:
            assert _flags(msg) & FLAG_CONTINUE, f"{name}.{i:03d} does not continue the stream"
        assert enc.encode(d) == msg, f"{name}.{i:03d}: re-encoded stream message differs"
        n += 1
    assert n >= 5
