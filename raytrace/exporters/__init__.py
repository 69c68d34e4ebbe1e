"""Writing our scenes in other renderers' formats (``raytrace export``).

:mod:`.mitsuba`: a Mitsuba 3 XML scene of Mitsuba's own plugins, with the meshes as PLY
files, that ``mitsuba scene.xml`` (or ``mi.load_file``) renders; what has no exact Mitsuba
counterpart is written as the nearest one and said so (an XML comment at the element and a
line of the export's summary).  Reading Mitsuba 3 XML is :mod:`raytrace.scene.mitsuba_xml`.
"""

from .mitsuba import MitsubaExport, build_mitsuba, export_mitsuba

__all__ = ["MitsubaExport", "build_mitsuba", "export_mitsuba"]
