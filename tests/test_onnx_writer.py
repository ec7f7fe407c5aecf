"""The minimal ONNX writer: models it writes run in onnxruntime; malformed graphs are refused while built."""

import numpy as np
import pytest

from tidyplan.preferences.experts.onnx_writer import GraphWriter, _varint

ort = pytest.importorskip("onnxruntime")


def test_varints_are_protobuf_varints():
    assert _varint(0) == b"\x00" and _varint(1) == b"\x01" and _varint(300) == b"\xac\x02"
    assert _varint(-1) == b"\xff" * 9 + b"\x01"  # int64 -1: two's complement, ten bytes


def test_a_written_graph_runs_with_its_constants_and_attributes():
    g = GraphWriter("small")
    x = g.input("x", np.float32, ["rows", 3])
    w = g.constant("w", np.arange(6, dtype=np.float32).reshape(2, 3))
    y = g.node("MatMul", [x, g.node("Transpose", [w], perm=[1, 0])])           # (rows, 2)
    y = g.node("Softmax", [g.node("Mul", [y, g.constant("half", np.array(0.5, np.float32))])], axis=-1)
    y = g.node("Reshape", [y, g.constant("shape", np.array([-1], dtype=np.int64))], "y")
    g.output("y", np.float32, ["n"])
    session = ort.InferenceSession(g.model(17), providers=["CPUExecutionProvider"])
    x_val = np.array([[1, 0, -1], [0.5, 2, 0]], dtype=np.float32)
    (got,) = session.run(["y"], {"x": x_val})
    z = 0.5 * x_val @ np.arange(6, dtype=np.float32).reshape(2, 3).T
    expected = np.exp(z) / np.exp(z).sum(axis=1, keepdims=True)
    assert np.allclose(got, expected.ravel(), atol=1e-6)


def test_malformed_graphs_are_refused_while_built():
    g = GraphWriter("bad")
    x = g.input("x", np.float32, [2])
    with pytest.raises(ValueError, match="nothing defines"):
        g.node("Add", [x, "nowhere"])
    with pytest.raises(ValueError, match="used twice"):
        g.constant("x", np.zeros(2, np.float32))
    with pytest.raises(ValueError, match="computed by no node"):
        g.output("y", np.float32, [2])
    with pytest.raises(TypeError, match="float32, int64"):
        g.constant("c", np.zeros(2, np.float16))
    with pytest.raises(TypeError, match="only float, int"):
        g.node("Identity", [x], mode="string")


def test_external_constants_come_from_memory():
    g = GraphWriter("external")
    x = g.input("x", np.float32, [2])
    w = np.array([3.0, -1.0], dtype=np.float32)
    g.node("Mul", [x, g.constant("w", w, external=True)], "y")
    g.output("y", np.float32, [2])
    assert list(g.external) == ["w"] and g.external["w"] is w
    options = ort.SessionOptions()
    options.add_external_initializers(["w"], [ort.OrtValue.ortvalue_from_numpy(w)])
    session = ort.InferenceSession(g.model(17), options, providers=["CPUExecutionProvider"])
    (got,) = session.run(["y"], {"x": np.array([2.0, 5.0], dtype=np.float32)})
    assert np.array_equal(got, [6.0, -5.0])
