"""A PLY file's header: its format, its elements with their counts and properties.

One reader of the header for :mod:`raytrace.geometry.shapes` (the counts it checks what
trimesh read against) and :mod:`raytrace.geometry.ply_faces` (the layout it walks the
records by); plain Python, so reading a PLY of triangles imports nothing more.
"""

from __future__ import annotations

from dataclasses import dataclass, field


@dataclass
class PlyElement:
    name: str
    count: int
    #: (name, list count type or None for a scalar, item type) of each property, in order
    properties: list = field(default_factory=list)


@dataclass
class PlyHeader:
    format: str | None  #: ascii, binary_little_endian or binary_big_endian (as written)
    elements: list  #: PlyElement, in file order
    body: int | None  #: the byte offset of the data after ``end_header`` (None: no line end)
    #: every property line had the form ``property TYPE NAME`` or ``property list TYPE
    #: TYPE NAME`` (others are kept by their last word, their types "?")
    simple: bool

    def counts(self) -> dict[str, int]:
        """{element name: its declared count}."""
        return {e.name: e.count for e in self.elements}


def read_header(data: bytes) -> PlyHeader | None:
    """The header of PLY ``data``; None where there is no ``end_header`` line."""
    end = data.find(b"end_header")
    if end < 0:
        return None
    nl = data.find(b"\n", end)
    fmt, elements, simple = None, [], True
    for line in data[:end].decode("ascii", "replace").splitlines():
        w = line.split()
        if not w:
            continue
        if w[0] == "format" and len(w) >= 2:
            fmt = w[1]
        elif w[0] == "element" and len(w) == 3 and w[2].isdigit():
            elements.append(PlyElement(w[1], int(w[2])))
        elif w[0] == "property" and elements:
            if len(w) == 5 and w[1] == "list":
                elements[-1].properties.append((w[4], w[2], w[3]))
            elif len(w) == 3:
                elements[-1].properties.append((w[2], None, w[1]))
            else:
                simple = False
                elements[-1].properties.append((w[-1], "?" if w[1:2] == ["list"] else None, "?"))
    return PlyHeader(fmt, elements, nl + 1 if nl >= 0 else None, simple)
