<?xml version="1.0" encoding="UTF-8"?>
<!-- The seed report's torus demo (demo4): a textured torus under a directional light. -->
<scene>
  <lights>
    <light type="DIRECTIONAL" dirX="0" dirY="10" dirZ="10" />
  </lights>
  <group name="torus">
    <rotate angle="-90" axisX="1" axisY="0" axisZ="0" />
    <models>
      <model file="torus.3d" texture="textures/donut.png"> <!-- generator torus 1 0.4 48 24 torus.3d --> </model>
    </models>
  </group>
</scene>
