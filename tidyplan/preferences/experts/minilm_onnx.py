"""MiniLM's encoder layers as an ONNX graph built from the safetensors weights, run by onnxruntime."""

from __future__ import annotations

import numpy as np

from tidyplan.preferences.experts.onnx_writer import GraphWriter

OPSET = 17  # LayerNormalization is an operator from opset 17 on


def encoder_graph(weights: dict[str, np.ndarray], config: dict) -> tuple[bytes, dict[str, np.ndarray]]:
    """The ONNX model of BERT's encoder stack: input `embedded` (batch, tokens, hidden), the summed
    word, position and token-type embeddings; input `mask_bias` (batch, tokens), 0 on tokens and a
    very negative number on padding; output `hidden` (batch, tokens, hidden), the last layer's states.

    `weights` are named as in the checkpoint without its "bert." prefix, in torch's (out, in) layout.
    Returns the model and its external initializers (name -> array): the weight matrices stay where
    they are (mapped from the safetensors file) instead of being copied into the model's bytes.
    """
    hidden, heads = int(config["hidden_size"]), int(config["num_attention_heads"])
    eps, d = float(config["layer_norm_eps"]), hidden // heads
    g = GraphWriter("minilm_encoder")
    x = g.input("embedded", np.float32, ["batch", "tokens", hidden])
    g.input("mask_bias", np.float32, ["batch", "tokens"])
    w = weights

    def layer_norm(x: str, prefix: str) -> str:
        return g.node("LayerNormalization", [x, g.constant(prefix + ".weight", w[prefix + ".weight"], True),
                                             g.constant(prefix + ".bias", w[prefix + ".bias"], True)],
                      axis=-1, epsilon=eps)

    def dense(x: str, name: str, weight: np.ndarray, bias: np.ndarray) -> str:
        # Gemm on 2-D rows with transB: the (out, in) matrix is used as stored, and onnxruntime packs it
        # once at session start (half the start-up of MatMul on a folded Transpose, and faster per call)
        return g.node("Gemm", [x, g.constant(name + ".weight", weight, True), g.constant(name + ".bias", bias, True)],
                      transB=1)

    # the encoder works on (batch * tokens, hidden) rows; attention alone reshapes them into heads
    rows = g.constant("shape_rows_hidden", np.array([-1, hidden], dtype=np.int64))
    x = layer_norm(g.node("Reshape", [x, rows]), "embeddings.LayerNorm")
    batch_tokens = g.node("Shape", ["mask_bias"])
    split_heads = g.node("Concat", [batch_tokens, g.constant("heads_d", np.array([heads, d], dtype=np.int64))], axis=0)
    bias = g.node("Unsqueeze", ["mask_bias", g.constant("axes_1_2", np.array([1, 2], dtype=np.int64))])
    scale = g.constant("attention_scale", np.array(1 / np.sqrt(d), dtype=np.float32))
    half, one = g.constant("half", np.array(0.5, np.float32)), g.constant("one", np.array(1.0, np.float32))
    sqrt2 = g.constant("sqrt2", np.array(np.sqrt(2.0), np.float32))
    for i in range(int(config["num_hidden_layers"])):
        p = f"encoder.layer.{i}."
        a = p + "attention."
        qkv = dense(x, a + "self.qkv",
                    np.concatenate([w[a + f"self.{k}.weight"] for k in ("query", "key", "value")]),
                    np.concatenate([w[a + f"self.{k}.bias"] for k in ("query", "key", "value")]))
        q, k, v = (g.node("Slice", [qkv, g.constant(f"{a}{n}.start", np.array([j * hidden], np.int64)),
                                    g.constant(f"{a}{n}.end", np.array([(j + 1) * hidden], np.int64)),
                                    g.constant(f"{a}{n}.axis", np.array([-1], np.int64))])
                   for j, n in enumerate("qkv"))
        q = g.node("Transpose", [g.node("Reshape", [q, split_heads])], perm=[0, 2, 1, 3])  # (b, h, t, d)
        k = g.node("Transpose", [g.node("Reshape", [k, split_heads])], perm=[0, 2, 3, 1])  # (b, h, d, t)
        v = g.node("Transpose", [g.node("Reshape", [v, split_heads])], perm=[0, 2, 1, 3])
        scores = g.node("Add", [g.node("Mul", [g.node("MatMul", [q, k]), scale]), bias])
        context = g.node("MatMul", [g.node("Softmax", [scores], axis=-1), v])
        context = g.node("Reshape", [g.node("Transpose", [context], perm=[0, 2, 1, 3]), rows])
        out = dense(context, a + "output.dense", w[a + "output.dense.weight"], w[a + "output.dense.bias"])
        x = layer_norm(g.node("Add", [out, x]), a + "output.LayerNorm")
        up = dense(x, p + "intermediate.dense", w[p + "intermediate.dense.weight"], w[p + "intermediate.dense.bias"])
        # exact GELU, x (1 + erf(x / sqrt 2)) / 2, as BERT was trained (onnxruntime fuses it into one kernel)
        gelu = g.node("Mul", [g.node("Mul", [up, half]), g.node("Add", [one, g.node("Erf", [g.node("Div", [up, sqrt2])])])])
        down = dense(gelu, p + "output.dense", w[p + "output.dense.weight"], w[p + "output.dense.bias"])
        x = layer_norm(g.node("Add", [down, x]), p + "output.LayerNorm")
    out_shape = g.node("Concat", [batch_tokens, g.constant("hidden_size", np.array([hidden], dtype=np.int64))], axis=0)
    g.node("Reshape", [x, out_shape], "hidden")
    g.output("hidden", np.float32, ["batch", "tokens", hidden])
    return g.model(OPSET), g.external


class OnnxEncoderLayers:
    """The encoder stack in an onnxruntime session on one thread: `(embedded, mask_bias) -> hidden`.

    Raises ImportError when onnxruntime is not installed.
    """

    def __init__(self, weights: dict[str, np.ndarray], config: dict, threads: int = 1):
        import onnxruntime as ort

        options = ort.SessionOptions()
        options.intra_op_num_threads = threads
        options.inter_op_num_threads = 1
        options.execution_mode = ort.ExecutionMode.ORT_SEQUENTIAL
        options.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
        options.log_severity_level = 3  # errors only: no shape-merging notices on stderr
        # a name is a few tokens: a worker spinning for the next one would only take the other core
        options.add_session_config_entry("session.intra_op.allow_spinning", "0")
        model, external = encoder_graph(weights, config)
        # the session reads these arrays while it starts (folding, packing); they stay referenced here
        self._external = [np.ascontiguousarray(a) for a in external.values()]
        options.add_external_initializers(list(external), [ort.OrtValue.ortvalue_from_numpy(a) for a in self._external])
        self.session = ort.InferenceSession(model, options, providers=["CPUExecutionProvider"])
        self.version = ort.__version__

    def __call__(self, embedded: np.ndarray, mask_bias: np.ndarray) -> np.ndarray:
        (hidden,) = self.session.run(["hidden"], {"embedded": embedded, "mask_bias": mask_bias})
        return hidden
