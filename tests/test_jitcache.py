"""The kernel cache folder follows every source file, not only a kernel's own."""

import os
import shutil
import subprocess
import sys

import pytest
from conftest import ROOT

from raytrace import jitcache


def test_key_changes_with_any_source_file(tmp_path):
    src = tmp_path / "pkg"
    shutil.copytree(jitcache.PACKAGE, src, ignore=shutil.ignore_patterns("__pycache__"))
    k0 = jitcache.source_key(src)
    assert k0 == jitcache.source_key(src) and len(k0) == 16
    # a module that kernels inline (not a kernel's own file) changes: a new key
    lights = src / "shading" / "lights.py"
    st = lights.stat()
    os.utime(lights, ns=(st.st_atime_ns, st.st_mtime_ns + 1_000_000))
    k1 = jitcache.source_key(src)
    assert k1 != k0
    tex = src / "shading" / "texture.py"
    tex.write_text(tex.read_text() + "\n")
    k2 = jitcache.source_key(src)
    assert k2 not in (k0, k1)
    # the command line and the scene loader are not compiled: editing them keeps the kernels
    (src / "cli" / "render.py").write_text("# edited\n")
    (src / "scene" / "load.py").write_text("# edited\n")
    assert jitcache.source_key(src) == k2


def test_numba_uses_the_keyed_folder_in_this_and_child_processes(tmp_path):
    import numba

    folder = os.environ["NUMBA_CACHE_DIR"]
    assert numba.config.CACHE_DIR == folder
    if os.environ.get("RAYTRACE_KERNEL_CACHE"):  # named outright (as a CI run may)
        assert folder == os.environ["RAYTRACE_KERNEL_CACHE"]
    else:
        assert os.path.basename(folder) == f"kernels-{jitcache.source_key()}"
    env = {k: v for k, v in os.environ.items() if k != "RAYTRACE_KERNEL_CACHE"}
    env["NUMBA_CACHE_DIR"] = str(tmp_path)
    code = "import raytrace, os; print(os.environ['NUMBA_CACHE_DIR'])"

    def child(e):
        return subprocess.run([sys.executable, "-c", code], env=e, capture_output=True,
                              text=True, cwd=ROOT, check=True).stdout.strip()  # fmt: skip

    first = child(env)
    assert first == str(tmp_path / f"kernels-{jitcache.source_key()}")
    # a grandchild inherits the folder instead of nesting another one inside it
    assert child(dict(env, NUMBA_CACHE_DIR=first)) == first
    assert child(dict(env, RAYTRACE_KERNEL_CACHE=str(tmp_path / "x"))) == str(tmp_path / "x")


def _module_file(path, level, module):
    base = path.parent
    for _ in range(level - 1):
        base = base.parent
    t = base.joinpath(*(module.split(".") if module else []))
    if t.with_suffix(".py").is_file():
        return t.with_suffix(".py")
    return t / "__init__.py" if (t / "__init__.py").is_file() else None


def _kernel_dependencies(path):
    """(defines a kernel?, the package files its kernels take names from)."""
    import ast

    tree = ast.parse(path.read_text())
    imported = {}
    for node in tree.body:
        if isinstance(node, ast.ImportFrom) and node.level > 0:
            src = _module_file(path, node.level, node.module)
            for a in node.names:
                sub = _module_file(path, node.level, ".".join(filter(None, [node.module, a.name])))
                imported[a.asname or a.name] = sub or src
    used, jitted = set(), False
    for node in ast.walk(tree):
        if isinstance(node, ast.FunctionDef) and any(
            "njit" in ast.dump(d) or "overload" in ast.dump(d) for d in node.decorator_list
        ):
            jitted = True
            used |= {imported[n.id] for n in ast.walk(node)
                     if isinstance(n, ast.Name) and imported.get(n.id)}  # fmt: skip
    return jitted, used


