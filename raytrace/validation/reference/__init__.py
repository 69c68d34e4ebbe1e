"""Reference images from Mitsuba 3 for our scenes.

``render_reference(scene, spp)`` converts the scene exactly (:mod:`.convert`), renders it
with our Whitted model written as a Mitsuba integrator (:mod:`.integrator`) in
``batches`` independent batches (different seeds) and returns their mean and the
per-pixel variance *of that mean* (variance of the batch means / batches).

``write_reference`` stores ``NAME.exr`` (float32 mean), ``NAME.var.exr`` (half variance
of the mean) and ``NAME.json`` (Mitsuba version, variant, spp, batches, seconds, size,
sha256 of the scene file and of every mesh file it uses); ``reference_status`` says
whether a stored reference is ``missing``, ``stale`` (the scene or a mesh changed) or
``ok``.

The resolution rule is the one of :func:`raytrace.renderer.render`: overriding the size
keeps the vertical extent of a ``fov`` / ``view_height`` camera and refits x.
"""

from __future__ import annotations

import hashlib
import json
import os
import pickle
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ...errors import UserError
from ...files import one_commit, write_text
from ...scene import Scene, load_scene
from ...scene.settings import with_settings
from .names import INTEGRATOR_NAME
from .variant import choose_variant, libllvm_path, llvm_env

#: Reference resolution used for refs/: this many pixels wide, keeping the scene's aspect.
REF_WIDTH = 160
#: Independent batches of a reference (their spread gives the variance), at most.
BATCHES = 8
#: Default reference samples per pixel (split over the batches).
REF_SPP = 1024


@dataclass
class ReferenceResult:
    mean: np.ndarray  #: (H, W, 3) float32
    variance: np.ndarray  #: (H, W, 3) float32, variance of ``mean`` (from the batches)
    seconds: float
    variant: str
    mitsuba_version: str
    spp: int
    batches: int = 8

    @property
    def sample_variance(self) -> np.ndarray:
        """Per-sample variance (what Mitsuba's render tests call the variance image)."""
        return self.variance * self.spp


def ref_size(scene: Scene, width: int | None = None, height: int | None = None) -> tuple[int, int]:
    """(width, height) of a reference: the given size, or REF_WIDTH wide keeping the aspect."""
    rs = scene.render
    if width is None and height is None:
        width = min(REF_WIDTH, rs.width)
    if height is None:
        height = max(1, round(width * rs.height / rs.width))
    if width is None:
        width = max(1, round(height * rs.width / rs.height))
    for k, v in (("width", width), ("height", height)):
        if not isinstance(v, int) or v < 1:
            raise UserError(f"--{k}: expected a positive integer, got {v}")
    return width, height


def at_resolution(scene: Scene, width: int, height: int) -> Scene:
    """The scene as :func:`raytrace.renderer.render` renders it at ``width x height``
    (:func:`raytrace.scene.settings.with_settings`)."""
    return with_settings(scene, width=width, height=height)


