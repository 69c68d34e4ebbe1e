"""The scene contract: scene files (TOML, NFF) -> the typed model every renderer reads."""

from .load import scene_from_dict
from .model import Camera, Checker, Light, Material, Object, RenderSettings, Scene
from .read import as_scene, load_scene

__all__ = [
    "as_scene",
    "load_scene",
    "scene_from_dict",
    "Scene",
    "RenderSettings",
    "Camera",
    "Material",
    "Checker",
    "Light",
    "Object",
]
