"""The scene contract: TOML files -> the typed model every renderer reads."""

from .load import load_scene, scene_from_dict
from .model import Camera, Checker, Light, Material, Object, RenderSettings, Scene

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
