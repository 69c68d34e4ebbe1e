<?xml version="1.0"?>
<scene version="3.0.0">
    <emitter type="spot">
        <transform name="to_world">
            <lookat origin="3, 4, 2" target="0, 0, 0" up="0, 1, 0"/>
        </transform>
        <rgb name="intensity" value="30, 25, 20"/>
        <float name="cutoff_angle" value="30"/>
    </emitter>
</scene>
