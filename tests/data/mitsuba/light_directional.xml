<?xml version="1.0"?>
<scene version="3.0.0">
    <emitter type="directional">
        <vector name="direction" x="0.3" y="-1" z="-0.5"/>
        <rgb name="irradiance" value="1.2, 1.2, 1.5"/>
    </emitter>
</scene>
