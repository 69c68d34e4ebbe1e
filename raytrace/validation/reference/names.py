"""The names our Mitsuba plugins register under (one place, read by the converter and
the plugins, importing no Mitsuba)."""

#: The material BSDF (:mod:`.bsdf`).
BSDF_NAME = "raytrace_whitted"
#: The Whitted integrator (:mod:`.integrator`).
INTEGRATOR_NAME = "raytrace_whitted_integrator"
