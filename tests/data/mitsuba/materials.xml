<?xml version="1.0"?>
<!-- Included by subset.xml: the materials, by id. -->
<scene version="3.0.0">
    <texture type="checkerboard" id="checks">
        <rgb name="color0" value="0.8, 0.8, 0.75"/>
        <rgb name="color1" value="0.2 0.3 0.5"/>
        <transform name="to_uv">
            <scale x="$checks" y="$checks"/>
        </transform>
    </texture>
    <bsdf type="diffuse" id="floor">
        <ref name="reflectance" id="checks"/>
    </bsdf>
    <bsdf type="diffuse" id="red">
        <rgb name="reflectance" value="0.7, 0.15, 0.1"/>
    </bsdf>
    <bsdf type="twosided" id="white">
        <bsdf type="diffuse">
            <float name="reflectance" value="0.6"/>
        </bsdf>
    </bsdf>
    <bsdf type="blendbsdf" id="mix">
        <float name="weight" value="0.25"/>
        <bsdf type="diffuse">
            <rgb name="reflectance" value="0.2, 0.6, 0.3"/>
        </bsdf>
        <bsdf type="diffuse">
            <spectrum name="reflectance" value="0.9"/>
        </bsdf>
    </bsdf>
</scene>
