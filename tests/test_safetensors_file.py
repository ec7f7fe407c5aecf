"""Our safetensors reader: arrays mapped from the file match what was written; damaged files are named errors."""

import json
import struct

import numpy as np
import pytest

from tidyplan.errors import InputError
from tidyplan.preferences.experts.safetensors_file import read_safetensors


def write(path, tensors, header_extra=None):
    header, blobs, offset = {"__metadata__": {"format": "np"}}, [], 0
    for name, a in tensors.items():
        data = np.ascontiguousarray(a).astype(a.dtype.newbyteorder("<")).tobytes()
        code = {"float32": "F32", "int64": "I64", "float16": "F16"}[a.dtype.name]
        header[name] = {"dtype": code, "shape": list(a.shape), "data_offsets": [offset, offset + len(data)]}
        blobs.append(data)
        offset += len(data)
    header.update(header_extra or {})
    text = json.dumps(header).encode()
    path.write_bytes(struct.pack("<Q", len(text)) + text + b"".join(blobs))


def test_round_trip_without_copying(tmp_path):
    tensors = {"w": np.arange(12, dtype=np.float32).reshape(3, 4), "ids": np.array([[1, 2, 3]], dtype=np.int64),
               "half": np.ones(5, dtype=np.float16), "empty": np.zeros((0, 4), dtype=np.float32)}
    write(tmp_path / "m.safetensors", tensors)
    got = read_safetensors(tmp_path / "m.safetensors")
    assert set(got) == set(tensors)
    for name, a in tensors.items():
        assert got[name].dtype == a.dtype and np.array_equal(got[name], a)
    assert not got["w"].flags.writeable and not got["w"].flags.owndata  # a view of the mapped file


@pytest.mark.parametrize("damage", ["empty", "short", "huge header", "not json", "overrun", "wrong size", "dtype"])
def test_a_damaged_file_is_a_named_error(tmp_path, damage):
    path = tmp_path / "m.safetensors"
    write(path, {"w": np.zeros((2, 2), dtype=np.float32)})
    raw = path.read_bytes()
    if damage == "empty":
        path.write_bytes(b"")
    elif damage == "short":
        path.write_bytes(raw[:5])
    elif damage == "huge header":
        path.write_bytes(struct.pack("<Q", 1 << 40) + raw[8:])
    elif damage == "not json":
        path.write_bytes(raw[:8] + b"\xff" * (len(raw) - 8))
    elif damage == "overrun":
        write(path, {"w": np.zeros((2, 2), dtype=np.float32)}, {"v": {"dtype": "F32", "shape": [4], "data_offsets": [16, 32]}})
    elif damage == "wrong size":
        write(path, {"w": np.zeros((2, 2), dtype=np.float32)}, {"v": {"dtype": "F32", "shape": [3], "data_offsets": [0, 16]}})
    else:
        write(path, {"w": np.zeros((2, 2), dtype=np.float32)}, {"v": {"dtype": "C64", "shape": [1], "data_offsets": [0, 8]}})
    with pytest.raises(InputError) as err:
        read_safetensors(path)
    assert str(path) in str(err.value)
