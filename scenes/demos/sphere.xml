<?xml version="1.0" encoding="UTF-8"?>
<!-- The seed report's sphere demo (demo3): a lit sphere with a material. The specular
     colour and shininess are meshgen's addition, to show a highlight. -->
<scene>
  <lights>
    <light type="POINT" posX="0" posY="10" posZ="10" />
  </lights>
  <group name="sphere">
    <rotate angle="-90" axisX="1" axisY="0" axisZ="0" />
    <models>
      <model file="sphere.3d" diffR="1" diffG="0.8" diffB="0" ambR="0.7" ambG="0.8" ambB="0"
             specR="1" specG="1" specB="1" shininess="64"> <!-- generator sphere 1 32 16 sphere.3d --> </model>
    </models>
  </group>
</scene>
