<?xml version="1.0" encoding="UTF-8"?>
<!-- The seed report's cone demo (demo5): a textured cone under a point light. -->
<scene>
  <lights>
    <light type="POINT" posX="0" posY="0" posZ="10" />
  </lights>
  <group name="cone">
    <rotate angle="-60" axisX="1" axisY="0" axisZ="1" />
    <models>
      <model file="cone.3d" texture="textures/cone_stripes.png"> <!-- generator cone 1 2 32 4 cone.3d --> </model>
    </models>
  </group>
</scene>