def test_the_key_covers_every_kernel_module_and_what_its_kernels_use():
    covered = {p.resolve() for p in jitcache.kernel_files()}
    need = set()
    for path in jitcache.PACKAGE.rglob("*.py"):
        jitted, used = _kernel_dependencies(path)
        if jitted:
            need |= {path.resolve()} | {u.resolve() for u in used}
    assert need and need <= covered, sorted(str(p) for p in need - covered)
    # and the check can fail: with a module the kernels inline left out, it does
    lights = (jitcache.PACKAGE / "shading" / "lights.py").resolve()
    assert not need <= covered - {lights}


def test_numba_set_up_is_timed_once_apart_from_the_geometry():
    code = (
        "from raytrace.renderer import Prepared\n"
        "from raytrace.scene import load_scene\n"
        "s = load_scene('scenes/whitted.toml')\n"
        "a, b = Prepared(s).timings, Prepared(s).timings\n"
        "print(a['numba'] > 0.0, b['numba'] == 0.0, a['numba'] > b['geometry'])\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         cwd=ROOT, check=True).stdout.split()  # fmt: skip
    # numba's target context is set up at the first compiled call (0.02 - 0.07 s with
    # the lean cache loads), the second build has none of it, and whitted's geometry (a
    # few ms) does not carry it
    assert out == ["True", "True", "True"]


def test_the_render_kernels_can_be_cached():
    """A kernel whose machine code holds a process's addresses (a ctypes pointer, such
    as numba.get_num_threads inside a kernel, or a large global array) is never written
    to the cache (numba only warns): every later process would compile it again.  The
    stratified and the adaptive kernels of a render must be free of them; the control
    is a kernel that reads the thread count inside itself."""
    import numba
    import numpy as np

    from raytrace.integrators import whitted as W
    from raytrace.renderer import render
    from raytrace.scene import load_scene
    from raytrace.scene.model import Adaptive

    scene = load_scene(ROOT / "scenes" / "whitted.toml")
    render(scene, width=8, height=6, spp=4)
    render(scene, width=8, height=6, adaptive=Adaptive(0.1, 1))
    for kernel in (W._render_rows, W._render_adaptive_rows):
        assert kernel.overloads, kernel
        for cres in kernel.overloads.values():
            assert not cres.library.has_dynamic_globals, kernel

    @numba.njit(parallel=True)
    def threads_inside(x):
        for i in numba.prange(numba.get_num_threads()):
            x[i % x.shape[0]] += 1.0
        return x

    threads_inside(np.zeros(4))
    assert any(c.library.has_dynamic_globals for c in threads_inside.overloads.values())


def test_the_threads_call_the_kernel_the_renderer_compiled():
    """The renderer compiles the kernel with an empty band array before the clock starts;
    its threads must call it with the same array type (contiguous int64), or each cold
    process compiles the kernel a second time while tracing and each warm one loads a
    second cache entry (a strided share of the bands did both: tracing 1.27 s instead
    of 0.23 s cold)."""
    from raytrace.integrators import whitted as W
    from raytrace.renderer import render
    from raytrace.scene import load_scene

    render(load_scene(ROOT / "scenes" / "whitted.toml"), width=24, height=16, spp=4)
    assert W._render_rows.signatures
    for sig in W._render_rows.signatures:
        assert sig[1].layout == "C" and sig[1].ndim == 1, sig[1]


_COMPILES = r"""
import json, sys
from numba.core import event, types
rec = event.RecordingListener()
event.register("numba:compile", rec)
if sys.argv[1] == "control":  # a variable that starts as a literal 0, passed on
    import numba
    @numba.njit
    def inner(i):
        return i + 1
    @numba.njit
    def outer(n):
        i = 0
        for _ in range(n):
            i = inner(i)
        return i
    outer(3)
else:
    from raytrace.renderer import render
    from raytrace.scene import load_scene
    from raytrace.scene.model import Adaptive
    scene = load_scene(sys.argv[1])
    render(scene, width=8, height=6, spp=4)
    render(scene, width=8, height=6, adaptive=Adaptive(0.1, 1))
seen = {}
for _, e in rec.buffer:
    if e.is_start:
        d = e.data["dispatcher"]
        name = f"{d.py_func.__module__}.{d.py_func.__qualname__}"
        args = tuple(e.data["args"])
        seen.setdefault(name, set()).add((str(args), str(tuple(types.unliteral(a) for a in args))))
# compiled for literal arguments and again for the same types unliteral (two literal
# values, such as the kernel variants, are two specialisations meant)
twice = {n: sorted(s) for n, s in seen.items()
         if any(a != u and (u, u) in s for a, u in s)}
print(json.dumps(twice))
"""


@pytest.mark.parametrize("what", ["control", "whitted.toml"])
def test_no_kernel_is_compiled_twice_for_a_literal_argument(what, tmp_path):
    """A variable that starts as a literal 0 (``m = 0`` then ``m += 1``) passed to a jitted
    function makes numba compile that function for ``Literal[int](0)`` and again for
    int64, though only the second is used: 0.3 s of a cold start for camera_ray alone,
    1.1 s for the adaptive kernel's ``_shade_camera_ray``.  A cold process (an empty
    kernel cache of its own) renders with both kernels; no function of ours may be
    compiled for two signatures that differ only in literal arguments.  The control, a
    toy kernel with that pattern, must be caught."""
    import json

    arg = what if what == "control" else str(ROOT / "scenes" / what)
    env = dict(os.environ, RAYTRACE_KERNEL_CACHE=str(tmp_path / "cache"))
    out = subprocess.run([sys.executable, "-c", _COMPILES, arg], env=env, capture_output=True,
                         text=True, cwd=ROOT, timeout=600)  # fmt: skip
    assert out.returncode == 0, out.stderr
    twice = json.loads(out.stdout.strip().splitlines()[-1])
    if what == "control":
        assert any(n.endswith("inner") for n in twice), twice
    else:
        ours = {n: s for n, s in twice.items() if n.startswith("raytrace.")}
        assert not ours, ours


_LEAN_CHILD = r"""
import sys
import numpy as np
from raytrace.renderer import render
from raytrace.scene import load_scene
from raytrace.scene.model import Adaptive
from raytrace.spd import render_spd
out = {}
for name, kw in [("whitted.toml", {}), ("shading.toml", {}), ("cornell.toml", {}),
                 ("whitted.toml", {"adaptive": Adaptive(0.1, 2)}),
                 ("teapot.toml", {"engine": "raster"}),
                 ("teapot.toml", {"engine": "raster", "visibility": "painter"})]:
    r = render(load_scene("scenes/" + name), width=40, height=30, spp=4, **kw)
    out[f"{name} {sorted(kw)}"] = r.film
out["spd"] = render_spd("scenes/spd/gears-s1.nff").film
np.savez(sys.argv[1], **out)
print("registries", "numba.np.linalg" in sys.modules, "numba.typed.typeddict" in sys.modules)
"""


def test_cached_kernels_load_without_numbas_whole_set_up_and_give_the_same_images(tmp_path):
    """jitcache.lean_cache_loads: a process whose kernels all come from the cache skips
    numba's registry refresh (the modules of numba features no kernel uses are never
    imported), and renders every kernel variant (stratified, adaptive, Gouraud, raster
    z-buffer and painter, the SPD protocol) bit-identically to a process that does
    numba's whole set-up (RAYTRACE_NUMBA_FULL_SETUP=1, the control)."""
    import numpy as np

    def child(out, **env):
        r = subprocess.run([sys.executable, "-c", _LEAN_CHILD, str(out)], capture_output=True,
                           text=True, cwd=ROOT, env={**os.environ, **env})  # fmt: skip
        assert r.returncode == 0, r.stderr[-3000:]
        return r.stdout.split()[-2:]

    child(tmp_path / "warm.npz")  # compiles what the cache lacks (a compile refreshes)
    lean = child(tmp_path / "lean.npz", RAYTRACE_NUMBA_FULL_SETUP="0")
    full = child(tmp_path / "full.npz", RAYTRACE_NUMBA_FULL_SETUP="1")
    assert lean == ["False", "False"], lean
    assert full == ["True", "True"], full
    a, b = np.load(tmp_path / "lean.npz"), np.load(tmp_path / "full.npz")
    assert sorted(a.files) == sorted(b.files) and len(a.files) == 7
    for k in a.files:
        assert np.array_equal(a[k], b[k], equal_nan=True), k
        assert np.isfinite(a[k]).all() and a[k].any(), k


def test_lean_loads_replace_only_the_method_they_know():
    """A numba whose ``Cache.load_overload`` no longer uses the names the lean loader
    relies on keeps its own method; the one it knows is replaced, once."""
    import types

    def known(self, sig, target_context):
        target_context.refresh()
        with self._guard_against_spurious_io_errors():
            return self._load_overload(sig, target_context)

    def other(self, sig, target_context):
        return self._load_overload_v2(sig, target_context)

    for method, replaced in ((known, True), (other, False)):
        mod = types.SimpleNamespace(Cache=type("Cache", (), {"load_overload": method}))
        assert jitcache._lean_loads(mod) is replaced
        assert (mod.Cache.load_overload is jitcache._lean_load_overload) is replaced
        assert jitcache._lean_loads(mod) is replaced  # a second call changes nothing
    assert jitcache._lean_loads(types.SimpleNamespace()) is False  # no Cache at all
    # and numba's own, in this process, is the replaced one
    import numba.core.caching

    assert numba.core.caching.Cache.load_overload is jitcache._lean_load_overload


def _setup_child(env):
    code = "from raytrace import jitcache; import os; jitcache.numba_setup(); print(os.environ['NUMBA_CACHE_DIR'])"  # noqa: E501
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          cwd=ROOT, env={**os.environ, **env})  # fmt: skip


