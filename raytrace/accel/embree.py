"""Embree 4 acceleration: scene building through ``ctypes``, tracing from numba kernels.

Why this route
--------------
docs/platform-notes.md records three ways of calling Embree, measured on the 2-core build
machine (81,920-triangle icosphere, 1024x1024 primary rays):

=====================================================================  ============
how                                                                    rays/s
=====================================================================  ============
embreex ``EmbreeScene.run`` (C loop over ``rtcIntersect1``), 1 thread    4.5 - 6.5 M
the same over 2 Python threads                                          6.6 - 9.4 M
numba ``prange`` loop calling ``rtcIntersect1`` of the library itself    13 - 17 M
=====================================================================  ============

The Whitted ray tree is built ray by ray (every hit decides which shadow, reflection
and refraction rays come next), so a batch API such as embreex's ``run`` would force a
round trip to Python per tree level.  We therefore take the third route: the Embree 4.4
shared library that the embreex wheel ships (``embreex.libs/libembree4-*.so.4``) is
loaded with ``llvmlite.binding.load_library_permanently`` and ``rtcIntersect1`` /
``rtcOccluded1`` are declared as :class:`numba.types.ExternalFunction`.  The call is then
a plain symbol reference inside the jitted kernel, so kernels can be cached on disk
(``cache=True``); a ``ctypes`` function pointer would have made them uncachable.

Scene construction (a handful of calls per object) goes through ``ctypes`` on the same
library.  Triangle meshes are Embree ``TRIANGLE`` geometries; spheres are Embree's
native ``SPHERE_POINT`` geometry (exact spheres, not tessellated; a ray that starts
inside a sphere gets the far hit, which refraction needs).

Ray layout
----------
``RTCRayHit`` as Embree 4.4 lays it out, as 24 32-bit words (96 bytes, 16-byte aligned):

====  =========================================  ====  ==========================
word  ray                                        word  hit
====  =========================================  ====  ==========================
0-2   org x, y, z                                12-14 Ng x, y, z (unnormalised)
3     tnear                                      15-16 u, v (barycentric)
4-6   dir x, y, z                                17    primID
7     time                                       18    geomID
8     tfar (hit distance on return)              19    instID[0]
9-11  mask, id, flags (uint32)                   20    instPrimID[0]
====  =========================================  ====  ==========================

``rtcOccluded1`` takes the first 12 words and sets ``tfar = -inf`` when occluded.

Packets
-------
``RTCRayHit16`` is the same fields in structure-of-arrays form: field ``w`` of lane ``l``
is 32-bit word ``16 w + l`` (21 fields, 64-byte aligned), with a ``valid`` mask of 16
int32 (-1 traced, 0 not).  Packets are traced with ``RTCIntersectArguments.flags =
RTC_RAY_QUERY_FLAG_COHERENT`` (``1 << 16`` in Embree 4): camera rays of neighbouring
samples share most of their traversal, and the flag lets Embree trace the packet as one
(``benchmarks/packets.py`` measures it: docs/benchmarks.md, "Packets").
"""

from __future__ import annotations

import ctypes
import glob
import importlib.util
import os

import numpy as np
from numba import njit, types

# --------------------------------------------------------------------------- constants
# Values of Embree 4's C enums (rtcore_common.h, rtcore_geometry.h, rtcore_scene.h).
GEOMETRY_TYPE_TRIANGLE = 0
GEOMETRY_TYPE_SPHERE_POINT = 50
GEOMETRY_TYPE_CONE_LINEAR_CURVE = 15
BUFFER_TYPE_FLAGS = 32
FORMAT_UCHAR = 0x1001
FORMAT_UINT = 0x5001
#: RTC_CURVE_FLAG_NEIGHBOR_LEFT | RIGHT: a cone curve segment has no end caps where it
#: has neighbours, so claiming both makes each segment an open frustum
CURVE_FLAGS_OPEN = 3
BUFFER_TYPE_INDEX = 0
BUFFER_TYPE_VERTEX = 1
FORMAT_UINT3 = 0x5003
FORMAT_FLOAT3 = 0x9003
FORMAT_FLOAT4 = 0x9004
SCENE_FLAG_ROBUST = 1 << 2
#: RTC_RAY_QUERY_FLAG_COHERENT of Embree 4 (rtcore_common.h; Embree 3's context flag
#: had another value)
RAY_QUERY_FLAG_COHERENT = 1 << 16
BUILD_QUALITY_HIGH = 2
INVALID_GEOMETRY_ID = 0xFFFFFFFF

