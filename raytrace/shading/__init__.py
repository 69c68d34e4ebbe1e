"""Shading: what a surface and a light do to a ray, shared by every engine.

=================  ===========================================================================
module             holds
=================  ===========================================================================
``layout``         the packed material, light and object arrays (one set of field offsets,
                   one packer each) read by the ray tracer and the raster engine, and the
                   material's parameters as the Mitsuba plugin reads them
``brdf``           the illumination model's pieces: the normalised Phong lobe, exact
                   dielectric Fresnel, Snell refraction
``microfacet``     a microfacet width's Phong exponent and its inverse, and a rough
                   dielectric interface's reflectances (for the Mitsuba XML reader)
``texture``        texture coordinates of a hit and the checkerboard
``lights``         a light as seen from a point (``light_facing``), one light's terms and
                   shadow ray (``light_terms``, ``shadow_ray``) and the one sum over the
                   lights (``direct_light``) that the tracer (with shadow rays) and the raster
                   engine (unshadowed) both call
=================  ===========================================================================

The model itself is written out in README.md, "Illumination model".  A material's fields
and defaults are :class:`raytrace.scene.model.Material`; its packing is
:func:`layout.pack_materials`; nothing else names its fields.
"""
