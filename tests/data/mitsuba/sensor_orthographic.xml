<?xml version="1.0"?>
<scene version="3.0.0">
    <sensor type="orthographic">
        <transform name="to_world">
            <scale x="3.2" y="3.2"/>
            <lookat origin="3, 4, 5" target="0, 0.5, 0" up="0, 1, 0"/>
        </transform>
        <sampler type="independent">
            <integer name="sample_count" value="$spp"/>
        </sampler>
        <film type="hdrfilm">
            <integer name="width" value="64"/>
            <integer name="height" value="48"/>
            <rfilter type="box"/>
        </film>
    </sensor>
</scene>