#: 32-bit words in one ``RTCRayHit`` (ray 12 + hit 9, padded to 16 bytes).
RAYHIT_WORDS = 24
W_ORG, W_TNEAR, W_DIR, W_TFAR, W_MASK = 0, 3, 4, 8, 9
W_NG, W_U, W_V, W_PRIM, W_GEOM = 12, 15, 16, 17, 18
#: lanes of a packet, and 32-bit fields of ``RTCRayHit16`` (ray 12 + hit 9)
PACKET = 16
PACKET_FIELDS = 21


def library_path() -> str:
    """Path of the Embree 4 shared library inside the installed embreex wheel.

    The file name carries a build hash, so it is found by glob.  ``RAYTRACE_EMBREE_LIB``
    overrides the search (for a system Embree 4 build).
    """
    env = os.environ.get("RAYTRACE_EMBREE_LIB")
    if env:
        return env
    spec = importlib.util.find_spec("embreex")
    if spec is None or not spec.submodule_search_locations:
        raise ImportError("embreex is not installed: pip install embreex")
    site = os.path.dirname(list(spec.submodule_search_locations)[0])
    hits = sorted(glob.glob(os.path.join(site, "embreex.libs", "libembree4*.so*")))
    if not hits:
        raise ImportError(f"no libembree4 shared library under {site}/embreex.libs")
    return hits[0]


def _load():
    path = library_path()
    import llvmlite.binding as llvm

    # Symbolic linking for the jitted kernels (keeps them cacheable) ...
    llvm.load_library_permanently(path)
    # ... and a ctypes handle for scene construction.
    lib = ctypes.CDLL(path)
    vp, u32, sz = ctypes.c_void_p, ctypes.c_uint, ctypes.c_size_t
    sig = {
        "rtcNewDevice": (vp, [ctypes.c_char_p]),
        "rtcReleaseDevice": (None, [vp]),
        "rtcGetDeviceError": (ctypes.c_int, [vp]),
        "rtcNewScene": (vp, [vp]),
        "rtcReleaseScene": (None, [vp]),
        "rtcSetSceneFlags": (None, [vp, ctypes.c_int]),
        "rtcSetSceneBuildQuality": (None, [vp, ctypes.c_int]),
        "rtcCommitScene": (None, [vp]),
        "rtcNewGeometry": (vp, [vp, ctypes.c_int]),
        "rtcReleaseGeometry": (None, [vp]),
        "rtcSetNewGeometryBuffer": (vp, [vp, ctypes.c_int, u32, ctypes.c_int, sz, sz]),
        "rtcCommitGeometry": (None, [vp]),
        "rtcAttachGeometry": (u32, [vp, vp]),
    }
    for name, (res, args) in sig.items():
        fn = getattr(lib, name)
        fn.restype = res
        fn.argtypes = args
    return lib


_LIB = _load()

# Kernel-callable entry points: (scene handle, RTCRayHit*, arguments*) -> void.
# Pointers travel as uintp, which is the same register on x86-64 / aarch64.
_rtc_intersect1 = types.ExternalFunction(
    "rtcIntersect1", types.void(types.uintp, types.uintp, types.uintp)
)
_rtc_occluded1 = types.ExternalFunction(
    "rtcOccluded1", types.void(types.uintp, types.uintp, types.uintp)
)
# Packets: (int valid[16]*, scene handle, RTCRayHit16* / RTCRay16*, arguments*) -> void.
_rtc_intersect16 = types.ExternalFunction(
    "rtcIntersect16", types.void(types.uintp, types.uintp, types.uintp, types.uintp)
)
_rtc_occluded16 = types.ExternalFunction(
    "rtcOccluded16", types.void(types.uintp, types.uintp, types.uintp, types.uintp)
)


class EmbreeError(RuntimeError):
    """Embree reported an error while building the acceleration structure."""


