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
