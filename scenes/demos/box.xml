<?xml version="1.0" encoding="UTF-8"?>
<!-- The seed report's box demo (demo6): a textured box (a die, in the box's 3x2 atlas)
     under a spot light. The seed gave no cutoff (OpenGL's 180 lights every direction);
     meshgen's demo gives 25 degrees so the spot shows. -->
<scene>
  <lights>
    <light type="SPOT" posX="0" posY="0" posZ="10" dirX="0" dirY="0" dirZ="-1" cutoff="25" />
  </lights>
  <group name="box">
    <rotate angle="-20" axisX="0" axisY="1" axisZ="0" />
    <models>
      <model file="box.3d" texture="textures/dice.png"> <!-- generator box 2 2 2 2 box.3d --> </model>
    </models>
  </group>
</scene>
