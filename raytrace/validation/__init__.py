"""Validation: every image checked against Mitsuba 3.

``reference`` renders a scene's reference with Mitsuba (our material as a Mitsuba BSDF
plugin, our Whitted transport as a Mitsuba integrator, the variant probed in a child
process); ``compare`` measures a render against a reference (HDR-FLIP, relative MSE,
a per-pixel Z-test against the reference's variance); ``report`` validates many scenes
and writes the HTML page.
"""