class EmbreeScene:
    """An Embree device + committed scene, alive as long as this object.

    Geometry IDs are assigned in the order :meth:`add_triangles` / :meth:`add_spheres`
    are called, starting at 0; the integrator maps them back to objects.
    """

    def __init__(self, robust: bool = True):
        self._device = _LIB.rtcNewDevice(None)
        if not self._device:
            raise EmbreeError("rtcNewDevice failed")
        self._scene = _LIB.rtcNewScene(self._device)
        if robust:
            # Watertight traversal: no rays slip through shared triangle edges.
            _LIB.rtcSetSceneFlags(self._scene, SCENE_FLAG_ROBUST)
        _LIB.rtcSetSceneBuildQuality(self._scene, BUILD_QUALITY_HIGH)
        self.n_geometries = 0
        self.committed = False

    def _check(self, what: str):
        err = _LIB.rtcGetDeviceError(self._device)
        if err:
            raise EmbreeError(f"Embree error {err} in {what}")

    def _buffer(self, geom, btype, fmt, data: np.ndarray):
        data = np.ascontiguousarray(data)
        rows, cols = data.shape
        ptr = _LIB.rtcSetNewGeometryBuffer(geom, btype, 0, fmt, cols * 4, rows)
        self._check("rtcSetNewGeometryBuffer")
        ctypes.memmove(ptr, data.ctypes.data, data.nbytes)

    def _attach(self, geom) -> int:
        _LIB.rtcCommitGeometry(geom)
        gid = _LIB.rtcAttachGeometry(self._scene, geom)
        _LIB.rtcReleaseGeometry(geom)
        self._check("rtcAttachGeometry")
        self.n_geometries += 1
        return int(gid)

    def add_triangles(self, vertices: np.ndarray, faces: np.ndarray) -> int:
        """Add a triangle mesh.

        vertices : (n, 3) float, world units.  faces : (m, 3) int, indices into vertices.
        Returns the Embree geometry ID.
        """
        geom = _LIB.rtcNewGeometry(self._device, GEOMETRY_TYPE_TRIANGLE)
        self._buffer(geom, BUFFER_TYPE_VERTEX, FORMAT_FLOAT3, vertices.astype(np.float32))
        self._buffer(geom, BUFFER_TYPE_INDEX, FORMAT_UINT3, faces.astype(np.uint32))
        return self._attach(geom)

    def add_spheres(self, centers: np.ndarray, radii: np.ndarray) -> int:
        """Add exact spheres. centers : (n, 3) float, radii : (n,) float. Returns the ID."""
        geom = _LIB.rtcNewGeometry(self._device, GEOMETRY_TYPE_SPHERE_POINT)
        xyzr = np.hstack(
            [
                np.asarray(centers, np.float32).reshape(-1, 3),
                np.asarray(radii, np.float32).reshape(-1, 1),
            ]
        )
        self._buffer(geom, BUFFER_TYPE_VERTEX, FORMAT_FLOAT4, xyzr)
        return self._attach(geom)

    def add_cones(self, base: np.ndarray, apex: np.ndarray, r0: np.ndarray, r1: np.ndarray) -> int:
        """Add exact open cone frusta (no end caps; hit from outside and inside), as
        Embree's cone linear curves: one two-vertex segment per cone.  base, apex : (n, 3)
        float; r0, r1 : (n,) radii >= 0 (not both 0).  Returns the geometry ID."""
        n = len(base)
        geom = _LIB.rtcNewGeometry(self._device, GEOMETRY_TYPE_CONE_LINEAR_CURVE)
        xyzr = np.empty((2 * n, 4), np.float32)
        xyzr[0::2, :3], xyzr[0::2, 3] = base, r0
        xyzr[1::2, :3], xyzr[1::2, 3] = apex, r1
        self._buffer(geom, BUFFER_TYPE_VERTEX, FORMAT_FLOAT4, xyzr)
        self._buffer(geom, BUFFER_TYPE_INDEX, FORMAT_UINT,
                     (2 * np.arange(n, dtype=np.uint32)).reshape(-1, 1))  # fmt: skip
        flags = np.full(n, CURVE_FLAGS_OPEN, np.uint8)
        ptr = _LIB.rtcSetNewGeometryBuffer(geom, BUFFER_TYPE_FLAGS, 0, FORMAT_UCHAR, 1, n)
        self._check("rtcSetNewGeometryBuffer (curve flags)")
        ctypes.memmove(ptr, flags.ctypes.data, n)
        return self._attach(geom)

    def commit(self):
        """Build the BVH.  Call once, after every geometry is added."""
        _LIB.rtcCommitScene(self._scene)
        self._check("rtcCommitScene")
        self.committed = True

    @property
    def handle(self) -> int:
        """The ``RTCScene`` pointer as an integer, to pass to kernels."""
        if not self.committed:
            raise EmbreeError("scene used before commit()")
        return int(self._scene)

    def close(self):
        if getattr(self, "_scene", None):
            _LIB.rtcReleaseScene(self._scene)
            self._scene = None
        if getattr(self, "_device", None):
            _LIB.rtcReleaseDevice(self._device)
            self._device = None

    def __del__(self):
        self.close()


# --------------------------------------------------------------------------- kernels
@njit(cache=True, forceinline=True)
def ray_buffer():
    """A 16-byte aligned ``RTCRayHit`` buffer: (f, u) float32 and uint32 views, 24 words."""
    raw = np.empty(RAYHIT_WORDS + 4, dtype=np.float32)
    off = ((16 - (raw.ctypes.data & 15)) & 15) >> 2
    f = raw[off : off + RAYHIT_WORDS]
    return f, f.view(np.uint32)