def test_a_cache_folder_that_cannot_be_written_is_replaced_by_a_keyed_one(tmp_path):
    """numba, given a folder it cannot write, caches in the package's own __pycache__,
    which is not keyed by the sources (stale kernels, wrong images): configure() moves
    to a keyed folder under the temporary folder instead, and says so in one line."""
    import tempfile

    afile = tmp_path / "afile"
    afile.write_text("x")
    for bad in (afile, afile / "sub"):
        r = _setup_child({"RAYTRACE_KERNEL_CACHE": str(bad)})
        assert r.returncode == 0, r.stderr
        folder = r.stdout.strip().splitlines()[-1]
        assert folder.startswith(tempfile.gettempdir()), folder
        assert os.path.basename(folder) == f"kernels-{jitcache.source_key()}", folder
        lines = r.stderr.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith(f"{bad}: warning: the kernel cache")
    # the control: a folder that can be written is used as it is, without a word
    good = tmp_path / "good"
    r = _setup_child({"RAYTRACE_KERNEL_CACHE": str(good)})
    assert r.returncode == 0 and r.stdout.strip() == str(good) and r.stderr == ""


@pytest.mark.parametrize("damage", ["truncate index", "garble data", "empty data"])
def test_a_damaged_cache_entry_is_compiled_again_not_a_traceback(tmp_path, damage):
    env = {"RAYTRACE_KERNEL_CACHE": str(tmp_path / "k")}
    assert _setup_child(env).returncode == 0  # compiles and caches jitcache._ready
    kind = ".nbi" if "index" in damage else ".nbc"
    hit = list((tmp_path / "k").rglob(f"jitcache._ready-*{kind}"))
    assert hit
    for f in hit:
        data = f.read_bytes()
        f.write_bytes(data[:20] if "truncate" in damage else
                      b"" if "empty" in damage else os.urandom(200))  # fmt: skip
    r = _setup_child(env)
    assert r.returncode == 0, r.stderr
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and "the cached machine code of _ready cannot be read" in lines[0]
    again = _setup_child(env)  # the entry was written again: a clean load
    assert again.returncode == 0 and again.stderr == "", again.stderr
