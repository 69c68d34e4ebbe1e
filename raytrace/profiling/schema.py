"""The layout of the profile document, as a JSON Schema (draft 2020-12).

:data:`SCHEMA` is the machine-readable form of docs/profile-schema.md; :func:`validate`
checks a document against it with the ``jsonschema`` package
(https://python-jsonschema.readthedocs.io/, the draft 2020-12 specification is
https://json-schema.org/draft/2020-12/json-schema-validation).  Times are in seconds,
memory in bytes, rates in rays per second.  Unknown keys are errors
(``additionalProperties: false``) so that a reader can rely on exactly these fields; any
change to them bumps :data:`SCHEMA_VERSION`.
"""

from __future__ import annotations

from functools import cache

#: Version of the document layout: the ``schema_version`` field, ``const`` in :data:`SCHEMA`.
SCHEMA_VERSION = 2
#: Ray kinds, in the order documents and pages list them.
KINDS = ("camera", "shadow", "reflection", "refraction")
#: Stages, in the order they run.
STAGES = ("import", "scene_load", "geometry", "accel", "compile", "render", "output")
#: The files a profile may write (``files`` in the document).
FILES = ("json", "html", "image_png", "rays_png", "depth_png", "exr")


def _ref(name: str) -> dict:
    return {"$ref": f"#/$defs/{name}"}


def _obj(properties: dict, required=None) -> dict:
    """A closed object: these properties (all required unless ``required`` says which)."""
    return {
        "type": "object",
        "additionalProperties": False,
        "required": list(properties) if required is None else list(required),
        "properties": properties,
    }


_NUMBER = _ref("number")
_COUNT = _ref("count")
_STRING = {"type": "string"}
_NUMBER_OR_NULL = {"type": ["number", "null"], "minimum": 0}

#: JSON Schema (draft 2020-12) of the profile document.
SCHEMA = {
    "$schema": "https://json-schema.org/draft/2020-12/schema",
    "title": "raytrace profile",
    "$defs": {
        "number": {"type": "number", "minimum": 0},
        "count": {"type": "integer", "minimum": 0},
        "count_by_kind": _obj({k: _COUNT for k in KINDS}),
        "rate_by_kind": _obj({k: _NUMBER for k in KINDS}),
    },
    **_obj(
        {
            "schema_version": {"const": SCHEMA_VERSION},
            "tool": _STRING,
            "created": _STRING,
            "scene": _obj(
                {
                    "path": _STRING,
                    "sha256": _STRING,
                    "width": _COUNT,
                    "height": _COUNT,
                    "spp": {"type": ["integer", "null"], "minimum": 1},
                    "adaptive": {
                        "oneOf": [
                            {"type": "null"},
                            _obj({"threshold": _NUMBER, "max_level": _COUNT}),
                        ]
                    },
                    "camera_rays_per_pixel": _NUMBER,
                    "max_depth": _COUNT,
                    "objects": _COUNT,
                    "triangles": _COUNT,
                    "spheres": _COUNT,
                    "lights": _COUNT,
                }
            ),
            "machine": _obj(
                {
                    "platform": _STRING,
                    "processor": _STRING,
                    "cpu_count": _COUNT,
                    "python": _STRING,
                    "numpy": _STRING,
                    "numba": _STRING,
                    "numba_threads": _COUNT,
                    "threading_layer": _STRING,
                }
            ),
            "stages": _obj({s: _NUMBER for s in STAGES}),
            "total_seconds": _NUMBER,
            "kernel_cache": _obj(
                {
                    "state": {"enum": ["compiled", "loaded", "in_memory"]},
                    "hits": _COUNT,
                    "misses": _COUNT,
                }
            ),
            "memory": _obj(
                {
                    "peak_rss_bytes": _COUNT,
                    "peak_rss_after_stage": {"type": "object", "additionalProperties": _COUNT},
                    "python_peak_bytes": _COUNT,
                }
            ),
            "rays": _obj(
                {
                    "total": _COUNT,
                    "by_kind": _ref("count_by_kind"),
                    "pruned": _COUNT,
                    "by_depth": {
                        "type": "array",
                        "items": _obj(
                            {
                                "depth": _COUNT,
                                **{k: _COUNT for k in KINDS},
                                "pruned": _COUNT,
                                "total": _COUNT,
                            }
                        ),
                    },
                    "per_pixel": _obj({"mean": _NUMBER, "min": _NUMBER, "max": _NUMBER}),
                }
            ),
            "throughput": _obj({"rays_per_second": _NUMBER, "by_kind": _ref("rate_by_kind")}),
            "embree": _obj(
                {
                    "measured": {"type": "boolean"},
                    "method": _STRING,
                    "repeat": _COUNT,
                    "replay_seconds": _NUMBER_OR_NULL,
                    "rays_per_second": _NUMBER_OR_NULL,
                    "share_of_render": _NUMBER_OR_NULL,
                    "shading_share": {"type": ["number", "null"]},
                    "renderer_over_embree": _NUMBER_OR_NULL,
                    "by_kind": {
                        "type": "object",
                        "additionalProperties": _obj(
                            {"rays": _COUNT, "seconds": _NUMBER, "rays_per_second": _NUMBER}
                        ),
                    },
                }
            ),
            "aovs": _obj(
                {"depth_histogram": {"type": "array", "items": _COUNT}, "max_depth_reached": _COUNT}
            ),
            "files": _obj({k: {"type": ["string", "null"]} for k in FILES}),
        }
    ),
}


@cache
def validator():
    """A ``jsonschema.Draft202012Validator`` for :data:`SCHEMA` (the schema itself is
    checked against the draft 2020-12 meta-schema first)."""
    from jsonschema import Draft202012Validator

    Draft202012Validator.check_schema(SCHEMA)
    return Draft202012Validator(SCHEMA)


def validate(doc) -> list[str]:
    """Errors of ``doc`` against :data:`SCHEMA`, one line each, ``"$.rays.total: -1 is
    less than the minimum of 0"`` (the JSON path of the offending value, then the
    ``jsonschema`` message); an empty list means valid."""
    errors = sorted(validator().iter_errors(doc), key=lambda e: list(map(str, e.absolute_path)))
    return [f"{e.json_path}: {e.message}" for e in errors]
