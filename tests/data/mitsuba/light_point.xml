<?xml version="1.0"?>
<scene version="3.0.0">
    <emitter type="point">
        <point name="position" x="-2" y="5" z="3"/>
        <rgb name="intensity" value="40, 40, 40"/>
    </emitter>
</scene>
