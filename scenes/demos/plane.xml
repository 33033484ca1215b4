<?xml version="1.0" encoding="UTF-8"?>
<!-- The seed report's plane demo (demo1): a textured plane under a point light. -->
<scene>
  <lights>
    <light type="POINT" posX="0" posY="1" posZ="1" />
  </lights>
  <group name="plane">
    <models>
      <model file="plane.3d" texture="textures/checker.png"> <!-- generator plane 2 4 plane.3d --> </model>
    </models>
  </group>
</scene>
