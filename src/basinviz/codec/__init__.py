"""Compact lossless wire format for the progressive surface (§3.3, §5); spec: ``docs/FORMAT.md``.

Public face::

    encode_tables(data=None) -> bytes          # once per connection (generated MC tables)
    encode_catalog(catalog, *, extra=None) -> bytes
    encode_changes(change_set, *, max_level=None, tables=None, implied=True, state=None) -> bytes
    ChangesEncoder(max_level=N).encode(change_set) -> bytes   # one per connection: models continue
    decode(message, *, tables=None) -> Tables | dict | DecodedChanges
    ClientModel().feed(message); .arrays()     # what the browser holds, for tests/tools

The JavaScript decoder ``basinviz/web/src/decoder.js`` decodes the same messages bit-exactly.
"""
from .catalog_codec import encode_catalog
from .changes_codec import ChangesEncoder, DecodedChanges, StreamState, encode_changes
from .client import ClientModel, decode
from .errors import CodecError
from .framing import T_CATALOG, T_CHANGES, T_TABLES, VERSION
from .tables_codec import Tables, default_tables, encode_tables

__all__ = ["ChangesEncoder", "StreamState", "encode_tables", "encode_catalog", "encode_changes", "decode", "ClientModel", "DecodedChanges",
           "Tables", "default_tables", "CodecError", "VERSION", "T_TABLES", "T_CATALOG", "T_CHANGES"]
