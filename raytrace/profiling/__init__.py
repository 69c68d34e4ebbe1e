"""Performance profile of one render (``raytrace profile SCENE.toml``): wall time per
stage, memory, rays by kind and by tree depth, the share of render time inside Embree,
per-pixel heatmaps and a self-contained HTML page.

    prof = profile_scene("scenes/whitted.toml", width=256, height=256)
    doc = write_outputs(prof, json_path="p.json", html_path="p.html")
    assert validate(doc) == []
    print(prof.summary())

The document's layout is :data:`SCHEMA` (JSON Schema, draft 2020-12), described field by
field in docs/profile-schema.md; version :data:`SCHEMA_VERSION`.

Modules: :mod:`.measure` (the measuring), :mod:`.replay` (Embree alone on recorded
rays, the numba kernel ``replay_embree``), :mod:`.schema` (the layout and its
validation), :mod:`.page` (summary text, figures, HTML page), :mod:`.outputs` (writing
the files).  Importing this package loads neither numba nor Embree (``profile_scene``
times their import); :mod:`.replay` does.
"""

from __future__ import annotations

from .measure import EMBREE_METHOD, Profile, profile_scene
from .outputs import image_paths, write_outputs
from .page import html_page, plots, summary_text
from .schema import FILES, KINDS, SCHEMA, SCHEMA_VERSION, STAGES, validate, validator

__all__ = [
    "image_paths",
    "EMBREE_METHOD",
    "FILES",
    "KINDS",
    "SCHEMA",
    "SCHEMA_VERSION",
    "STAGES",
    "Profile",
    "html_page",
    "plots",
    "profile_scene",
    "summary_text",
    "validate",
    "validator",
    "write_outputs",
]
