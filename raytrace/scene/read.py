"""Reading any scene file: TOML (:mod:`.load`), NFF (:mod:`.nff`), Mitsuba 3 XML
(:mod:`.mitsuba_xml`) or a mesh file's quick look (:mod:`.quicklook`), by extension."""

from __future__ import annotations

from pathlib import Path

from ..errors import UserError
from ..geometry.shapes import MESH_SUFFIXES
from .load import load_toml, scene_from_dict
from .model import Scene
from .nff import load_nff

#: Scene file extensions (``raytrace report`` looks for these in scenes/).
SCENE_SUFFIXES = (".toml", ".nff", ".xml")


def load_scene(path, *, twosided_patches: bool = False) -> Scene:
    """Read and validate a scene file: NFF when its name ends in ``.nff``
    (``twosided_patches`` makes its polygonal patches two-sided, as the SPD protocol asks of
    the teapot), Mitsuba 3 XML for ``.xml``, TOML otherwise; a mesh file
    (:data:`MESH_SUFFIXES`: ``.obj .ply .stl .off .glb .gltf``) gives its quick-look scene
    (:mod:`raytrace.scene.quicklook`).  Raises :class:`raytrace.errors.SceneError` on any
    mistake."""
    path = Path(path)
    if path.suffix.lower() == ".nff":
        return load_nff(path, twosided_patches=twosided_patches)
    if path.suffix.lower() == ".xml":
        from .mitsuba_xml import load_mitsuba_xml

        return load_mitsuba_xml(path)
    if path.suffix.lower() in MESH_SUFFIXES:
        from .quicklook import load_quicklook

        return load_quicklook(path)
    return load_toml(path)


def as_scene(scene) -> Scene:
    """``scene`` as a :class:`Scene`: a Scene as it is, a path (``str`` or path-like)
    read by :func:`load_scene`, a dict validated by :func:`scene_from_dict` (named
    ``<dict>`` in messages).  Anything else is a :class:`raytrace.errors.UserError`
    naming what was given."""
    if isinstance(scene, Scene):
        return scene
    if isinstance(scene, dict):
        return scene_from_dict(scene, "<dict>")
    if isinstance(scene, str) or hasattr(scene, "__fspath__"):
        return load_scene(Path(scene))
    raise UserError(
        "scene: expected a Scene, a path to a scene file or a dict shaped like one, "
        f"got {type(scene).__name__}"
    )