def _render_in_process(
    scene: Scene, spp: int, variant: str, width: int, height: int, batches: int
) -> ReferenceResult:
    import mitsuba as mi

    from ... import geometry
    from .convert import to_mitsuba_dict

    t0 = time.perf_counter()
    mi.set_variant(variant)
    sc = at_resolution(scene, width, height)
    geo = geometry.build(sc)
    per = max(1, spp // batches)
    d = to_mitsuba_dict(sc, geo, width, height, spp=per, seed=0)
    mscene = mi.load_dict(d)
    imgs = []
    for b in range(batches):
        img = mi.render(mscene, spp=per, seed=b)
        imgs.append(np.array(img, dtype=np.float64)[..., :3])
    stack = np.stack(imgs)
    mean = stack.mean(axis=0)
    var = stack.var(axis=0, ddof=1) / batches if batches > 1 else np.zeros_like(mean)
    return ReferenceResult(
        mean=mean.astype(np.float32),
        variance=var.astype(np.float32),
        seconds=time.perf_counter() - t0,
        variant=variant,
        mitsuba_version=mi.__version__,
        spp=per * batches,
        batches=batches,
    )


def _needs_child(variant: str) -> bool:
    """llvm_ad_rgb must see DRJIT_LIBLLVM_PATH before Dr.Jit initialises LLVM; if Mitsuba is
    already imported without it, render in a fresh child process."""
    if variant != "llvm_ad_rgb":
        return False
    return "drjit" in sys.modules and os.environ.get("DRJIT_LIBLLVM_PATH") != libllvm_path()


_CHILD = r"""
import pickle, sys
from raytrace.validation.reference import _render_in_process
args = pickle.load(open(sys.argv[1], "rb"))
res = _render_in_process(*args)
pickle.dump(res, open(sys.argv[2], "wb"))
"""


def render_reference(
    scene,
    spp: int = REF_SPP,
    variant: str = "auto",
    width: int | None = None,
    height: int | None = None,
    batches: int | None = None,
) -> ReferenceResult:
    """Render the Mitsuba reference of ``scene`` (a Scene or a path) at ``width x height``
    (default: the scene's own size) with ``spp`` samples per pixel in ``batches`` batches
    (default ``min(BATCHES, spp)``: below 8 spp one sample per batch)."""
    if not isinstance(scene, Scene):
        scene = load_scene(Path(scene))
    with_settings(scene, spp=spp)  # the one range check of spp (raises UserError)
    batches = min(BATCHES, spp) if batches is None else batches
    if not isinstance(batches, int) or batches < 1 or batches > spp:
        raise UserError(f"batches: expected an integer in [1, spp = {spp}], got {batches}")
    width = scene.render.width if width is None and height is None else width
    width, height = ref_size(scene, width, height)
    from .convert import has_gouraud

    if has_gouraud(scene):
        # Only the scalar integrator renders Gouraud meshes (see .integrator).
        if variant == "llvm_ad_rgb":
            raise UserError(
                f"{scene.path.name}: Gouraud-shaded objects are only rendered by the "
                "scalar_rgb variant of the reference integrator; use --variant scalar_rgb "
                "(or auto)"
            )
        if variant == "auto":
            variant = "scalar_rgb"
    variant = choose_variant(variant)
    if not _needs_child(variant):
        return _render_in_process(scene, spp, variant, width, height, batches)
    with tempfile.TemporaryDirectory() as tmp:
        a, b = Path(tmp) / "args.pkl", Path(tmp) / "res.pkl"
        a.write_bytes(pickle.dumps((scene, spp, variant, width, height, batches)))
        env = llvm_env()
        root = str(Path(__file__).resolve().parents[2])
        env["PYTHONPATH"] = root + os.pathsep + env.get("PYTHONPATH", "")
        r = subprocess.run(
            [sys.executable, "-c", _CHILD, str(a), str(b)], env=env, capture_output=True, text=True
        )
        if r.returncode != 0:
            raise UserError(
                f"{scene.path.name}: Mitsuba reference render failed: "
                + (r.stderr.strip().splitlines() or ["(no output)"])[-1]
            )
        return pickle.loads(b.read_bytes())


# ----------------------------------------------------------------------------- files
def _sha256(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def input_files(scene: Scene) -> list[Path]:
    """Files besides the scene file that the scene reads and that exist (meshes, their
    MTL libraries and glTF buffers, texture images: :meth:`Scene.input_files`): a change
    to any makes a reference stale."""
    return [p for p in scene.input_files()[1:] if p.is_file()]


def input_hashes(scene: Scene) -> dict:
    """{"scene": sha256 of the scene file, "meshes": {relative path: sha256}}."""
    scene_sha = scene.sha256 or (_sha256(scene.path) if scene.path.is_file() else "")
    meshes = {}
    for p in input_files(scene):
        try:
            key = os.path.relpath(p, scene.directory)
        except ValueError:
            key = str(p)
        meshes[key] = _sha256(p)
    return {"scene": scene_sha, "meshes": meshes}


def sidecar_paths(ref_exr) -> tuple[Path, Path]:
    """(variance EXR, JSON sidecar) next to ``ref_exr``: NAME.var.exr, NAME.json."""
    p = Path(ref_exr)
    stem = p.name[:-4] if p.name.lower().endswith(".exr") else p.name
    return p.with_name(stem + ".var.exr"), p.with_name(stem + ".json")


#: The sidecar's keys a reader relies on, with what each must be when present: (test,
#: what the error says was expected).  Written by :func:`write_reference`.
_SIDECAR_KEYS = {
    "spp": (lambda v: _is_int(v) and 1 <= v <= 2**31, "a whole number of samples >= 1"),
    "batches": (lambda v: _is_int(v) and v >= 1, "a whole number >= 1"),
    "width": (lambda v: _is_int(v) and v >= 1, "a whole number of pixels >= 1"),
    "height": (lambda v: _is_int(v) and v >= 1, "a whole number of pixels >= 1"),
    "seconds": (
        lambda v: isinstance(v, (int, float)) and not isinstance(v, bool) and 0 <= v < 1e300,
        "a number of seconds >= 0",
    ),
    "scene_sha256": (lambda v: isinstance(v, str), "a string"),
    "mesh_sha256": (
        lambda v: isinstance(v, dict) and all(isinstance(x, str) for x in v.values()),
        "an object of strings",
    ),
    **{
        k: (lambda v: isinstance(v, str), "a string")
        for k in ("scene", "variant", "mitsuba_version", "integrator")
    },  # fmt: skip
}


def _is_int(v) -> bool:
    return isinstance(v, int) and not isinstance(v, bool)


def read_sidecar(ref_exr) -> dict | None:
    """The JSON sidecar of reference ``ref_exr`` (:func:`sidecar_paths`), or None where
    there is none, it is no JSON or it is a ``render --stats`` document (``protocol`` and
    ``eye_rays``: a render's EXR beside its stats); a UserError naming the file and the
    key where it is JSON of another shape (not an object, or a key of the wrong type or
    range: an ``spp`` of -4 gave the comparison's statistics meaningless pass rates)."""
    _, js = sidecar_paths(ref_exr)
    if not js.is_file():
        return None
    try:
        meta = json.loads(js.read_text(encoding="utf-8-sig"))  # (an editor's byte-order mark)
    except (OSError, json.JSONDecodeError, UnicodeDecodeError):
        return None
    if not isinstance(meta, dict):
        raise UserError(f"{js}: a reference sidecar is a JSON object, got {type(meta).__name__}")
    if "protocol" in meta and "eye_rays" in meta:
        return None  # `render --stats NAME.json` beside NAME.exr: no reference's (sweep 15)
    for key, (ok, what) in _SIDECAR_KEYS.items():
        if key in meta and not ok(meta[key]):
            raise UserError(f"{js}: {key!r}: expected {what}, got {meta[key]!r}")
    return meta


def reference_status(scene, ref_exr) -> str:
    """ "missing" (no EXR or sidecar), "mismatched" (the files are not one reference:
    :func:`incomplete_reference` says why), "stale" (scene or mesh hashes differ) or
    "ok"."""
    if not isinstance(scene, Scene):
        scene = load_scene(Path(scene))
    ref_exr = Path(ref_exr)
    var, _ = sidecar_paths(ref_exr)
    meta = read_sidecar(ref_exr)
    if not ref_exr.is_file() or not var.is_file() or meta is None:
        return "missing"
    if _not_its_sidecars(reference_files(ref_exr), meta) is not None:
        return "mismatched"
    h = input_hashes(scene)
    if meta.get("scene_sha256") != h["scene"] or meta.get("mesh_sha256", {}) != h["meshes"]:
        return "stale"
    return "ok"


def reference_of(path) -> Path | None:
    """The reference EXR whose file ``path`` is (the EXR itself, ``NAME.var.exr`` or
    ``NAME.json``), where that reference exists: its EXR's header says it is one
    (``raytrace:reference``), or its variance and sidecar are beside it; None otherwise.
    (Another command's output written there, a render's ``--stats`` over the sidecar,
    replaced a piece of a reference.)"""
    from ...film import image_info

    p = Path(path)
    if p.name.lower().endswith(".var.exr"):
        ref = p.with_name(p.name[: -len(".var.exr")] + ".exr")
    elif p.suffix.lower() in (".json", ".exr"):
        ref = p.with_suffix(".exr")
    else:
        return None
    if not ref.is_file():
        return None
    var, js = sidecar_paths(ref)
    info = image_info(ref, attributes=True)
    if (info is not None and "raytrace:reference" in info[3]) or (var.is_file() and js.is_file()):
        return ref
    return None


def reference_files(ref_exr) -> tuple[Path, Path, Path]:
    """The three files a reference is: (the EXR, its variance EXR, its JSON sidecar)."""
    return (Path(ref_exr), *sidecar_paths(ref_exr))


def incomplete_reference(ref_exr) -> str | None:
    """Where some of the files of a reference at ``ref_exr`` exist but they are no
    reference (one is missing, or the sidecar is unreadable): a sentence naming what
    exists and what is wrong, for an error that refuses to overwrite them; None where
    none exists or all are there and the sidecar reads.  (``t.var.exr`` is both the
    variance of ``t.exr`` and another scene's reference: a run that checked only the
    EXR replaced it silently.)"""
    files = reference_files(ref_exr)
    there = [p for p in files if p.exists()]
    if not there:
        return None
    what = ("", " (its variance)", " (its sidecar)")
    gone = [f"{p.name}{w}" for p, w in zip(files, what) if not p.exists()]
    if gone:
        return (f"{there[0]}: exists, but the reference {files[0]} is incomplete: "
                f"{' and '.join(gone)} missing (another scene's file?)")  # fmt: skip
    meta = read_sidecar(ref_exr)
    if meta is None:
        return f"{files[0]}: exists, but is no reference: its sidecar {files[2].name} is unreadable"
    why = _not_its_sidecars(files, meta)
    if why is not None:
        return (f"{files[0]}: exists, but is not the reference its sidecar {files[2].name} "
                f"describes ({why})")  # fmt: skip
    return None


def _not_its_sidecars(files, meta: dict) -> str | None:
    """Why the EXR and variance of a reference are not the ones its sidecar ``meta``
    describes (a render written over ``refs/NAME.exr``, a mixed set, a copy cut short),
    from their headers and last rows: the EXR's ``raytrace:reference`` attribute (the
    sidecar's content), both images' sizes, and that each decodes to its end; None where
    they are."""
    from ...film import image_info, last_row_reads

    exr, var = image_info(files[0], attributes=True), image_info(files[1])
    if exr is None or var is None:
        return f"{(files[0] if exr is None else files[1]).name} is no image"
    for f in files[:2]:
        if not last_row_reads(f):
            return f"{f.name} is cut short: its last rows do not read"
    said = exr[3].get("raytrace:reference")
    try:
        said = json.loads(said) if isinstance(said, str) else None
    except json.JSONDecodeError:
        said = None
    if not isinstance(said, dict):
        return f"{files[0].name} has no raytrace:reference header: another program's image"
    want = {k: v for k, v in meta.items() if k != "mesh_sha256"}
    if said != want:
        differ = sorted(k for k in set(said) | set(want) if said.get(k) != want.get(k))
        return f"{files[0].name}'s header differs from it in {', '.join(differ[:4])}"
    size = (meta.get("width"), meta.get("height"))
    for name, info in ((files[0].name, exr), (files[1].name, var)):
        if info[1:3] != size:
            return f"{name} is {info[1]}x{info[2]}, the sidecar says {size[0]}x{size[1]}"
    return None


def default_ref_path(scene_path, refs_dir="refs") -> Path:
    return Path(refs_dir) / (Path(scene_path).stem + ".exr")


def write_reference(
    scene,
    out_exr=None,
    spp: int = REF_SPP,
    variant: str = "auto",
    force: bool = False,
    width: int | None = None,
    height: int | None = None,
    batches: int | None = None,
) -> ReferenceResult:
    """Render and store a reference (default size: REF_WIDTH wide, keeping the aspect).

    Refuses to overwrite an existing reference unless ``force``.
    """
    if not isinstance(scene, Scene):
        scene = load_scene(Path(scene))
    out = Path(out_exr) if out_exr is not None else default_ref_path(scene.path)
    if not force and any(p.exists() for p in reference_files(out)):
        why = incomplete_reference(out)
        if why is not None:
            raise UserError(f"{why}; use --force to overwrite it")
        raise UserError(
            f"{out}: a reference already exists ({reference_status(scene, out)}); use --force "
            "to overwrite it"
        )
    if not out.parent.is_dir():
        raise UserError(f"{out}: folder {out.parent} does not exist")
    w, h = ref_size(scene, width, height)
    res = render_reference(scene, spp=spp, variant=variant, width=w, height=h, batches=batches)
    store_reference(scene, out, res)
    return res


def store_reference(scene, out_exr, res: ReferenceResult) -> None:
    """Write a rendered reference ``res`` of ``scene`` (rendered here or on a cluster
    worker) as ``out_exr`` with its variance EXR and JSON sidecar, atomically and
    together (:func:`raytrace.files.one_commit`)."""
    from ...film import write_image

    out = Path(out_exr)
    var_p, js_p = sidecar_paths(out)
    h, w = res.mean.shape[:2]
    hashes = input_hashes(scene)
    meta = {
        "scene": scene.path.name,
        "mitsuba_version": res.mitsuba_version,
        "variant": res.variant,
        "spp": res.spp,
        "batches": res.batches,
        "seconds": round(res.seconds, 3),
        "width": w,
        "height": h,
        "integrator": INTEGRATOR_NAME,
        "scene_sha256": hashes["scene"],
        "mesh_sha256": hashes["meshes"],
    }
    exr_meta = {
        "raytrace:reference": json.dumps({k: v for k, v in meta.items() if k != "mesh_sha256"}),
        "raytrace:spp": res.spp,
    }
    with one_commit():  # the three files: all new or all old
        write_image(out, res.mean, ["R", "G", "B"], metadata=exr_meta)
        write_image(var_p, res.variance, ["R", "G", "B"], metadata={"raytrace:spp": res.spp},
                    half=True)  # fmt: skip
        write_text(js_p, json.dumps(meta, indent=2, sort_keys=True) + "\n")
    for p in (out, var_p, js_p):
        os.chmod(p, 0o644)
