"""Make an exported ONNX model's fixed input/output sizes dynamic, without the ``onnx`` package.

The CenterFace export declares ``input.1`` as ``[10, 3, 32, 32]``; onnxruntime refuses any other
input size for a declared fixed dimension. The fix is to replace those ``dim_value`` entries with
symbolic ``dim_param`` names. The ``onnx`` package can do that, but it is one more (large)
dependency, and the change touches only a few bytes of the protobuf, so it is done here directly on
the protobuf wire format.

It also drops the graph *inputs* that merely repeat an initializer (old exporters list every
weight as an input, so onnxruntime may not constant-fold them and logs a warning per weight).

Field numbers (onnx.proto3, stable since ONNX IR v3):
    ModelProto.graph = 7
    GraphProto.initializer = 5, .input = 11, .output = 12, .value_info = 13
    TensorProto.name = 8
    ValueInfoProto.name = 1, .type = 2
    TypeProto.tensor_type = 1;  TypeProto.Tensor.elem_type = 1, .shape = 2
    TensorShapeProto.dim = 1;   Dimension.dim_value = 1, .dim_param = 2
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping, Sequence

_VARINT, _I64, _LEN, _I32 = 0, 1, 2, 5

Dims = Sequence[int | str]


class OnnxFormatError(ValueError):
    """The bytes are not an ONNX model this rewriter understands."""


def _read_varint(buf: bytes, pos: int) -> tuple[int, int]:
    result = shift = 0
    while True:
        if pos >= len(buf):
            raise OnnxFormatError("truncated varint")
        b = buf[pos]
        pos += 1
        result |= (b & 0x7F) << shift
        if not b & 0x80:
            return result, pos
        shift += 7
        if shift > 70:
            raise OnnxFormatError("varint too long")


def _varint(value: int) -> bytes:
    if value < 0:  # int64 two's complement, as protobuf encodes negative int64
        value += 1 << 64
    out = bytearray()
    while True:
        b = value & 0x7F
        value >>= 7
        if value:
            out.append(b | 0x80)
        else:
            out.append(b)
            return bytes(out)


def _fields(buf: bytes) -> Iterator[tuple[int, int, bytes, bytes]]:
    """Yield (field number, wire type, raw field bytes incl. tag, payload) for each field of ``buf``."""
    pos = 0
    n = len(buf)
    while pos < n:
        start = pos
        tag, pos = _read_varint(buf, pos)
        field, wire = tag >> 3, tag & 7
        if wire == _VARINT:
            _, pos = _read_varint(buf, pos)
            payload = buf[start:pos]
        elif wire == _I64:
            pos += 8
            payload = buf[pos - 8 : pos]
        elif wire == _I32:
            pos += 4
            payload = buf[pos - 4 : pos]
        elif wire == _LEN:
            size, pos = _read_varint(buf, pos)
            pos += size
            payload = buf[pos - size : pos]
        else:
            raise OnnxFormatError(f"unsupported protobuf wire type {wire}")
        if pos > n:
            raise OnnxFormatError("truncated field")
        yield field, wire, buf[start:pos], payload


def _len_field(field: int, payload: bytes) -> bytes:
    return _varint(field << 3 | _LEN) + _varint(len(payload)) + payload


def _string_field(buf: bytes, field: int) -> str | None:
    for f, w, _, payload in _fields(buf):
        if f == field and w == _LEN:
            return payload.decode("utf-8")
    return None


def _shape(dims: Dims) -> bytes:
    out = b""
    for d in dims:
        if isinstance(d, str):
            dim = _len_field(2, d.encode("utf-8"))
        else:
            dim = _varint(1 << 3 | _VARINT) + _varint(int(d))
        out += _len_field(1, dim)
    return out


def _with_dims(value_info: bytes, dims: Dims) -> bytes:
    """``value_info`` (a ValueInfoProto) with its tensor shape replaced by ``dims``."""
    out = b""
    found = False
    for f, w, raw, payload in _fields(value_info):
        if f == 2 and w == _LEN:  # type
            tensor = None
            for tf, tw, _, tpayload in _fields(payload):
                if tf == 1 and tw == _LEN:
                    tensor = tpayload
            if tensor is None:
                raise OnnxFormatError("value is not a tensor")
            new_tensor = b""
            for sf, sw, sraw, _ in _fields(tensor):
                if not (sf == 2 and sw == _LEN):  # keep elem_type, drop the old shape
                    new_tensor += sraw
            new_tensor += _len_field(2, _shape(dims))
            out += _len_field(2, _len_field(1, new_tensor))
            found = True
        else:
            out += raw
    if not found:
        raise OnnxFormatError("value has no type")
    return out


def read_dims(model: bytes) -> dict[str, list[int | str]]:
    """Declared dims of every graph input/output that is not an initializer: name -> dims."""
    graph = _graph(model)
    inits = _initializer_names(graph)
    result: dict[str, list[int | str]] = {}
    for f, w, _, payload in _fields(graph):
        if f in (11, 12) and w == _LEN:
            name = _string_field(payload, 1)
            if name is None or name in inits:
                continue
            dims: list[int | str] = []
            for tf, _, _, tp in _fields(payload):
                if tf != 2:
                    continue
                for ttf, _, _, tensor in _fields(tp):
                    if ttf != 1:
                        continue
                    for sf, _, _, shape in _fields(tensor):
                        if sf != 2:
                            continue
                        for df, _, _, dim in _fields(shape):
                            if df != 1:
                                continue
                            for vf, vw, vraw, vp in _fields(dim):
                                if vf == 1 and vw == _VARINT:
                                    dims.append(_read_varint(vraw, 1)[0])  # skip the 1-byte tag
                                elif vf == 2 and vw == _LEN:
                                    dims.append(vp.decode("utf-8"))
            result[name] = dims
    return result


def _graph(model: bytes) -> bytes:
    for f, w, _, payload in _fields(model):
        if f == 7 and w == _LEN:
            return payload
    raise OnnxFormatError("no graph in model")


def _initializer_names(graph: bytes) -> set[str]:
    names = set()
    for f, w, _, payload in _fields(graph):
        if f == 5 and w == _LEN:
            name = _string_field(payload, 8)
            if name is not None:
                names.add(name)
    return names


def set_dims(model: bytes, dims: Mapping[str, Dims], drop_initializer_inputs: bool = True) -> bytes:
    """Serialized ONNX ``model`` with the shapes of the named graph inputs/outputs replaced.

    ``dims`` maps a tensor name to its new dims; a ``str`` entry becomes a symbolic dimension
    (``dim_param``), an ``int`` a fixed one. Raises :class:`OnnxFormatError` when a named tensor is
    not a graph input/output or the bytes do not parse.
    """
    graph = _graph(model)
    inits = _initializer_names(graph) if drop_initializer_inputs else set()
    todo = set(dims)
    parts: list[bytes] = []  # joined once: the graph holds ~7 MB of weights in hundreds of fields
    for f, w, raw, payload in _fields(graph):
        if f in (11, 12) and w == _LEN:
            name = _string_field(payload, 1)
            if f == 11 and name in inits:
                continue
            if name in dims:
                parts.append(_len_field(f, _with_dims(payload, dims[name])))
                todo.discard(name)
                continue
        if f == 13 and w == _LEN and _string_field(payload, 1) in dims:
            continue  # a stale value_info for a renamed shape would contradict the new dims
        parts.append(raw)
    if todo:
        raise OnnxFormatError(f"not graph inputs/outputs: {sorted(todo)}")
    new_graph = b"".join(parts)
    return b"".join(_len_field(7, new_graph) if (f == 7 and w == _LEN) else raw for f, w, raw, _ in _fields(model))
