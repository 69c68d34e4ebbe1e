"""Tuning constants read by the kernels, in one place, each with the reason for its value."""

#: Relative ray-origin offset: new rays start ``RAY_EPSILON * (unit + max |p_i|)`` off
#: the surface along the geometric normal, ``unit`` the scene's :func:`offset_unit`.
#: Embree intersects in float32 (about 6e-8 relative); hit points are recomputed in
#: float64 from the primitive (barycentric interpolation, or projection onto the sphere),
#: so 1e-5 is ~150x the float32 error of the vertices and still far below any feature
#: size the scenes use.
RAY_EPSILON = 1e-5

#: Shares of an exact sphere's |radius| and of an exact cone's size (axis length plus
#: larger radius) added to the offset's ``unit`` at a hit on one
#: (:func:`raytrace.integrators.whitted.hit_unit`).  Embree intersects spheres about their
#: centre and cone curves along their axis in float32, so its error on a ray leaving one
#: grows with the primitive's size.  Measured on ground spheres of radius 1e2 ... 1e6
#: under a point light (256x192, every ground pixel lit): 0.01 left 21 - 4,162 pixels in
#: shadow acne, 0.03 and 0.1 none; on the SPD rules' counts of a glass rod and a mirror
#: tube 100 times longer than wide, 0.3 and 0.5 of the cone's size still re-hit it, 1
#: gives the exact counts.  The sphere's share is 3x the least that held; it makes the
#: offset 1e-6 of the radius (0.1 units on a sphere of radius 1e5).  Shadow and mirror
#: rays that leave such a primitive outwards, or such a sphere inwards (a dome: they then
#: meet it at the far end of their chord, found in float64), use the plain offset and
#: skip Embree's hits on it instead (:func:`raytrace.integrators.whitted.shadow_unit`),
#: so contact shadows and reflections of smaller objects resting on it are kept.
SPHERE_OFFSET_SHARE = 0.1
CONE_OFFSET_SHARE = 1.0


def offset_unit(extent: float) -> float:
    """The ``unit`` of :data:`RAY_EPSILON`'s offset for a scene whose geometry's bounding
    box has diagonal ``extent`` (world units): 1, as in Mitsuba 3's ``spawn_ray`` (its
    ``1 + max |p_i|``), for a scene at least a unit across; the extent itself for a
    smaller one (0 or not finite: 1).  With 1 alone, a scene 10^-3 units across was off by
    3.5 % of its brightest pixel, and one 10^-6 across came out black: every shadow ray
    started outside the scene (sweep 11's scale test, tests/test_render.py)."""
    return min(1.0, extent) if 0.0 < extent < float("inf") else 1.0


#: Smallest size (bounding-box diagonal, world units) of a scene with triangles that
#: renders as it would at any larger scale: below it, products of lengths inside
#: Embree's float32 triangle test fall under float32's smallest normal number and are
#: flushed to 0, and hits are lost.  Measured (tests/test_render.py's scene of a sphere on
#: a box, 8.75 units across, scaled): the same image from 8.75e4 down to 8.75e-9 units
#: across, half its light lost at 8.75e-10; a sphere alone holds down to 2e-20.  A render
#: of a smaller scene with triangles warns.
MIN_TRIANGLE_SCENE = 1e-9

#: A reflection/refraction branch whose throughput (max over RGB) falls below this is
#: not traced.  The radiance lost is at most WEIGHT_CUTOFF times the largest radiance
#: seen along that branch: for scenes lit to radiance ~1 this is 1e-4, 10x below the
#: 8-bit PNG quantum and far below the reference comparison thresholds.
WEIGHT_CUTOFF = 1e-4

#: A branch's throughput (per channel) is held at or below this, so that the ray tree's
#: float64 arithmetic never overflows: every factor a throughput meets is bounded by the
#: scene limits (materials, lights and background at most ~1e9 each, a few of them per
#: term), so ``THROUGHPUT_MAX`` times them stays below 1e300, and a sum of up to 2^64
#: such terms stays finite.  Without it a weight of 1e6 between facing mirrors reached
#: inf by depth ~50, and inf times a zero term is NaN: a pixel brighter than anything
#: came out black.  Any throughput this large makes its pixel exceed float32 (3.4e38)
#: unless every term it meets is 0 (then it adds 0 either way), so the film is the same.
THROUGHPUT_MAX = 1e250

#: Hard cap on ``max_depth`` (the explicit ray stack is sized from it).
MAX_DEPTH_LIMIT = 64
#: Deepest adaptive subdivision (``[render] adaptive.max_level``): squares of 2^-6 of a
#: pixel a side, up to 65^2 = 4225 rays in a pixel
ADAPTIVE_MAX_LEVEL = 6

#: Rows per kernel call: the progress bar advances between calls.  Each call costs
#: one thread-pool dispatch (~20 us) and ends with the threads waiting for the slowest;
#: the rows of a call are dealt to the threads in turn (see renderer.render), which
#: balances them, so 64 rows lose little to either.
ROWS_PER_CHUNK = 64
