"""An ONNX graph, saved as plain values and tensors, run as a torch module (the detector on CUDA).

Why: onnxruntime runs CenterFace on a GPU only as onnxruntime-gpu, a separate multi-hundred-MB
wheel that replaces the CPU one; torch with CUDA is what a GPU machine already has for G and G^s.
So ``tools/convert_centerface.py --torch`` writes the shipped ``centerface.onnx`` once as a graph
"program" (``weights/centerface.pt``), and :class:`OnnxGraph` executes it node by node in torch, on
any device and in any float dtype. Loading it needs no ``onnx`` package, and ``torch.load(...,
weights_only=True)`` reads it: it holds only strings, numbers, lists, dicts and tensors.

The program (:data:`FORMAT`)::

    {"format": "faceanon-onnx-graph/1", "inputs": [name], "outputs": [names],
     "nodes": [{"op": "Conv", "inputs": [names], "outputs": [names], "attrs": {key: int | [ints] | float}}],
     "tensors": {name: tensor}}

Only the ops CenterFace uses are implemented (:data:`OPS`); a program with any other, or with a
node reading a name nothing defines, raises :class:`~faceanon.errors.WeightsError` when the
module is built, not when it runs. Tensors are buffers (never trained); ``module.to(dtype)`` casts
them with the module.
"""

from __future__ import annotations

from typing import Any

import torch
from torch import nn
from torch.nn import functional as F

from faceanon.errors import WeightsError

FORMAT = "faceanon-onnx-graph/1"
OPS = ("Conv", "ConvTranspose", "BatchNormalization", "Relu", "Sigmoid", "Add")


def _pads(node: dict) -> tuple[int, int]:
    """ONNX pads [top, left, bottom, right] -> torch's symmetric (h, w) padding."""
    top, left, bottom, right = node["attrs"].get("pads", [0, 0, 0, 0])
    if (top, left) != (bottom, right):
        raise WeightsError(f"ONNX node {node['outputs'][0]}: asymmetric padding {[top, left, bottom, right]}")
    return top, left


def _check(program: Any) -> None:
    if not isinstance(program, dict) or program.get("format") != FORMAT:
        raise WeightsError(f"not a {FORMAT} program")
    defined = set(program["inputs"]) | set(program["tensors"])
    for node in program["nodes"]:
        if node["op"] not in OPS:
            raise WeightsError(f"ONNX graph uses unsupported op {node['op']}")
        missing = [i for i in node["inputs"] if i and i not in defined]
        if missing:
            raise WeightsError(f"ONNX node {node['outputs'][0]} reads undefined {missing[0]!r}")
        if node["op"] in ("Conv", "ConvTranspose"):
            _pads(node)
            if node["attrs"].get("auto_pad", "NOTSET") != "NOTSET":  # from_onnx decodes strings
                raise WeightsError(f"ONNX node {node['outputs'][0]}: auto_pad is not supported")
            if any(node["attrs"].get("output_padding", [0, 0])):
                raise WeightsError(f"ONNX node {node['outputs'][0]}: output_padding is not supported")
        defined.update(node["outputs"])
    undefined = [o for o in program["outputs"] if o not in defined]
    if undefined:
        raise WeightsError(f"ONNX graph output {undefined[0]!r} is computed by no node")


class OnnxGraph(nn.Module):
    """``forward(x) -> tuple`` of the program's outputs, for its one input ``x`` (NCHW)."""

    def __init__(self, program: dict) -> None:
        super().__init__()
        _check(program)
        if len(program["inputs"]) != 1:
            raise WeightsError("only ONNX graphs with one input are supported")
        self.input = program["inputs"][0]
        self.outputs = list(program["outputs"])
        self.nodes = [dict(n) for n in program["nodes"]]
        self._buffer: dict[str, str] = {}
        for name, tensor in program["tensors"].items():
            key = f"t{len(self._buffer)}"
            self._buffer[name] = key
            self.register_buffer(key, tensor.float())

    def _run(self, node: dict, ins: list[torch.Tensor]) -> torch.Tensor:
        op, a = node["op"], node["attrs"]
        if op == "Conv":
            return F.conv2d(ins[0], ins[1], ins[2] if len(ins) > 2 else None, stride=a.get("strides", 1),
                            padding=_pads(node), dilation=a.get("dilations", 1), groups=a.get("group", 1))
        if op == "ConvTranspose":
            return F.conv_transpose2d(ins[0], ins[1], ins[2] if len(ins) > 2 else None,
                                      stride=a.get("strides", 1), padding=_pads(node),
                                      dilation=a.get("dilations", 1), groups=a.get("group", 1))
        if op == "BatchNormalization":
            x, scale, bias, mean, var = ins
            return F.batch_norm(x, mean, var, scale, bias, training=False, eps=a.get("epsilon", 1e-5))
        if op == "Relu":
            return torch.relu(ins[0])
        if op == "Sigmoid":
            return torch.sigmoid(ins[0])
        return ins[0] + ins[1]  # Add (the only op left: _check admits no other)

    def forward(self, x: torch.Tensor) -> tuple[torch.Tensor, ...]:
        env = {self.input: x}
        for node in self.nodes:
            ins = [env[i] if i in env else getattr(self, self._buffer[i]) for i in node["inputs"] if i]
            env[node["outputs"][0]] = self._run(node, ins)
        return tuple(env[o] for o in self.outputs)


def from_onnx(model) -> dict:
    """An ``onnx.ModelProto`` -> the program (for the converter; needs the ``onnx`` package).
    Initializers become float32 tensors as stored; what dtype to save them in is the caller's choice."""
    from onnx import helper, numpy_helper

    tensors = {i.name: torch.from_numpy(numpy_helper.to_array(i).copy()) for i in model.graph.initializer}
    nodes = []
    for n in model.graph.node:
        attrs = {}
        for at in n.attribute:
            v = helper.get_attribute_value(at)
            attrs[at.name] = v.decode() if isinstance(v, bytes) else (list(v) if isinstance(v, list | tuple) else v)
        nodes.append({"op": n.op_type, "inputs": list(n.input), "outputs": list(n.output), "attrs": attrs})
    program = {"format": FORMAT, "inputs": [i.name for i in model.graph.input if i.name not in tensors],
               "outputs": [o.name for o in model.graph.output], "nodes": nodes, "tensors": tensors}
    _check(program)
    return program
