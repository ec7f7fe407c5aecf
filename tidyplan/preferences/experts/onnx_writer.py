"""A minimal writer of ONNX model files (the protobuf wire format of onnx.proto) for graphs built in code."""

from __future__ import annotations

import struct

import numpy as np

# onnx.proto field numbers (proto2) of the messages written here, and the enum values used.
_FLOAT, _INT64 = 1, 7                      # TensorProto.DataType
_ELEM = {np.dtype(np.float32): _FLOAT, np.dtype(np.int64): _INT64}
_ATTR_FLOAT, _ATTR_INT, _ATTR_INTS = 1, 2, 7  # AttributeProto.AttributeType
IR_VERSION = 8                             # ONNX 1.10+, opsets up to 17 and beyond


# A message is built as a list of chunks (bytes, or a memoryview of an array's data) and joined once
# at the end: the weights (tens of MB) are then copied once, not once for every level of nesting.
Chunks = list


def _varint(n: int) -> bytes:
    n &= (1 << 64) - 1  # negative int64s are written as their two's complement, ten bytes
    out = bytearray()
    while True:
        byte, n = n & 0x7F, n >> 7
        if n:
            out.append(byte | 0x80)
        else:
            out.append(byte)
            return bytes(out)


def _key(field: int, wire: int) -> bytes:
    return _varint(field << 3 | wire)


def _int(field: int, n: int) -> Chunks:
    return [_key(field, 0) + _varint(int(n))]


def _message(field: int, chunks: Chunks) -> Chunks:
    """A length-delimited field (string, bytes or nested message) holding `chunks`."""
    return [_key(field, 2) + _varint(sum(len(c) for c in chunks)), *chunks]


def _str(field: int, s: str) -> Chunks:
    return _message(field, [s.encode()])


def _float(field: int, x: float) -> Chunks:
    return [_key(field, 5) + struct.pack("<f", x)]


def tensor(name: str, array: np.ndarray) -> Chunks:
    """A TensorProto holding `array` (float32 or int64) as little-endian raw data."""
    array = np.asarray(array)
    if array.dtype not in _ELEM:
        raise TypeError(f"tensor {name}: dtype {array.dtype} is not written (float32, int64 only)")
    data = np.ascontiguousarray(array, dtype=array.dtype.newbyteorder("<"))
    head = [c for d in array.shape for c in _int(1, d)] + _int(2, _ELEM[array.dtype]) + _str(8, name)
    return head + _message(9, [memoryview(data).cast("B")])


def external_tensor(name: str, array: np.ndarray) -> Chunks:
    """A TensorProto for `array`'s dtype and shape whose data lives outside the file (data_location
    EXTERNAL), to be handed to onnxruntime from memory (SessionOptions.add_external_initializers)."""
    if array.dtype not in _ELEM:
        raise TypeError(f"tensor {name}: dtype {array.dtype} is not written (float32, int64 only)")
    head = [c for d in array.shape for c in _int(1, d)] + _int(2, _ELEM[array.dtype]) + _str(8, name)
    return head + _message(13, _str(1, "location") + _str(2, "memory")) + _int(14, 1)


def value_info(name: str, dtype, dims: list[int | str]) -> Chunks:
    """A ValueInfoProto: a graph input or output of `dtype` whose dimensions are numbers or names."""
    shape = [c for d in dims for c in _message(1, _str(2, d) if isinstance(d, str) else _int(1, d))]
    tensor_type = _int(1, _ELEM[np.dtype(dtype)]) + _message(2, shape)
    return _str(1, name) + _message(2, _message(1, tensor_type))


def _attribute(name: str, value) -> Chunks:
    if isinstance(value, float):
        return _str(1, name) + _float(2, value) + _int(20, _ATTR_FLOAT)
    if isinstance(value, int):
        return _str(1, name) + _int(3, value) + _int(20, _ATTR_INT)
    if isinstance(value, (list, tuple)) and all(isinstance(v, int) for v in value):
        return _str(1, name) + [c for v in value for c in _int(8, v)] + _int(20, _ATTR_INTS)
    raise TypeError(f"attribute {name}={value!r}: only float, int and list of int are written")


class GraphWriter:
    """Builds one ONNX graph node by node; `model()` returns the serialised ModelProto.

    `node("MatMul", [a, b])` returns the name of its (single) output; `constant(name, array)` adds an
    initializer, written into the model, or with `external=True` kept in `external` (name -> array)
    for the runtime to take from memory; names are checked for duplicates, and every node input must
    already exist.
    """

    def __init__(self, name: str):
        self.name = name
        self._nodes: list[Chunks] = []
        self._initializers: list[Chunks] = []
        self._inputs: list[Chunks] = []
        self._outputs: list[Chunks] = []
        self._names: set[str] = set()
        self.external: dict[str, np.ndarray] = {}

    def _new(self, name: str) -> str:
        if name in self._names:
            raise ValueError(f"graph {self.name}: the name {name!r} is used twice")
        self._names.add(name)
        return name

    def input(self, name: str, dtype, dims: list[int | str]) -> str:
        self._inputs.append(value_info(self._new(name), dtype, dims))
        return name

    def output(self, name: str, dtype, dims: list[int | str]) -> None:
        if name not in self._names:
            raise ValueError(f"graph {self.name}: output {name!r} is computed by no node")
        self._outputs.append(value_info(name, dtype, dims))

    def constant(self, name: str, array, external: bool = False) -> str:
        array = np.asarray(array)
        if external:
            self._initializers.append(external_tensor(self._new(name), array))
            self.external[name] = array
        else:
            self._initializers.append(tensor(self._new(name), array))
        return name

    def node(self, op: str, inputs: list[str], output: str | None = None, **attributes) -> str:
        missing = [i for i in inputs if i not in self._names]
        if missing:
            raise ValueError(f"graph {self.name}: {op} reads {', '.join(missing)}, which nothing defines")
        output = self._new(output or f"{op.lower()}_{len(self._nodes)}")
        body = [c for i in inputs for c in _str(1, i)] + _str(2, output) + _str(3, f"{op}_{len(self._nodes)}")
        body += _str(4, op) + [c for k, v in attributes.items() for c in _message(5, _attribute(k, v))]
        self._nodes.append(body)
        return output

    def model(self, opset: int, producer: str = "tidyplan") -> bytes:
        """The ModelProto (IR version 8, default operator domain at `opset`) as bytes."""
        graph = [c for n in self._nodes for c in _message(1, n)] + _str(2, self.name)
        for field, messages in ((5, self._initializers), (11, self._inputs), (12, self._outputs)):
            graph += [c for m in messages for c in _message(field, m)]
        opset_id = _str(1, "") + _int(2, opset)
        return b"".join(_int(1, IR_VERSION) + _str(2, producer) + _message(7, graph) + _message(8, opset_id))
