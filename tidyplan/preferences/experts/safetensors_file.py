"""Read a .safetensors file as numpy arrays mapped from the file: nothing is copied until it is used."""

from __future__ import annotations

import json
import mmap
from pathlib import Path

import numpy as np

from tidyplan.errors import InputError

# the format: an 8-byte little-endian header length, a JSON header {name: {dtype, shape,
# data_offsets: [begin, end]}, "__metadata__": {...}}, then the tensors' bytes, offsets counted from there
DTYPES = {"F64": "<f8", "F32": "<f4", "F16": "<f2", "I64": "<i8", "I32": "<i4", "I16": "<i2", "I8": "i1",
          "U8": "u1", "BOOL": "?"}
MAX_HEADER = 100_000_000  # the format's own cap


def read_safetensors(path: str | Path) -> dict[str, np.ndarray]:
    """{name: read-only array} for every tensor in the file, mapped (mmap) rather than read.

    Raises InputError naming the file when it is not a well-formed safetensors file.
    """
    path = Path(path)
    with open(path, "rb") as fh:
        try:
            data = mmap.mmap(fh.fileno(), 0, access=mmap.ACCESS_READ)
        except ValueError:  # an empty file cannot be mapped
            raise InputError("not a safetensors file (empty)", path=str(path)) from None
    size = int.from_bytes(data[:8], "little") if len(data) >= 8 else -1
    if not 0 < size <= min(MAX_HEADER, len(data) - 8):
        raise InputError("not a safetensors file (bad header length)", path=str(path))
    try:
        header = json.loads(bytes(data[8:8 + size]))
    except (UnicodeDecodeError, json.JSONDecodeError) as exc:
        raise InputError(f"not a safetensors file (header: {exc})", path=str(path)) from None
    start, out = 8 + size, {}
    for name, info in header.items():
        if name == "__metadata__":
            continue
        try:
            dtype = np.dtype(DTYPES[info["dtype"]])
            shape = tuple(int(d) for d in info["shape"])
            begin, end = (int(x) for x in info["data_offsets"])
        except (KeyError, TypeError, ValueError):
            raise InputError(f"tensor {name!r}: unreadable entry {info!r}", path=str(path)) from None
        count = int(np.prod(shape, dtype=np.int64))
        if not 0 <= begin <= end <= len(data) - start or end - begin != count * dtype.itemsize:
            raise InputError(f"tensor {name!r}: its bytes {begin}..{end} do not hold {shape} {info['dtype']}",
                             path=str(path))
        out[name] = np.frombuffer(data, dtype=dtype, count=count, offset=start + begin).reshape(shape)
    return out
