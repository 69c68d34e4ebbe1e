"""Tuning constants read by the kernels, in one place, each with the reason for its value."""

#: Relative ray-origin offset: new rays start ``RAY_EPSILON * (1 + max |p_i|)`` off the
#: surface along the geometric normal.  Embree intersects in float32 (about 6e-8
#: relative); hit points are recomputed in float64 from the primitive (barycentric
#: interpolation, or projection onto the sphere), so 1e-5 is ~150x the float32 error
#: of the vertices and still far below any feature size the scenes use.
RAY_EPSILON = 1e-5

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
