<?xml version="1.0" encoding="UTF-8"?>
<!-- The seed report's teapot demo: the Bezier teapot (Z-up, hence the -90 degrees about X),
     textured, with a white ambient colour. teapot.patch is meshgen's shipped copy of the
     course's file when it is not beside this scene. -->
<scene>
  <lights>
    <light type="POINT" posX="0" posY="10" posZ="10" />
  </lights>
  <group name="teapot">
    <rotate angle="-90" axisX="1" axisY="0" axisZ="0" />
    <models>
      <!-- an open surface whose handle meets the body at single points: validated so -->
      <model file="teapot.3d" texture="textures/porcelain.png" ambR="1" ambG="1" ambB="1"
             expect="open" known="NON_MANIFOLD_VERTICES"> <!-- generator patch teapot.patch 10 teapot.3d --> </model>
    </models>
  </group>
</scene>
