"""Message framing (docs/FORMAT.md §1): magic, version, type, varint length, body, CRC-32."""
from __future__ import annotations

import zlib

from .errors import CodecError

MAGIC = b"BV"
VERSION = 2
T_TABLES, T_CATALOG, T_CHANGES = 1, 2, 3
TYPE_NAMES = {T_TABLES: "tables", T_CATALOG: "catalog", T_CHANGES: "changes"}
MAX_BODY = (1 << 32) - 1


def put_varint(out: bytearray, v: int) -> None:
    if v < 0 or v > 0xFFFFFFFFFFFF:
        raise CodecError(f"varint out of range: {v}")
    while True:
        b = v & 0x7F
        v >>= 7
        if v:
            out.append(b | 0x80)
        else:
            out.append(b)
            return


def get_varint(buf, pos: int, end: int, what: str) -> tuple[int, int]:
    v = 0
    for k in range(7):
        if pos >= end:
            raise CodecError(f"truncated message: {what} runs past the end")
        b = buf[pos]
        pos += 1
        v |= (b & 0x7F) << (7 * k)
        if not b & 0x80:
            return v, pos
    raise CodecError(f"corrupt message: {what} varint longer than 7 bytes")


def frame(mtype: int, body: bytes) -> bytes:
    out = bytearray(MAGIC)
    out.append(VERSION)
    out.append(mtype)
    put_varint(out, len(body))
    out += body
    out += zlib.crc32(out).to_bytes(4, "little")
    return bytes(out)


def unframe(message) -> tuple[int, memoryview]:
    """Validate framing; returns (type, body view)."""
    if not isinstance(message, (bytes, bytearray, memoryview)):
        raise CodecError(f"message must be bytes, got {type(message).__name__}")
    mv = memoryview(message).cast("B") if isinstance(message, memoryview) else memoryview(message)
    n = len(mv)
    if n < 2 or bytes(mv[:2]) != MAGIC:
        raise CodecError("not a basinviz message (bad magic; expected b'BV')")
    if n < 4:
        raise CodecError("truncated message: header shorter than 4 bytes")
    if mv[2] != VERSION:
        raise CodecError(f"unsupported format version {mv[2]} (this decoder reads version {VERSION})")
    mtype = mv[3]
    if mtype not in TYPE_NAMES:
        raise CodecError(f"unknown message type {mtype}")
    length, pos = get_varint(mv, 4, n, "body length")
    if pos + length + 4 > n:
        raise CodecError(f"truncated message: {TYPE_NAMES[mtype]} body needs {pos + length + 4} bytes, got {n}")
    if pos + length + 4 < n:
        raise CodecError(f"corrupt message: {n - pos - length - 4} trailing bytes after the checksum")
    crc = int.from_bytes(mv[pos + length:pos + length + 4], "little")
    if zlib.crc32(mv[:pos + length]) != crc:
        raise CodecError(f"corrupt message: CRC-32 mismatch in {TYPE_NAMES[mtype]} message")
    return mtype, mv[pos:pos + length]
