"""Adaptive binary range coder (LZMA-style carry-less-by-cache coder) as numba primitives.

Specified bit-exactly in ``docs/FORMAT.md`` ("Range coder"); ``web/src/decoder.js`` mirrors the
decoder. Probabilities are 11-bit (``P(bit = 0) = p / 2048``), start at 1024 and move by 1/32
of the distance after every coded bit.

Encoder state ``st int64[6]``: low, range, cache, cache_size, out position, overflow flag.
Decoder state ``ds int64[4]``: range, code, in position, overrun (bytes read past the end).
"""
from __future__ import annotations

import numpy as np
from numba import njit

PROB_INIT = 1024
TOP = 1 << 24
MAX_UINT_BITS = 30  # uint values coded by enc_uint are < 2**30 - 1
UINT_GROUP = 1056  # probabilities per uint context group: 32 unary + 32*32 mantissa


def new_encoder(capacity: int):
    st = np.zeros(6, np.int64)
    st[1] = 0xFFFFFFFF
    st[3] = 1
    return st, np.zeros(max(int(capacity), 64), np.uint8)


@njit(cache=True)
def _shift_low(st, buf):
    low = st[0]
    if low < 0xFF000000 or low >= 0x100000000:
        carry = low >> 32
        temp = st[2]
        while True:
            pos = st[4]
            if pos < buf.shape[0]:
                buf[pos] = (temp + carry) & 0xFF
            else:
                st[5] = 1
            st[4] = pos + 1
            temp = 0xFF
            st[3] -= 1
            if st[3] == 0:
                break
        st[2] = (low >> 24) & 0xFF
    st[3] += 1
    st[0] = (low & 0x00FFFFFF) << 8


@njit(cache=True)
def enc_bit(st, buf, pr, i, bit):
    p = np.int64(pr[i])
    rng = st[1]
    bound = (rng >> 11) * p
    if bit == 0:
        rng = bound
        pr[i] = p + ((2048 - p) >> 5)
    else:
        st[0] += bound
        rng -= bound
        pr[i] = p - (p >> 5)
    while rng < TOP:
        rng <<= 8
        _shift_low(st, buf)
    st[1] = rng


@njit(cache=True)
def enc_direct(st, buf, value, nbits):
    for k in range(nbits - 1, -1, -1):
        rng = st[1] >> 1
        if (value >> k) & 1:
            st[0] += rng
        while rng < TOP:
            rng <<= 8
            _shift_low(st, buf)
        st[1] = rng


@njit(cache=True)
def enc_flush(st, buf):
    for _ in range(5):
        _shift_low(st, buf)


@njit(cache=True)
def enc_tree(st, buf, pr, base, nbits, value):
    m = 1
    for k in range(nbits - 1, -1, -1):
        b = (value >> k) & 1
        enc_bit(st, buf, pr, base + m, b)
        m = 2 * m + b


@njit(cache=True)
def enc_uint(st, buf, pr, base, value):
    x = value + 1
    n = 0
    while (x >> (n + 1)) != 0:
        n += 1
    for k in range(n):
        enc_bit(st, buf, pr, base + k, 1)
    if n < MAX_UINT_BITS:
        enc_bit(st, buf, pr, base + n, 0)
    for k in range(n - 1, -1, -1):
        enc_bit(st, buf, pr, base + 32 + n * 32 + k, (x >> k) & 1)


@njit(cache=True)
def enc_sint(st, buf, pr, base, value):
    if value >= 0:
        enc_uint(st, buf, pr, base, 2 * value)
    else:
        enc_uint(st, buf, pr, base, -2 * value - 1)


# ---------------------------------------------------------------- decoder

@njit(cache=True)
def dec_init(ds, buf, start):
    """Returns False when the first byte is not 0 (every stream starts with a 0 byte)."""
    ds[0] = 0xFFFFFFFF
    ds[1] = 0
    ds[2] = start
    ds[3] = 0
    first = _next_byte(ds, buf)
    for _ in range(4):
        ds[1] = ((ds[1] << 8) | _next_byte(ds, buf)) & 0xFFFFFFFF
    return first == 0


@njit(cache=True)
def _next_byte(ds, buf):
    pos = ds[2]
    ds[2] = pos + 1
    if pos < buf.shape[0]:
        return np.int64(buf[pos])
    ds[3] += 1
    return np.int64(0)


@njit(cache=True)
def dec_bit(ds, buf, pr, i):
    p = np.int64(pr[i])
    rng = ds[0]
    code = ds[1]
    bound = (rng >> 11) * p
    if code < bound:
        rng = bound
        pr[i] = p + ((2048 - p) >> 5)
        bit = 0
    else:
        code -= bound
        rng -= bound
        pr[i] = p - (p >> 5)
        bit = 1
    while rng < TOP:
        rng <<= 8
        code = ((code << 8) | _next_byte(ds, buf)) & 0xFFFFFFFF
    ds[0] = rng
    ds[1] = code
    return bit


@njit(cache=True)
def dec_direct(ds, buf, nbits):
    v = 0
    for _ in range(nbits):
        rng = ds[0] >> 1
        code = ds[1]
        b = 0
        if code >= rng:
            code -= rng
            b = 1
        while rng < TOP:
            rng <<= 8
            code = ((code << 8) | _next_byte(ds, buf)) & 0xFFFFFFFF
        ds[0] = rng
        ds[1] = code
        v = 2 * v + b
    return v


@njit(cache=True)
def dec_tree(ds, buf, pr, base, nbits):
    m = 1
    for _ in range(nbits):
        m = 2 * m + dec_bit(ds, buf, pr, base + m)
    return m - (1 << nbits)


@njit(cache=True)
def dec_uint(ds, buf, pr, base):
    n = 0
    while n < MAX_UINT_BITS and dec_bit(ds, buf, pr, base + n) == 1:
        n += 1
    x = 1
    for k in range(n - 1, -1, -1):
        x = 2 * x + dec_bit(ds, buf, pr, base + 32 + n * 32 + k)
    return x - 1


@njit(cache=True)
def dec_sint(ds, buf, pr, base):
    z = dec_uint(ds, buf, pr, base)
    if z & 1:
        return -(z + 1) // 2
    return z // 2