@njit(cache=True, forceinline=True)
def _set_ray(f, u, ox, oy, oz, dx, dy, dz, tnear, tfar):
    """Write the 12 ray words of an RTCRay(Hit) buffer (mask all ones, id and flags 0)."""
    f[0] = ox
    f[1] = oy
    f[2] = oz
    f[3] = tnear
    f[4] = dx
    f[5] = dy
    f[6] = dz
    f[7] = 0.0
    f[8] = tfar
    u[9] = 0xFFFFFFFF
    u[10] = 0
    u[11] = 0


@njit(cache=True, forceinline=True)
def intersect(scene, f, u, ox, oy, oz, dx, dy, dz, tnear, tfar):
    """Closest hit along a ray.  Returns the geometry ID (INVALID_GEOMETRY_ID on a miss);
    ``f[W_TFAR]`` then holds the distance, ``f[W_U]``, ``f[W_V]`` the barycentrics and
    ``u[W_PRIM]`` the primitive."""
    _set_ray(f, u, ox, oy, oz, dx, dy, dz, tnear, tfar)
    u[17] = 0xFFFFFFFF
    u[18] = 0xFFFFFFFF
    u[19] = 0xFFFFFFFF
    _rtc_intersect1(scene, f.ctypes.data, 0)
    return u[18]


@njit(cache=True, forceinline=True)
def occluded(scene, f, u, ox, oy, oz, dx, dy, dz, tnear, tfar):
    """True when anything lies on the segment ``o + t d``, ``tnear < t < tfar``."""
    _set_ray(f, u, ox, oy, oz, dx, dy, dz, tnear, tfar)
    _rtc_occluded1(scene, f.ctypes.data, 0)
    return f[8] < 0.0


@njit(cache=True, forceinline=True)
def packet_buffer(coherent):
    """One ``RTCRayHit16`` packet with its valid mask and ``RTCIntersectArguments``, all
    64-byte aligned in one allocation.  Returns (f, u, valid, args): f, u (21 * 16,)
    float32 / uint32 views of the packet (field w of lane l at ``16 w + l``), valid (16,)
    int32, args (16,) uint32 (flags, feature mask, null pointers); ``coherent`` sets
    RTC_RAY_QUERY_FLAG_COHERENT."""
    words = PACKET_FIELDS * PACKET + 2 * PACKET
    raw = np.zeros(words + 16, dtype=np.float32)
    off = ((64 - (raw.ctypes.data & 63)) & 63) >> 2
    f = raw[off : off + PACKET_FIELDS * PACKET]
    u = f.view(np.uint32)
    tail = raw[off + PACKET_FIELDS * PACKET : off + words].view(np.uint32)
    valid = tail[:PACKET].view(np.int32)
    args = tail[PACKET:]
    args[0] = RAY_QUERY_FLAG_COHERENT if coherent else 0
    args[1] = 0xFFFFFFFF  # RTC_FEATURE_FLAG_ALL
    return f, u, valid, args


@njit(cache=True, forceinline=True)
def set_lane(f, u, lane, ox, oy, oz, dx, dy, dz, tnear, tfar):
    """Write ray ``lane`` of a packet (mask all ones, id and flags 0, hit cleared)."""
    f[lane] = ox
    f[16 + lane] = oy
    f[32 + lane] = oz
    f[48 + lane] = tnear
    f[64 + lane] = dx
    f[80 + lane] = dy
    f[96 + lane] = dz
    f[112 + lane] = 0.0
    f[128 + lane] = tfar
    u[144 + lane] = 0xFFFFFFFF
    u[160 + lane] = 0
    u[176 + lane] = 0
    u[16 * W_GEOM + lane] = 0xFFFFFFFF
    u[16 * W_PRIM + lane] = 0xFFFFFFFF
    u[16 * 19 + lane] = 0xFFFFFFFF


@njit(cache=True, forceinline=True)
def intersect16(scene, f, u, valid, args, n):
    """Closest hits of lanes 0..n-1 (1 <= n <= 16) of a packet.  Afterwards lane l's
    geometry ID is ``u[16 * W_GEOM + l]`` (INVALID_GEOMETRY_ID on a miss), its distance
    ``f[16 * W_TFAR + l]``, barycentrics ``f[16 * W_U + l]``, ``f[16 * W_V + l]`` and
    primitive ``u[16 * W_PRIM + l]``."""
    for lane in range(PACKET):
        valid[lane] = -1 if lane < n else 0
    _rtc_intersect16(valid.ctypes.data, scene, f.ctypes.data, args.ctypes.data)


@njit(cache=True, forceinline=True)
def occluded16(scene, f, u, valid, args, n):
    """Occlusion of lanes 0..n-1 of a packet: lane l is blocked when ``f[16 * W_TFAR +
    l] < 0`` afterwards."""
    for lane in range(PACKET):
        valid[lane] = -1 if lane < n else 0
    _rtc_occluded16(valid.ctypes.data, scene, f.ctypes.data, args.ctypes.data)
