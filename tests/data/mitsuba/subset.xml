<?xml version="1.0" encoding="utf-8"?>
<!-- The Mitsuba 3 XML subset raytrace reads exactly (tests/test_mitsuba_xml.py renders it
     with Mitsuba and with raytrace and compares): defaults, $name, include, ref / id,
     every supported shape, BSDF and emitter.  Mitsuba: mitsuba -D cam=orthographic ... -->
<scene version="3.0.0">
    <default name="spp" value="16"/>
    <default name="cam" value="perspective"/>
    <default name="light" value="point"/>
    <default name="checks" value="4"/>

    <integrator type="direct"/>
    <include filename="sensor_$cam.xml"/>
    <include filename="materials.xml"/>
    <include filename="light_$light.xml"/>

    <shape type="rectangle" id="floor_shape">
        <transform name="to_world">
            <rotate x="1" angle="-90"/>
            <scale value="4"/>
        </transform>
        <ref id="floor"/>
    </shape>
    <shape type="sphere">
        <transform name="to_world">
            <scale value="0.6"/>
            <rotate y="1" angle="40"/>
            <translate x="-1.1" y="0.6" z="0"/>
        </transform>
        <ref id="floor"/>
    </shape>
    <shape type="sphere">
        <point name="center" x="1.6" y="0.25" z="1.4"/>
        <float name="radius" value="0.25"/>
        <boolean name="flip_normals" value="true"/>
        <ref id="red"/>
    </shape>
    <shape type="cube">
        <transform name="to_world">
            <scale x="0.4" y="0.5" z="0.4"/>
            <rotate y="1" angle="30"/>
            <translate value="1.1, 0.5, 0.2"/>
        </transform>
        <ref id="white"/>
    </shape>
    <shape type="cylinder">
        <point name="p0" x="-0.2" y="0" z="-1.4"/>
        <point name="p1" x="0.3" y="1.3" z="-1.1"/>
        <float name="radius" value="0.3"/>
        <ref id="floor"/>
    </shape>
    <shape type="disk">
        <transform name="to_world">
            <rotate y="1" angle="180"/>
            <scale value="0.35"/>
            <translate x="-0.2" y="1.7" z="-0.6"/>
        </transform>
        <boolean name="flip_normals" value="true"/>
        <ref id="red"/>
    </shape>
    <shape type="ply">
        <string name="filename" value="octahedron.ply"/>
        <transform name="to_world">
            <scale value="0.45"/>
            <translate x="0.15" y="0.45" z="1.2"/>
        </transform>
        <ref id="mix"/>
    </shape>
    <shape type="obj">
        <string name="filename" value="tetrahedron.obj"/>
        <boolean name="face_normals" value="true"/>
        <transform name="to_world">
            <scale value="0.3"/>
            <rotate x="1" y="1" z="0" angle="25"/>
            <translate x="-2" y="0.3" z="1.5"/>
        </transform>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.3, 0.5, 0.8"/>
        </bsdf>
    </shape>
</scene>
