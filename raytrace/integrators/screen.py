"""Screen-space triangles: the vertex layout shared by the scan converter
(:mod:`raytrace.integrators.raster`) and painter's algorithm
(:mod:`raytrace.integrators.painter`), and the one way both cut a triangle's edge.
"""

from numba import njit

#: Relative tolerance of the painter's plane-side and overlap tests (coordinates are
#: rescaled to ~image size first, so 1e-7 of that is far below a pixel).
PAINTER_EPS = 1e-7

# Raster triangle vertex layout: X, Y (raster), q (depth), w (1/h or 1), object-space
# barycentrics ob0..2 (perspective-correct), screen-linear barycentrics sb0..2.
V_X, V_Y, V_Q, V_W, V_OB, V_SB = 0, 1, 2, 3, 4, 7
VERTEX_WORDS = 10
# Packed camera for shading: perspective flag, eye, unit parallel ray direction, back,
# look_at, distance, |unnormalised parallel direction|.
CV_PERSP, CV_EYE, CV_DIR, CV_BACK, CV_LOOK, CV_DIST, CV_LEN = 0, 1, 4, 7, 10, 13, 14
CAMV_WORDS = 15


@njit(cache=True, inline="always")
def edge_vertex(a, b, t, out):
    """The vertex at ``t`` along the edge from vertex ``a`` to ``b`` ((VERTEX_WORDS,)
    each) into ``out``: X, Y, q, w and the screen-linear barycentrics linearly, the
    object-space barycentrics perspective-correctly (weighted by w)."""
    for w in range(VERTEX_WORDS):
        out[w] = a[w] + t * (b[w] - a[w])
    wa, wb = (1.0 - t) * a[V_W], t * b[V_W]
    for w in range(3):
        out[V_OB + w] = (wa * a[V_OB + w] + wb * b[V_OB + w]) / (wa + wb)
