"""The scene contract: scene files (TOML, NFF) -> the typed model every renderer reads."""

from .load import scene_from_dict
from .model import Camera, Checker, Light, Material, Object, RenderSettings, Scene
from .read import load_scene

__all__ = [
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
