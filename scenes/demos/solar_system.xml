<?xml version="1.0" encoding="UTF-8"?>
<!-- The meshgen dynamic solar system demo, made by scenes/demos/solar.py
     (python -m meshgen.scenes.demos.solar); see that module for what it holds.
     Every period divides 240 s, so the whole scene loops every 240 s. -->
<scene>
  <camera>
    <position x="0" y="50" z="120" />
    <lookAt x="0" y="0" z="0" />
    <up x="0" y="1" z="0" />
    <projection fov="45" near="0.5" far="1000" />
  </camera>
  <lights>
    <light type="POINT" posX="0" posY="0" posZ="0" />
  </lights>
  <group name="Sun">
    <rotate angle="7.25" axisX="0" axisY="0" axisZ="1" />
    <rotate time="24" axisX="0" axisY="1" axisZ="0" />
    <scale X="3.5" Y="3.5" Z="3.5" />
    <models>
      <model file="sphere.3d" texture="textures/sun.png" emisR="1" emisG="1" emisB="1">
        <!-- generator sphere 1 32 16 sphere.3d -->
      </model>
    </models>
  </group>
  <group name="Mercury">
    <translate time="8">
      <point X="12.843" Y="0" Z="0" />
      <point X="11.8654" Y="0.599" Z="-4.8782" />
      <point X="9.0814" Y="1.1067" Z="-9.0137" />
      <point X="4.9148" Y="1.446" Z="-11.777" />
      <point X="0" Y="1.5652" Z="-12.7473" />
      <point X="-4.9148" Y="1.446" Z="-11.777" />
      <point X="-9.0814" Y="1.1067" Z="-9.0137" />
      <point X="-11.8654" Y="0.599" Z="-4.8782" />
      <point X="-12.843" Y="0" Z="0" />
      <point X="-11.8654" Y="-0.599" Z="4.8782" />
      <point X="-9.0814" Y="-1.1067" Z="9.0137" />
      <point X="-4.9148" Y="-1.446" Z="11.777" />
      <point X="0" Y="-1.5652" Z="12.7473" />
      <point X="4.9148" Y="-1.446" Z="11.777" />
      <point X="9.0814" Y="-1.1067" Z="9.0137" />
      <point X="11.8654" Y="-0.599" Z="4.8782" />
    </translate>
    <group name="Mercury_system">
      <group name="Mercury_body">
        <rotate time="16" axisX="0" axisY="1" axisZ="0" />
        <scale X="0.3094" Y="0.3094" Z="0.3094" />
        <models>
          <model file="sphere.3d" texture="textures/mercury.png">
            <!-- generator sphere 1 32 16 sphere.3d -->
          </model>
        </models>
      </group>
    </group>
  </group>
  <group name="Venus">
    <translate time="12">
      <point X="-11.3232" Y="0.6149" Z="-10.3503" />
      <point X="-14.4292" Y="0.3111" Z="-5.2368" />
      <point X="-15.3384" Y="-0.04" Z="0.6739" />
      <point X="-13.9125" Y="-0.3851" Z="6.482" />
      <point X="-10.3685" Y="-0.6715" Z="11.3033" />
      <point X="-5.2461" Y="-0.8557" Z="14.4038" />
      <point X="0.6751" Y="-0.9097" Z="15.3114" />
      <point X="6.4934" Y="-0.8251" Z="13.888" />
      <point X="11.3232" Y="-0.6149" Z="10.3503" />
      <point X="14.4292" Y="-0.3111" Z="5.2368" />
      <point X="15.3384" Y="0.04" Z="-0.6739" />
      <point X="13.9125" Y="0.3851" Z="-6.482" />
      <point X="10.3685" Y="0.6715" Z="-11.3033" />
      <point X="5.2461" Y="0.8557" Z="-14.4038" />
      <point X="-0.6751" Y="0.9097" Z="-15.3114" />
      <point X="-6.4934" Y="0.8251" Z="-13.888" />
    </translate>
    <group name="Venus_system">
      <rotate angle="177.4" axisX="0" axisY="0" axisZ="1" />
      <group name="Venus_body">
        <rotate time="24" axisX="0" axisY="1" axisZ="0" />
        <scale X="0.4871" Y="0.4871" Z="0.4871" />
        <models>
          <model file="sphere.3d" texture="textures/venus.png">
            <!-- generator sphere 1 32 16 sphere.3d -->
          </model>
        </models>
      </group>
    </group>
  </group>
  <group name="Earth">
    <translate time="16">
      <point X="1.4935" Y="0" Z="16.9343" />
      <point X="7.8603" Y="0" Z="15.0737" />
      <point X="13.0304" Y="0" Z="10.9183" />
      <point X="16.2168" Y="0" Z="5.1007" />
      <point X="16.9343" Y="0" Z="-1.4935" />
      <point X="15.0737" Y="0" Z="-7.8603" />
      <point X="10.9183" Y="0" Z="-13.0304" />
      <point X="5.1007" Y="0" Z="-16.2168" />
      <point X="-1.4935" Y="0" Z="-16.9343" />
      <point X="-7.8603" Y="0" Z="-15.0737" />
      <point X="-13.0304" Y="0" Z="-10.9183" />
      <point X="-16.2168" Y="0" Z="-5.1007" />
      <point X="-16.9343" Y="0" Z="1.4935" />
      <point X="-15.0737" Y="0" Z="7.8603" />
      <point X="-10.9183" Y="0" Z="13.0304" />
      <point X="-5.1007" Y="0" Z="16.2168" />
    </translate>
    <group name="Earth_system">
      <rotate angle="23.4" axisX="0" axisY="0" axisZ="1" />
      <group name="Earth_body">
        <rotate time="2" axisX="0" axisY="1" axisZ="0" />
        <scale X="0.5" Y="0.5" Z="0.5" />
        <models>
          <model file="sphere.3d" texture="textures/earth.png">
            <!-- generator sphere 1 32 16 sphere.3d -->
          </model>
        </models>
      </group>
      <group name="Moon">
        <rotate time="6" axisX="0" axisY="1" axisZ="0" />
        <translate X="1" Y="0" Z="0" />
        <scale X="0.13" Y="0.13" Z="0.13" />
        <models>
          <model file="sphere.3d" texture="textures/moon.png">
            <!-- generator sphere 1 32 16 sphere.3d -->
          </model>
        </models>
      </group>
    </group>
  </group>
  <group name="Mars">
    <translate time="20">
      <point X="11.903" Y="0.5154" Z="-15.5374" />
      <point X="5.0478" Y="0.6272" Z="-18.9073" />
      <point X="-2.576" Y="0.6435" Z="-19.3987" />
      <point X="-9.8075" Y="0.5619" Z="-16.9368" />
      <point X="-15.546" Y="0.3946" Z="-11.8965" />
      <point X="-18.9177" Y="0.1674" Z="-5.045" />
      <point X="-19.4094" Y="-0.0854" Z="2.5746" />
      <point X="-16.9461" Y="-0.3252" Z="9.8021" />
      <point X="-11.903" Y="-0.5154" Z="15.5374" />
      <point X="-5.0478" Y="-0.6272" Z="18.9073" />
      <point X="2.576" Y="-0.6435" Z="19.3987" />
      <point X="9.8075" Y="-0.5619" Z="16.9368" />
      <point X="15.546" Y="-0.3946" Z="11.8965" />
      <point X="18.9177" Y="-0.1674" Z="5.045" />
      <point X="19.4094" Y="0.0854" Z="-2.5746" />
      <point X="16.9461" Y="0.3252" Z="-9.8021" />
    </translate>
    <group name="Mars_system">
      <rotate angle="25.2" axisX="0" axisY="0" axisZ="1" />
      <group name="Mars_body">
        <rotate time="2" axisX="0" axisY="1" axisZ="0" />
        <scale X="0.3647" Y="0.3647" Z="0.3647" />
        <models>
          <model file="sphere.3d" texture="textures/mars.png">
            <!-- generator sphere 1 32 16 sphere.3d -->
          </model>
        </models>
      </group>
      <group name="Phobos">
        <rotate time="2" axisX="0" axisY="1" axisZ="0" />
        <translate X="0.6" Y="0" Z="0" />
        <scale X="0.05" Y="0.05" Z="0.05" />
        <models>
          <model file="sphere.3d" texture="textures/phobos.png">
            <!-- generator sphere 1 32 16 sphere.3d -->
          </model>
        </models>
      </group>
      <group name="Deimos">
        <rotate time="5" axisX="0" axisY="1" axisZ="0" />
        <translate X="0.8" Y="0" Z="0" />
        <scale X="0.04" Y="0.04" Z="0.04" />
        <models>
          <model file="sphere.3d" texture="textures/deimos.png">
            <!-- generator sphere 1 32 16 sphere.3d -->
          </model>
        </models>
      </group>
    </group>
  </group>
  <group name="Jupiter">
    <translate time="40">
      <point X="-30.6041" Y="-0.1234" Z="5.439" />
      <point X="-26.1925" Y="-0.3797" Z="16.7336" />
      <point X="-17.7934" Y="-0.5782" Z="25.4807" />
      <point X="-6.6854" Y="-0.6887" Z="30.3486" />
      <point X="5.4404" Y="-0.6943" Z="30.5962" />
      <point X="16.7379" Y="-0.5942" Z="26.1858" />
      <point X="25.4873" Y="-0.4037" Z="17.7888" />
      <point X="30.3564" Y="-0.1517" Z="6.6837" />
      <point X="30.6041" Y="0.1234" Z="-5.439" />
      <point X="26.1925" Y="0.3797" Z="-16.7336" />
      <point X="17.7934" Y="0.5782" Z="-25.4807" />
      <point X="6.6854" Y="0.6887" Z="-30.3486" />
      <point X="-5.4404" Y="0.6943" Z="-30.5962" />
      <point X="-16.7379" Y="0.5942" Z="-26.1858" />
      <point X="-25.4873" Y="0.4037" Z="-17.7888" />
      <point X="-30.3564" Y="0.1517" Z="-6.6837" />
    </translate>
    <group name="Jupiter_system">
      <rotate angle="3.1" axisX="0" axisY="0" axisZ="1" />
      <group name="Jupiter_body">
        <rotate time="1" axisX="0" axisY="1" axisZ="0" />
        <scale X="1.6741" Y="1.6741" Z="1.6741" />
        <models>
          <model file="sphere.3d" texture="textures/jupiter.png">
            <!-- generator sphere 1 32 16 sphere.3d -->
          </model>
        </models>
      </group>
      <group name="Io">
        <rotate time="3" axisX="0" axisY="1" axisZ="0" />
        <translate X="2.2" Y="0" Z="0" />
        <scale X="0.12" Y="0.12" Z="0.12" />
        <models>
          <model file="sphere.3d" texture="textures/io.png">
            <!-- generator sphere 1 32 16 sphere.3d -->
          </model>
        </models>
      </group>
      <group name="Europa">
        <rotate time="6" axisX="0" axisY="1" axisZ="0" />
        <translate X="2.6" Y="0" Z="0" />
        <scale X="0.11" Y="0.11" Z="0.11" />
        <models>
          <model file="sphere.3d" texture="textures/europa.png">
            <!-- generator sphere 1 32 16 sphere.3d -->
          </model>
        </models>
      </group>
      <group name="Ganymede">
        <rotate time="12" axisX="0" axisY="1" axisZ="0" />
        <translate X="3.2" Y="0" Z="0" />
        <scale X="0.17" Y="0.17" Z="0.17" />
        <models>
          <model file="sphere.3d" texture="textures/ganymede.png">
            <!-- generator sphere 1 32 16 sphere.3d -->
          </model>
        </models>
      </group>
      <group name="Callisto">
        <rotate time="30" axisX="0" axisY="1" axisZ="0" />
        <translate X="3.9" Y="0" Z="0" />
        <scale X="0.16" Y="0.16" Z="0.16" />
        <models>
          <model file="sphere.3d" texture="textures/callisto.png">
            <!-- generator sphere 1 32 16 sphere.3d -->
          </model>
        </models>
      </group>
    </group>
  </group>
  <group name="Saturn">
    <translate time="60">
      <point X="33.8126" Y="-0.936" Z="21.4377" />
      <point X="39.4504" Y="-0.3003" Z="6.8786" />
      <point X="39.0823" Y="0.3811" Z="-8.7276" />
      <point X="32.7642" Y="1.0044" Z="-23.0052" />
      <point X="21.4581" Y="1.4749" Z="-33.7804" />
      <point X="6.8852" Y="1.7208" Z="-39.4129" />
      <point X="-8.7359" Y="1.7047" Z="-39.0451" />
      <point X="-23.0271" Y="1.4292" Z="-32.733" />
      <point X="-33.8126" Y="0.936" Z="-21.4377" />
      <point X="-39.4504" Y="0.3003" Z="-6.8786" />
      <point X="-39.0823" Y="-0.3811" Z="8.7276" />
      <point X="-32.7642" Y="-1.0044" Z="23.0052" />
      <point X="-21.4581" Y="-1.4749" Z="33.7804" />
      <point X="-6.8852" Y="-1.7208" Z="39.4129" />
      <point X="8.7359" Y="-1.7047" Z="39.0451" />
      <point X="23.0271" Y="-1.4292" Z="32.733" />
    </translate>
    <group name="Saturn_system">
      <rotate angle="26.7" axisX="0" axisY="0" axisZ="1" />
      <group name="Saturn_body">
        <rotate time="1" axisX="0" axisY="1" axisZ="0" />
        <scale X="1.537" Y="1.537" Z="1.537" />
        <models>
          <model file="sphere.3d" texture="textures/saturn.png">
            <!-- generator sphere 1 32 16 sphere.3d -->
          </model>
        </models>
      </group>
      <group name="Saturn_ring">
        <scale X="1.537" Y="0.03074" Z="1.537" />
        <models>
          <model file="ring.3d" texture="textures/saturn_ring.png">
            <!-- generator torus 2 0.6 64 16 ring.3d -->
          </model>
        </models>
      </group>
      <group name="Rhea">
        <rotate time="8" axisX="0" axisY="1" axisZ="0" />
        <translate X="4.2" Y="0" Z="0" />
        <scale X="0.08" Y="0.08" Z="0.08" />
        <models>
          <model file="sphere.3d" texture="textures/rhea.png">
            <!-- generator sphere 1 32 16 sphere.3d -->
          </model>
        </models>
      </group>
      <group name="Titan">
        <rotate time="16" axisX="0" axisY="1" axisZ="0" />
        <translate X="4.5" Y="0" Z="0" />
        <scale X="0.2" Y="0.2" Z="0.2" />
        <models>
          <model file="sphere.3d" texture="textures/titan.png">
            <!-- generator sphere 1 32 16 sphere.3d -->
          </model>
        </models>
      </group>
    </group>
  </group>
  <group name="Uranus">
    <translate time="120">
      <point X="-14.1375" Y="0.7305" Z="-52.3182" />
      <point X="-33.0846" Y="0.5994" Z="-42.926" />
      <point X="-46.9949" Y="0.377" Z="-26.9988" />
      <point X="-53.7506" Y="0.0972" Z="-6.9612" />
      <point X="-52.3233" Y="-0.1974" Z="14.1361" />
      <point X="-42.9302" Y="-0.4619" Z="33.0814" />
      <point X="-27.0014" Y="-0.6562" Z="46.9903" />
      <point X="-6.9619" Y="-0.7505" Z="53.7454" />
      <point X="14.1375" Y="-0.7305" Z="52.3182" />
      <point X="33.0846" Y="-0.5994" Z="42.926" />
      <point X="46.9949" Y="-0.377" Z="26.9988" />
      <point X="53.7506" Y="-0.0972" Z="6.9612" />
      <point X="52.3233" Y="0.1974" Z="-14.1361" />
      <point X="42.9302" Y="0.4619" Z="-33.0814" />
      <point X="27.0014" Y="0.6562" Z="-46.9903" />
      <point X="6.9619" Y="0.7505" Z="-53.7454" />
    </translate>
    <group name="Uranus_system">
      <rotate angle="97.8" axisX="0" axisY="0" axisZ="1" />
      <group name="Uranus_body">
        <rotate time="1.5" axisX="0" axisY="1" axisZ="0" />
        <scale X="1.0012" Y="1.0012" Z="1.0012" />
        <models>
          <model file="sphere.3d" texture="textures/uranus.png">
            <!-- generator sphere 1 32 16 sphere.3d -->
          </model>
        </models>
      </group>
    </group>
  </group>
  <group name="Neptune">
    <translate time="240">
      <point X="-30.47" Y="-1.8496" Z="58.8541" />
      <point X="-5.617" Y="-2.075" Z="66.0287" />
      <point X="20.0911" Y="-1.9846" Z="63.151" />
      <point X="42.7406" Y="-1.592" Z="50.6592" />
      <point X="58.8832" Y="-0.9571" Z="30.455" />
      <point X="66.0613" Y="-0.1764" Z="5.6142" />
      <point X="63.1822" Y="0.6311" Z="-20.0812" />
      <point X="50.6842" Y="1.3425" Z="-42.7195" />
      <point X="30.47" Y="1.8496" Z="-58.8541" />
      <point X="5.617" Y="2.075" Z="-66.0287" />
      <point X="-20.0911" Y="1.9846" Z="-63.151" />
      <point X="-42.7406" Y="1.592" Z="-50.6592" />
      <point X="-58.8832" Y="0.9571" Z="-30.455" />
      <point X="-66.0613" Y="0.1764" Z="-5.6142" />
      <point X="-63.1822" Y="-0.6311" Z="20.0812" />
      <point X="-50.6842" Y="-1.3425" Z="42.7195" />
    </translate>
    <group name="Neptune_system">
      <rotate angle="28.3" axisX="0" axisY="0" axisZ="1" />
      <group name="Neptune_body">
        <rotate time="1.5" axisX="0" axisY="1" axisZ="0" />
        <scale X="0.9849" Y="0.9849" Z="0.9849" />
        <models>
          <model file="sphere.3d" texture="textures/neptune.png">
            <!-- generator sphere 1 32 16 sphere.3d -->
          </model>
        </models>
      </group>
      <group name="Triton">
        <rotate time="10" axisX="0" axisY="-1" axisZ="0" />
        <translate X="1.6" Y="0" Z="0" />
        <scale X="0.1" Y="0.1" Z="0.1" />
        <models>
          <model file="sphere.3d" texture="textures/triton.png">
            <!-- generator sphere 1 32 16 sphere.3d -->
          </model>
        </models>
      </group>
    </group>
  </group>
  <group name="Asteroid_belt">
    <group name="Belt_inner">
      <rotate time="48" axisX="0" axisY="1" axisZ="0" />
      <group name="asteroid_003">
        <translate X="-12.6946" Y="-0.34" Z="19.2581" />
        <rotate angle="96.28" axisX="-0.438" axisY="-0.255" axisZ="-0.228" />
        <scale X="0.056" Y="0.0836" Z="0.0559" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_004">
        <translate X="18.7716" Y="-0.4242" Z="-13.8374" />
        <rotate angle="95.99" axisX="0.407" axisY="-1.271" axisZ="-0.931" />
        <scale X="0.1085" Y="0.08" Z="0.0998" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_006">
        <translate X="14.8931" Y="0.6514" Z="-16.6218" />
        <rotate angle="185.59" axisX="-0.574" axisY="-0.834" axisZ="-0.058" />
        <scale X="0.0582" Y="0.0509" Z="0.0496" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_010">
        <translate X="-16.154" Y="0.056" Z="-16.8331" />
        <rotate angle="159.83" axisX="-0.41" axisY="-0.325" axisZ="-0.515" />
        <scale X="0.0869" Y="0.1611" Z="0.0892" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_011">
        <translate X="-22.5336" Y="0.0174" Z="5.7135" />
        <rotate angle="231.06" axisX="0.099" axisY="-2.135" axisZ="0.495" />
        <scale X="0.1158" Y="0.1164" Z="0.0981" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_012">
        <translate X="5.0454" Y="0.6679" Z="-22.6105" />
        <rotate angle="49.69" axisX="-1.419" axisY="-0.661" axisZ="-0.413" />
        <scale X="0.0638" Y="0.0477" Z="0.0637" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_020">
        <translate X="20.3518" Y="-0.4867" Z="-10.7833" />
        <rotate angle="197.93" axisX="-0.099" axisY="1.439" axisZ="0.165" />
        <scale X="0.0433" Y="0.0673" Z="0.0468" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_021">
        <translate X="1.8898" Y="-0.1242" Z="22.7664" />
        <rotate angle="244.14" axisX="0.087" axisY="-0.921" axisZ="-0.289" />
        <scale X="0.1289" Y="0.1672" Z="0.1462" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_023">
        <translate X="15.0349" Y="-0.9868" Z="-16.6712" />
        <rotate angle="169.91" axisX="0.349" axisY="0.278" axisZ="-2.206" />
        <scale X="0.0567" Y="0.0765" Z="0.1244" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_024">
        <translate X="15.278" Y="0.1843" Z="-16.4103" />
        <rotate angle="251.97" axisX="-0.103" axisY="0.648" axisZ="-0.763" />
        <scale X="0.0671" Y="0.0799" Z="0.0844" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_031">
        <translate X="8.9038" Y="0.485" Z="-21.3601" />
        <rotate angle="306.56" axisX="-0.704" axisY="-1.726" axisZ="1.172" />
        <scale X="0.0731" Y="0.0497" Z="0.086" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_032">
        <translate X="-20.4923" Y="0.2872" Z="-8.8964" />
        <rotate angle="145.97" axisX="1.108" axisY="0.822" axisZ="1.157" />
        <scale X="0.108" Y="0.0862" Z="0.0856" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_033">
        <translate X="17.115" Y="-0.1406" Z="15.2961" />
        <rotate angle="331.07" axisX="-0.868" axisY="-0.168" axisZ="-1.384" />
        <scale X="0.1004" Y="0.0608" Z="0.0913" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_035">
        <translate X="-5.592" Y="-0.6628" Z="22.2914" />
        <rotate angle="290.79" axisX="2.28" axisY="0.074" axisZ="-0.64" />
        <scale X="0.0734" Y="0.0732" Z="0.0623" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_037">
        <translate X="-3.1682" Y="-0.0108" Z="22.0866" />
        <rotate angle="190.15" axisX="-1.217" axisY="0.371" axisZ="1.376" />
        <scale X="0.074" Y="0.1076" Z="0.1084" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_039">
        <translate X="10.4603" Y="-0.0328" Z="20.2872" />
        <rotate angle="273.37" axisX="0.14" axisY="-1.103" axisZ="-0.38" />
        <scale X="0.0481" Y="0.0729" Z="0.0467" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_040">
        <translate X="-10.6407" Y="-0.3926" Z="20.627" />
        <rotate angle="320.74" axisX="-0.756" axisY="0.296" axisZ="0.11" />
        <scale X="0.0898" Y="0.0647" Z="0.0773" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_046">
        <translate X="-2.3028" Y="-0.2682" Z="-22.4935" />
        <rotate angle="172.49" axisX="-1.398" axisY="-1.326" axisZ="-1.157" />
        <scale X="0.153" Y="0.0774" Z="0.0808" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_052">
        <translate X="6.891" Y="0.2121" Z="21.4203" />
        <rotate angle="70.11" axisX="1.008" axisY="-0.742" axisZ="1.122" />
        <scale X="0.0673" Y="0.0827" Z="0.0776" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_054">
        <translate X="-4.2438" Y="0.0875" Z="23.0102" />
        <rotate angle="143" axisX="0.317" axisY="0.11" axisZ="2.242" />
        <scale X="0.0703" Y="0.0754" Z="0.0798" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_055">
        <translate X="22.806" Y="-0.064" Z="0.4627" />
        <rotate angle="290.38" axisX="0.361" axisY="-0.816" axisZ="0.735" />
        <scale X="0.0664" Y="0.0682" Z="0.0832" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_063">
        <translate X="1.1019" Y="0.0235" Z="22.7861" />
        <rotate angle="331.83" axisX="-0.964" axisY="0.064" axisZ="1.062" />
        <scale X="0.1466" Y="0.176" Z="0.1566" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_065">
        <translate X="-21.7381" Y="-0.2158" Z="-7.8572" />
        <rotate angle="218.1" axisX="-1.085" axisY="1.021" axisZ="0.31" />
        <scale X="0.1818" Y="0.1096" Z="0.0931" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_067">
        <translate X="-19.8141" Y="-0.7263" Z="-10.93" />
        <rotate angle="128.02" axisX="0.846" axisY="0.716" axisZ="0.504" />
        <scale X="0.0609" Y="0.0564" Z="0.0375" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_069">
        <translate X="12.8639" Y="0.0528" Z="19.1036" />
        <rotate angle="80.08" axisX="0.99" axisY="-0.512" axisZ="1.736" />
        <scale X="0.1188" Y="0.0769" Z="0.0641" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_071">
        <translate X="-17.7355" Y="-0.1485" Z="-15.144" />
        <rotate angle="182.75" axisX="-0.247" axisY="2.032" axisZ="-0.309" />
        <scale X="0.1162" Y="0.0928" Z="0.1078" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_074">
        <translate X="-16.7244" Y="-0.0944" Z="-15.4189" />
        <rotate angle="102.4" axisX="-1.002" axisY="0.353" axisZ="0.671" />
        <scale X="0.0892" Y="0.0429" Z="0.0647" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_079">
        <translate X="1.4846" Y="0.0501" Z="22.7462" />
        <rotate angle="221" axisX="1.48" axisY="0.266" axisZ="1.017" />
        <scale X="0.1831" Y="0.1879" Z="0.1121" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_080">
        <translate X="22.9319" Y="-0.0495" Z="1.0166" />
        <rotate angle="92.25" axisX="1.41" axisY="-0.521" axisZ="0.812" />
        <scale X="0.0444" Y="0.0673" Z="0.1013" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_083">
        <translate X="10.4441" Y="-0.5826" Z="20.3952" />
        <rotate angle="340.57" axisX="-0.154" axisY="-0.277" axisZ="0.341" />
        <scale X="0.1744" Y="0.1721" Z="0.1198" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_089">
        <translate X="10.2591" Y="-0.0908" Z="-20.7128" />
        <rotate angle="294.09" axisX="1.41" axisY="-0.019" axisZ="2.099" />
        <scale X="0.0692" Y="0.0561" Z="0.1212" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_090">
        <translate X="-19.9877" Y="0.223" Z="10.1768" />
        <rotate angle="213.93" axisX="-0.882" axisY="0.694" axisZ="-1.002" />
        <scale X="0.0974" Y="0.1028" Z="0.1072" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_094">
        <translate X="20.0944" Y="0.1883" Z="11.9815" />
        <rotate angle="241.41" axisX="-0.101" axisY="-0.349" axisZ="-0.684" />
        <scale X="0.0438" Y="0.0731" Z="0.0388" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_096">
        <translate X="2.6816" Y="0.3534" Z="22.2245" />
        <rotate angle="257.33" axisX="1.516" axisY="-1.931" axisZ="-0.116" />
        <scale X="0.0743" Y="0.0935" Z="0.1046" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_098">
        <translate X="-22.0911" Y="-0.5452" Z="-3.7265" />
        <rotate angle="255.61" axisX="-0.146" axisY="-1.04" axisZ="0.697" />
        <scale X="0.1073" Y="0.0807" Z="0.1425" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_099">
        <translate X="22.2441" Y="0.3299" Z="-4.615" />
        <rotate angle="289.52" axisX="0.099" axisY="-0.161" axisZ="0.37" />
        <scale X="0.0974" Y="0.0434" Z="0.0862" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_112">
        <translate X="22.3243" Y="-0.0845" Z="-4.6998" />
        <rotate angle="315.83" axisX="-0.089" axisY="-1.282" axisZ="0.249" />
        <scale X="0.108" Y="0.1228" Z="0.0816" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_114">
        <translate X="15.9649" Y="-0.2431" Z="-15.5948" />
        <rotate angle="154.61" axisX="-2.093" axisY="-0.672" axisZ="0.112" />
        <scale X="0.0978" Y="0.074" Z="0.0973" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_117">
        <translate X="-22.6535" Y="0.0386" Z="-2.2502" />
        <rotate angle="240.35" axisX="0.788" axisY="-0.54" axisZ="-0.499" />
        <scale X="0.096" Y="0.079" Z="0.0973" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_120">
        <translate X="-2.2241" Y="-0.0196" Z="-22.2376" />
        <rotate angle="93.63" axisX="-0.377" axisY="0.24" axisZ="-1.117" />
        <scale X="0.0412" Y="0.0778" Z="0.0517" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_125">
        <translate X="-22.4754" Y="-0.1083" Z="5.2033" />
        <rotate angle="26.76" axisX="0.423" axisY="-1.529" axisZ="0.941" />
        <scale X="0.0705" Y="0.0765" Z="0.0447" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_126">
        <translate X="-18.2071" Y="0.1268" Z="-14.0125" />
        <rotate angle="88.79" axisX="1.323" axisY="-1.149" axisZ="-1.355" />
        <scale X="0.068" Y="0.0528" Z="0.0618" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_128">
        <translate X="16.04" Y="-0.5738" Z="16.3581" />
        <rotate angle="211.06" axisX="0.809" axisY="0.156" axisZ="-0.477" />
        <scale X="0.067" Y="0.0518" Z="0.0831" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_133">
        <translate X="21.6768" Y="-0.1278" Z="8.3327" />
        <rotate angle="162.09" axisX="0.529" axisY="0.484" axisZ="1.457" />
        <scale X="0.069" Y="0.1031" Z="0.0917" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_146">
        <translate X="16.5091" Y="0.2387" Z="15.3367" />
        <rotate angle="113.22" axisX="2.096" axisY="-0.73" axisZ="-2.208" />
        <scale X="0.1697" Y="0.1492" Z="0.1" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_150">
        <translate X="-6.0786" Y="0.1057" Z="22.3412" />
        <rotate angle="264.4" axisX="0.518" axisY="-0.296" axisZ="0.078" />
        <scale X="0.0438" Y="0.0368" Z="0.0505" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_158">
        <translate X="20.1082" Y="0.0695" Z="11.1443" />
        <rotate angle="202.87" axisX="-2.816" axisY="0.04" axisZ="-1.455" />
        <scale X="0.0589" Y="0.097" Z="0.0605" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_159">
        <translate X="-18.4551" Y="0.4701" Z="12.8225" />
        <rotate angle="331.7" axisX="1.067" axisY="2.489" axisZ="-0.519" />
        <scale X="0.0409" Y="0.0707" Z="0.0372" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_160">
        <translate X="-11.02" Y="-0.0106" Z="-20.2153" />
        <rotate angle="291.67" axisX="0.075" axisY="-0.251" axisZ="0.351" />
        <scale X="0.0842" Y="0.0787" Z="0.0686" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_163">
        <translate X="-22.5885" Y="-0.0651" Z="2.0589" />
        <rotate angle="309.79" axisX="1.159" axisY="0.713" axisZ="-0.939" />
        <scale X="0.0857" Y="0.0659" Z="0.0891" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_168">
        <translate X="-4.6506" Y="-0.3203" Z="-22.8747" />
        <rotate angle="38.14" axisX="0.564" axisY="1.793" axisZ="-1.9" />
        <scale X="0.1426" Y="0.098" Z="0.1489" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_173">
        <translate X="-20.9525" Y="0.1729" Z="-9.3037" />
        <rotate angle="144.8" axisX="-0.709" axisY="-0.787" axisZ="-1.13" />
        <scale X="0.1004" Y="0.0878" Z="0.0942" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_174">
        <translate X="-19.382" Y="0.1726" Z="-11.4479" />
        <rotate angle="69.13" axisX="-0.544" axisY="0.006" axisZ="-0.177" />
        <scale X="0.1188" Y="0.0874" Z="0.0936" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_179">
        <translate X="5.7743" Y="-0.3191" Z="-21.9377" />
        <rotate angle="164.47" axisX="0.063" axisY="-0.622" axisZ="0.091" />
        <scale X="0.0435" Y="0.0424" Z="0.0619" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_185">
        <translate X="21.694" Y="-0.323" Z="5.8104" />
        <rotate angle="24.06" axisX="-0.277" axisY="-0.233" axisZ="-0.691" />
        <scale X="0.1547" Y="0.1328" Z="0.1682" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_186">
        <translate X="-21.9703" Y="0.0255" Z="-4.3817" />
        <rotate angle="138.29" axisX="1.931" axisY="-1.906" axisZ="0.381" />
        <scale X="0.0595" Y="0.081" Z="0.1122" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_187">
        <translate X="-18.8163" Y="-0.1229" Z="-12.0958" />
        <rotate angle="341.86" axisX="0.332" axisY="-0.58" axisZ="0.15" />
        <scale X="0.0744" Y="0.0431" Z="0.0607" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_188">
        <translate X="-4.2761" Y="0.3205" Z="22.7612" />
        <rotate angle="167.2" axisX="0.878" axisY="0.153" axisZ="0.417" />
        <scale X="0.059" Y="0.0612" Z="0.0511" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_189">
        <translate X="-22.8976" Y="-0.2214" Z="3.3762" />
        <rotate angle="341.21" axisX="0.693" axisY="-2.032" axisZ="1.478" />
        <scale X="0.095" Y="0.1738" Z="0.1232" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_190">
        <translate X="-2.7534" Y="-0.1537" Z="22.7717" />
        <rotate angle="66.55" axisX="2.278" axisY="0.981" axisZ="1.014" />
        <scale X="0.162" Y="0.1418" Z="0.0917" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_192">
        <translate X="-20.7092" Y="0.7835" Z="8.6226" />
        <rotate angle="322.37" axisX="-0.587" axisY="0.967" axisZ="-0.804" />
        <scale X="0.0973" Y="0.1192" Z="0.1097" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_194">
        <translate X="20.8158" Y="0.0221" Z="9.4596" />
        <rotate angle="182.98" axisX="0.09" axisY="-0.705" axisZ="-0.72" />
        <scale X="0.0533" Y="0.0972" Z="0.0801" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_196">
        <translate X="-21.3958" Y="0.5367" Z="-6.5352" />
        <rotate angle="78.99" axisX="-0.809" axisY="1.199" axisZ="2.102" />
        <scale X="0.0394" Y="0.0653" Z="0.0639" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_197">
        <translate X="-15.8731" Y="-0.0436" Z="17.1331" />
        <rotate angle="348.55" axisX="0.332" axisY="-0.717" axisZ="-0.428" />
        <scale X="0.077" Y="0.0557" Z="0.1177" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_203">
        <translate X="16.6002" Y="-0.5029" Z="15.8476" />
        <rotate angle="319" axisX="-1.597" axisY="-0.942" axisZ="1.452" />
        <scale X="0.0712" Y="0.0762" Z="0.1072" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_205">
        <translate X="-21.516" Y="-0.2654" Z="-6.3551" />
        <rotate angle="15.83" axisX="-0.517" axisY="-0.077" axisZ="0.283" />
        <scale X="0.1536" Y="0.1098" Z="0.1208" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_209">
        <translate X="7.8834" Y="-0.1172" Z="21.0443" />
        <rotate angle="172.74" axisX="-0.3" axisY="0.128" axisZ="-0.172" />
        <scale X="0.1833" Y="0.1786" Z="0.1535" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_211">
        <translate X="-17.0054" Y="-0.3115" Z="16.0468" />
        <rotate angle="231.32" axisX="0.647" axisY="1.286" axisZ="-1.693" />
        <scale X="0.0664" Y="0.0555" Z="0.04" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_212">
        <translate X="9.5181" Y="-0.1266" Z="20.5897" />
        <rotate angle="6.95" axisX="-0.393" axisY="-0.415" axisZ="0.172" />
        <scale X="0.0742" Y="0.0867" Z="0.083" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_215">
        <translate X="-19.4188" Y="-0.0095" Z="-12.9966" />
        <rotate angle="119.08" axisX="0.997" axisY="-0.574" axisZ="0.831" />
        <scale X="0.1223" Y="0.1485" Z="0.1353" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_218">
        <translate X="-0.8153" Y="-0.0776" Z="22.7244" />
        <rotate angle="80.12" axisX="0.192" axisY="0.175" axisZ="0.036" />
        <scale X="0.0814" Y="0.0795" Z="0.0723" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_221">
        <translate X="0.7875" Y="-0.363" Z="22.9573" />
        <rotate angle="115.74" axisX="0.274" axisY="-0.389" axisZ="-0.18" />
        <scale X="0.0974" Y="0.0654" Z="0.1195" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_225">
        <translate X="-16.5879" Y="-0.039" Z="-15.3894" />
        <rotate angle="170.69" axisX="-0.17" axisY="0.463" axisZ="0.827" />
        <scale X="0.0912" Y="0.1274" Z="0.1082" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_234">
        <translate X="-21.3575" Y="0.6735" Z="8.1203" />
        <rotate angle="133.25" axisX="1.153" axisY="2.829" axisZ="0.878" />
        <scale X="0.0914" Y="0.1127" Z="0.097" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_235">
        <translate X="-11.4294" Y="0.5984" Z="19.254" />
        <rotate angle="186.04" axisX="-0.593" axisY="-0.872" axisZ="-3.452" />
        <scale X="0.0354" Y="0.0728" Z="0.0743" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_237">
        <translate X="-19.9253" Y="0.2395" Z="11.5481" />
        <rotate angle="118.22" axisX="0.612" axisY="0.588" axisZ="0.214" />
        <scale X="0.0379" Y="0.0583" Z="0.0633" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
    </group>
    <group name="Belt_middle">
      <rotate time="60" axisX="0" axisY="1" axisZ="0" />
      <group name="asteroid_000">
        <translate X="-17.7337" Y="0.2042" Z="-16.7962" />
        <rotate angle="161.25" axisX="0.277" axisY="0.606" axisZ="-1.444" />
        <scale X="0.1323" Y="0.1104" Z="0.1485" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_009">
        <translate X="-17.0891" Y="-0.0109" Z="-16.6956" />
        <rotate angle="62.93" axisX="-1.466" axisY="-1.732" axisZ="-1.29" />
        <scale X="0.1345" Y="0.1274" Z="0.121" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_013">
        <translate X="0.3876" Y="-0.3636" Z="-23.8101" />
        <rotate angle="147.31" axisX="-1.156" axisY="-1.371" axisZ="-1.006" />
        <scale X="0.0681" Y="0.0573" Z="0.0575" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_014">
        <translate X="-11.55" Y="-0.5451" Z="-21.0556" />
        <rotate angle="202.74" axisX="-0.012" axisY="0.59" axisZ="0.564" />
        <scale X="0.1717" Y="0.1852" Z="0.0987" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_015">
        <translate X="-23.3218" Y="-0.3542" Z="-6.3918" />
        <rotate angle="198.11" axisX="-0.994" axisY="-0.792" axisZ="-0.921" />
        <scale X="0.0718" Y="0.0953" Z="0.0832" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_018">
        <translate X="-21.4649" Y="0.2871" Z="11.6349" />
        <rotate angle="43.53" axisX="1.033" axisY="0.343" axisZ="1.053" />
        <scale X="0.0649" Y="0.0717" Z="0.0757" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_022">
        <translate X="16.5702" Y="0.4869" Z="-17.8869" />
        <rotate angle="57.59" axisX="0.778" axisY="-1.313" axisZ="0.65" />
        <scale X="0.0436" Y="0.0458" Z="0.09" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_025">
        <translate X="20.9832" Y="-0.3765" Z="-11.7533" />
        <rotate angle="287.08" axisX="0.09" axisY="-2.378" axisZ="0.671" />
        <scale X="0.064" Y="0.0936" Z="0.1028" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_026">
        <translate X="19.8716" Y="0.3641" Z="13.2521" />
        <rotate angle="290.09" axisX="-0.662" axisY="0.871" axisZ="-1.843" />
        <scale X="0.0555" Y="0.0446" Z="0.081" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_028">
        <translate X="-8.482" Y="-0.0999" Z="-22.9203" />
        <rotate angle="299.78" axisX="-0.926" axisY="-0.618" axisZ="2.242" />
        <scale X="0.0781" Y="0.0834" Z="0.0713" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_029">
        <translate X="11.9534" Y="-0.5272" Z="20.8668" />
        <rotate angle="204.63" axisX="-0.83" axisY="-0.706" axisZ="-0.277" />
        <scale X="0.0706" Y="0.0499" Z="0.0552" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_030">
        <translate X="-17.4954" Y="-0.342" Z="16.4134" />
        <rotate angle="240.73" axisX="-1.023" axisY="1.19" axisZ="1.725" />
        <scale X="0.048" Y="0.073" Z="0.0843" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_036">
        <translate X="19.3314" Y="-0.1378" Z="-13.4611" />
        <rotate angle="136.78" axisX="0.798" axisY="1.801" axisZ="0.486" />
        <scale X="0.0709" Y="0.0453" Z="0.0613" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_042">
        <translate X="22.1036" Y="-0.0135" Z="-9.4354" />
        <rotate angle="268.11" axisX="0.407" axisY="0.897" axisZ="0.456" />
        <scale X="0.1168" Y="0.0747" Z="0.0914" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_044">
        <translate X="1.1468" Y="0.6534" Z="24.4482" />
        <rotate angle="13.15" axisX="0.93" axisY="-1.065" axisZ="-2.16" />
        <scale X="0.0922" Y="0.1719" Z="0.1488" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_047">
        <translate X="-23.5209" Y="-0.0227" Z="5.4316" />
        <rotate angle="96.9" axisX="-0.361" axisY="0.37" axisZ="-2.298" />
        <scale X="0.0873" Y="0.0698" Z="0.0523" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_048">
        <translate X="-0.2519" Y="-0.2127" Z="24.0251" />
        <rotate angle="10.87" axisX="0.752" axisY="-1.182" axisZ="-1.066" />
        <scale X="0.0632" Y="0.0524" Z="0.065" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_050">
        <translate X="16.5593" Y="-0.0205" Z="-16.7144" />
        <rotate angle="121.61" axisX="1.845" axisY="-0.861" axisZ="0.247" />
        <scale X="0.1119" Y="0.1445" Z="0.1009" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_051">
        <translate X="9.7664" Y="-0.3652" Z="-22.2879" />
        <rotate angle="184.86" axisX="0.2" axisY="1.411" axisZ="-0.456" />
        <scale X="0.1631" Y="0.091" Z="0.1743" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_053">
        <translate X="-14.5316" Y="-0.0364" Z="18.6182" />
        <rotate angle="218.52" axisX="-0.763" axisY="-0.362" axisZ="1.896" />
        <scale X="0.1478" Y="0.0737" Z="0.1338" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_057">
        <translate X="13.0165" Y="-0.3318" Z="19.674" />
        <rotate angle="259.82" axisX="-0.573" axisY="-0.628" axisZ="0.177" />
        <scale X="0.1413" Y="0.1171" Z="0.1137" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_059">
        <translate X="-19.2073" Y="-0.1921" Z="-14.895" />
        <rotate angle="22.99" axisX="-2.042" axisY="-0.433" axisZ="-0.404" />
        <scale X="0.0881" Y="0.1276" Z="0.1715" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_060">
        <translate X="-15.3805" Y="0.0819" Z="18.8869" />
        <rotate angle="316.79" axisX="-0.273" axisY="0.307" axisZ="-1.228" />
        <scale X="0.0639" Y="0.0381" Z="0.0564" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_061">
        <translate X="9.796" Y="-0.0016" Z="-22.4227" />
        <rotate angle="336.83" axisX="0.589" axisY="-0.18" axisZ="-0.65" />
        <scale X="0.053" Y="0.0622" Z="0.0624" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_062">
        <translate X="1.4667" Y="-0.4768" Z="24.5562" />
        <rotate angle="231.66" axisX="-1.367" axisY="-1.183" axisZ="0.36" />
        <scale X="0.1087" Y="0.0695" Z="0.074" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_064">
        <translate X="-4.2687" Y="-0.47" Z="23.4111" />
        <rotate angle="254.27" axisX="1.033" axisY="1.56" axisZ="-0.296" />
        <scale X="0.0517" Y="0.0663" Z="0.0523" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_066">
        <translate X="-17.0672" Y="-0.103" Z="-16.3984" />
        <rotate angle="150.86" axisX="1.124" axisY="0.011" axisZ="1.196" />
        <scale X="0.1328" Y="0.088" Z="0.1342" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_070">
        <translate X="-23.718" Y="-0.0553" Z="6.4677" />
        <rotate angle="153.96" axisX="-0.106" axisY="0.985" axisZ="-0.09" />
        <scale X="0.1318" Y="0.0991" Z="0.0705" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_073">
        <translate X="-4.3517" Y="-0.3418" Z="24.1628" />
        <rotate angle="141.7" axisX="2.155" axisY="0.207" axisZ="0.935" />
        <scale X="0.1019" Y="0.1372" Z="0.1388" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_078">
        <translate X="15.7041" Y="0.0825" Z="-18.4612" />
        <rotate angle="239.02" axisX="0.54" axisY="-0.439" axisZ="-1.339" />
        <scale X="0.1523" Y="0.1087" Z="0.172" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_082">
        <translate X="-5.6183" Y="0.1933" Z="23.5161" />
        <rotate angle="303.91" axisX="-0.001" axisY="1.114" axisZ="0.124" />
        <scale X="0.1798" Y="0.1853" Z="0.1582" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_085">
        <translate X="17.4861" Y="0.0851" Z="-17.134" />
        <rotate angle="3.81" axisX="-0.566" axisY="-0.118" axisZ="-0.611" />
        <scale X="0.1221" Y="0.188" Z="0.1411" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_086">
        <translate X="20.3149" Y="0.0992" Z="-13.2187" />
        <rotate angle="346.13" axisX="2.004" axisY="1.329" axisZ="0.45" />
        <scale X="0.088" Y="0.1175" Z="0.0716" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_087">
        <translate X="23.5109" Y="0.1342" Z="1.7951" />
        <rotate angle="309.46" axisX="-0.054" axisY="2.191" axisZ="0.323" />
        <scale X="0.1172" Y="0.1113" Z="0.0746" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_088">
        <translate X="17.6015" Y="-0.2288" Z="-15.8665" />
        <rotate angle="218.73" axisX="-0.087" axisY="0.303" axisZ="0.306" />
        <scale X="0.1018" Y="0.0828" Z="0.1574" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_092">
        <translate X="0.0589" Y="0.0723" Z="23.8902" />
        <rotate angle="87.6" axisX="0.924" axisY="1.255" axisZ="-1.112" />
        <scale X="0.0569" Y="0.0893" Z="0.1058" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_093">
        <translate X="8.8159" Y="-0.53" Z="-22.4962" />
        <rotate angle="159.89" axisX="-0.346" axisY="-1.395" axisZ="0.137" />
        <scale X="0.0705" Y="0.0684" Z="0.0399" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_097">
        <translate X="21.4713" Y="0.0819" Z="-9.7115" />
        <rotate angle="94.45" axisX="-0.418" axisY="0.492" axisZ="-0.952" />
        <scale X="0.1298" Y="0.1491" Z="0.1314" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_101">
        <translate X="-9.3513" Y="-0.8864" Z="-22.6845" />
        <rotate angle="356.44" axisX="0.288" axisY="-0.154" axisZ="0.985" />
        <scale X="0.0819" Y="0.1044" Z="0.0863" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_102">
        <translate X="-4.4883" Y="0.132" Z="23.3281" />
        <rotate angle="227.29" axisX="1.218" axisY="-1.092" axisZ="-0.781" />
        <scale X="0.0707" Y="0.0907" Z="0.0753" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_103">
        <translate X="-23.1253" Y="-0.5223" Z="-6.7158" />
        <rotate angle="272.37" axisX="1.547" axisY="1.419" axisZ="-0.738" />
        <scale X="0.1102" Y="0.1057" Z="0.1178" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_105">
        <translate X="23.4603" Y="-0.2222" Z="0.6839" />
        <rotate angle="40.61" axisX="-1.584" axisY="0.031" axisZ="-1.28" />
        <scale X="0.0753" Y="0.066" Z="0.1004" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_106">
        <translate X="18.6016" Y="0.4454" Z="15.6464" />
        <rotate angle="256.14" axisX="-1.21" axisY="0.916" axisZ="-0.683" />
        <scale X="0.1371" Y="0.0939" Z="0.1175" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_108">
        <translate X="0.5058" Y="0.0948" Z="-23.503" />
        <rotate angle="226.16" axisX="-0.337" axisY="0.044" axisZ="-0.825" />
        <scale X="0.0569" Y="0.0667" Z="0.0815" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_109">
        <translate X="-18.9323" Y="0.6118" Z="-14.8556" />
        <rotate angle="328.62" axisX="1.747" axisY="0.65" axisZ="-1.103" />
        <scale X="0.0801" Y="0.1547" Z="0.1277" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_118">
        <translate X="9.5991" Y="0.3482" Z="-21.6956" />
        <rotate angle="249.93" axisX="-1.38" axisY="-0.786" axisZ="0.652" />
        <scale X="0.0935" Y="0.0703" Z="0.1084" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_121">
        <translate X="-24.0876" Y="0.2559" Z="4.1162" />
        <rotate angle="0.76" axisX="1.31" axisY="1.101" axisZ="0.235" />
        <scale X="0.1315" Y="0.1026" Z="0.0974" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_123">
        <translate X="-23.9204" Y="0.3748" Z="2.4373" />
        <rotate angle="300.16" axisX="1.713" axisY="0.297" axisZ="1.247" />
        <scale X="0.1524" Y="0.1569" Z="0.1245" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_127">
        <translate X="5.9693" Y="-0.3509" Z="22.765" />
        <rotate angle="186.9" axisX="0.351" axisY="-0.654" axisZ="-2.371" />
        <scale X="0.0918" Y="0.1567" Z="0.1831" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_129">
        <translate X="10.0797" Y="0.2032" Z="-21.2026" />
        <rotate angle="315.77" axisX="2.113" axisY="0.139" axisZ="-0.753" />
        <scale X="0.0733" Y="0.1372" Z="0.0729" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_131">
        <translate X="18.3707" Y="0.1079" Z="-15.8287" />
        <rotate angle="348.75" axisX="0.386" axisY="-0.554" axisZ="-0.451" />
        <scale X="0.1159" Y="0.1111" Z="0.1586" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_132">
        <translate X="23.2637" Y="-0.5942" Z="2.9988" />
        <rotate angle="318.34" axisX="1.669" axisY="0.86" axisZ="0.803" />
        <scale X="0.0747" Y="0.0479" Z="0.0663" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_135">
        <translate X="23.3869" Y="-0.3025" Z="4.4754" />
        <rotate angle="344.08" axisX="-0.255" axisY="-1.379" axisZ="-0.344" />
        <scale X="0.0801" Y="0.0944" Z="0.1422" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_137">
        <translate X="-24.0329" Y="-0.1172" Z="0.9784" />
        <rotate angle="223.96" axisX="0.005" axisY="-0.359" axisZ="-0.739" />
        <scale X="0.1103" Y="0.0948" Z="0.0887" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_138">
        <translate X="-24.0687" Y="0.3141" Z="-0.3955" />
        <rotate angle="95.21" axisX="-1.189" axisY="0.061" axisZ="-1.732" />
        <scale X="0.0391" Y="0.0452" Z="0.0554" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_141">
        <translate X="-9.6895" Y="-0.0052" Z="-22.2565" />
        <rotate angle="151.48" axisX="-1.342" axisY="1.558" axisZ="0.6" />
        <scale X="0.0704" Y="0.0447" Z="0.0641" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_142">
        <translate X="-19.2169" Y="0.2649" Z="13.9572" />
        <rotate angle="79.09" axisX="-0.364" axisY="-1.157" axisZ="1.042" />
        <scale X="0.0777" Y="0.0663" Z="0.0512" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_144">
        <translate X="2.0004" Y="-0.0436" Z="-23.615" />
        <rotate angle="222.99" axisX="1.052" axisY="0.336" axisZ="2" />
        <scale X="0.0379" Y="0.0547" Z="0.0444" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_147">
        <translate X="1.635" Y="0.5953" Z="23.7057" />
        <rotate angle="63.54" axisX="-0.126" axisY="-0.139" axisZ="1.916" />
        <scale X="0.1122" Y="0.1054" Z="0.1068" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_148">
        <translate X="11.4587" Y="0.3973" Z="21.1633" />
        <rotate angle="308.64" axisX="-0.339" axisY="-0.013" axisZ="0.593" />
        <scale X="0.0792" Y="0.0865" Z="0.0574" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_154">
        <translate X="-7.7924" Y="0.3172" Z="-23.1652" />
        <rotate angle="219.43" axisX="0.473" axisY="0.743" axisZ="0.287" />
        <scale X="0.098" Y="0.1459" Z="0.0717" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_156">
        <translate X="0.9604" Y="-0.0557" Z="23.4114" />
        <rotate angle="184.66" axisX="-1.568" axisY="0.764" axisZ="0.153" />
        <scale X="0.0973" Y="0.0749" Z="0.0694" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_157">
        <translate X="11.9337" Y="-0.0169" Z="-20.4232" />
        <rotate angle="165.36" axisX="-0.416" axisY="1.162" axisZ="0.692" />
        <scale X="0.0528" Y="0.0397" Z="0.0444" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_164">
        <translate X="20.4334" Y="-0.0694" Z="-13.2491" />
        <rotate angle="278.63" axisX="-0.702" axisY="-0.462" axisZ="-0.051" />
        <scale X="0.1544" Y="0.0941" Z="0.1369" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_165">
        <translate X="23.3669" Y="0.2753" Z="5.1572" />
        <rotate angle="198.5" axisX="1.147" axisY="-1.292" axisZ="0.467" />
        <scale X="0.0583" Y="0.0506" Z="0.1087" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_166">
        <translate X="-21.6448" Y="0.3658" Z="11.0931" />
        <rotate angle="323.76" axisX="0.61" axisY="0.558" axisZ="0.466" />
        <scale X="0.0696" Y="0.0601" Z="0.0545" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_167">
        <translate X="8.1194" Y="-0.5283" Z="23.1595" />
        <rotate angle="177.11" axisX="1.518" axisY="0.488" axisZ="0.857" />
        <scale X="0.0648" Y="0.056" Z="0.0352" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_170">
        <translate X="-6.9738" Y="-0.2305" Z="22.8431" />
        <rotate angle="236.7" axisX="-0.969" axisY="-1.869" axisZ="-0.382" />
        <scale X="0.1132" Y="0.1381" Z="0.1229" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_171">
        <translate X="-15.1362" Y="-0.5328" Z="19.1831" />
        <rotate angle="136.49" axisX="-0.687" axisY="0.494" axisZ="-1.472" />
        <scale X="0.0692" Y="0.1052" Z="0.0832" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_172">
        <translate X="23.2892" Y="0.3635" Z="7.4762" />
        <rotate angle="152.21" axisX="1.432" axisY="0.272" axisZ="-0.248" />
        <scale X="0.0403" Y="0.0446" Z="0.0471" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_175">
        <translate X="-8.4298" Y="-0.1664" Z="22.1492" />
        <rotate angle="33.67" axisX="-1.414" axisY="-0.266" axisZ="-0.893" />
        <scale X="0.1293" Y="0.1133" Z="0.1272" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_183">
        <translate X="-3.3415" Y="0.2364" Z="23.8462" />
        <rotate angle="274.44" axisX="0.471" axisY="2.569" axisZ="-0.995" />
        <scale X="0.1244" Y="0.1451" Z="0.0981" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_191">
        <translate X="20.8728" Y="0.4239" Z="-12.3013" />
        <rotate angle="21.69" axisX="-1.408" axisY="-0.118" axisZ="-0.812" />
        <scale X="0.0568" Y="0.0468" Z="0.0542" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_193">
        <translate X="-22.7051" Y="0.6997" Z="8.6789" />
        <rotate angle="148.05" axisX="-0.13" axisY="-1.909" axisZ="-0.158" />
        <scale X="0.0767" Y="0.1081" Z="0.0532" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_199">
        <translate X="21.5579" Y="0.0409" Z="-10.8416" />
        <rotate angle="89.07" axisX="1.417" axisY="0.07" axisZ="0.646" />
        <scale X="0.1414" Y="0.1472" Z="0.1131" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_201">
        <translate X="4.2647" Y="-0.2902" Z="-24.1638" />
        <rotate angle="186.64" axisX="1.181" axisY="-0.375" axisZ="-0.768" />
        <scale X="0.1262" Y="0.1113" Z="0.1556" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_202">
        <translate X="8.1781" Y="-0.5762" Z="-22.9638" />
        <rotate angle="168.11" axisX="0.103" axisY="-0.214" axisZ="-0.987" />
        <scale X="0.1654" Y="0.0932" Z="0.0956" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_204">
        <translate X="7.8066" Y="0.2329" Z="-22.9622" />
        <rotate angle="18.29" axisX="1.963" axisY="0.65" axisZ="1.186" />
        <scale X="0.1018" Y="0.1033" Z="0.0891" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_210">
        <translate X="-22.9126" Y="0.1746" Z="-4.9983" />
        <rotate angle="220.95" axisX="-0.668" axisY="-0.402" axisZ="0.749" />
        <scale X="0.1069" Y="0.0795" Z="0.1328" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_213">
        <translate X="-10.6663" Y="-0.3585" Z="21.979" />
        <rotate angle="88.66" axisX="-0.452" axisY="-0.513" axisZ="0.783" />
        <scale X="0.0619" Y="0.0882" Z="0.0915" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_222">
        <translate X="-24.244" Y="-0.1323" Z="0.557" />
        <rotate angle="158.15" axisX="-0.133" axisY="-0.549" axisZ="-0.584" />
        <scale X="0.1386" Y="0.1412" Z="0.0813" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_223">
        <translate X="-12.8562" Y="0.8863" Z="-20.8227" />
        <rotate angle="160.98" axisX="-0.924" axisY="1.188" axisZ="-0.016" />
        <scale X="0.1133" Y="0.1294" Z="0.064" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_224">
        <translate X="11.312" Y="0.3345" Z="21.5875" />
        <rotate angle="197.4" axisX="0.956" axisY="-0.25" axisZ="0.072" />
        <scale X="0.052" Y="0.0561" Z="0.0668" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_226">
        <translate X="13.7635" Y="0.2492" Z="20.3267" />
        <rotate angle="11.83" axisX="0.24" axisY="-0.674" axisZ="-0.78" />
        <scale X="0.0576" Y="0.0525" Z="0.0589" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_227">
        <translate X="5.3693" Y="0.7201" Z="23.8518" />
        <rotate angle="96.11" axisX="1.659" axisY="-0.28" axisZ="-0.291" />
        <scale X="0.09" Y="0.1316" Z="0.134" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_230">
        <translate X="22.8679" Y="0.4242" Z="-5.0196" />
        <rotate angle="264.26" axisX="0.547" axisY="-0.171" axisZ="-1.414" />
        <scale X="0.1397" Y="0.1397" Z="0.11" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_236">
        <translate X="-10.7604" Y="0.1981" Z="22.0247" />
        <rotate angle="327.48" axisX="-0.595" axisY="-0.177" axisZ="0.968" />
        <scale X="0.0545" Y="0.068" Z="0.0654" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_238">
        <translate X="-21.2671" Y="-0.7095" Z="-11.5824" />
        <rotate angle="30.91" axisX="0.661" axisY="1.448" axisZ="-1.065" />
        <scale X="0.1191" Y="0.1124" Z="0.0605" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
    </group>
    <group name="Belt_outer">
      <rotate time="80" axisX="0" axisY="1" axisZ="0" />
      <group name="asteroid_001">
        <translate X="-0.4419" Y="-0.2644" Z="-25.3467" />
        <rotate angle="203.93" axisX="-0.127" axisY="-0.069" axisZ="-0.243" />
        <scale X="0.0399" Y="0.0715" Z="0.0739" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_002">
        <translate X="-24.0121" Y="0.1515" Z="-6.7298" />
        <rotate angle="79.67" axisX="-2.153" axisY="0.881" axisZ="-0.387" />
        <scale X="0.0795" Y="0.0777" Z="0.1029" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_005">
        <translate X="-18.4845" Y="-0.6424" Z="-17.2308" />
        <rotate angle="93.63" axisX="0.291" axisY="0.146" axisZ="-0.377" />
        <scale X="0.1782" Y="0.0855" Z="0.1656" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_007">
        <translate X="-13.1179" Y="-0.1121" Z="21.3902" />
        <rotate angle="36.18" axisX="1.181" axisY="-1.058" axisZ="1.523" />
        <scale X="0.0429" Y="0.0528" Z="0.0719" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_008">
        <translate X="12.1247" Y="0.0854" Z="21.8745" />
        <rotate angle="280.94" axisX="0.844" axisY="-0.453" axisZ="0.783" />
        <scale X="0.0636" Y="0.1065" Z="0.1285" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_016">
        <translate X="22.3876" Y="-0.4671" Z="-12.5897" />
        <rotate angle="321.31" axisX="0.45" axisY="-2.037" axisZ="1.238" />
        <scale X="0.0454" Y="0.0645" Z="0.0567" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_017">
        <translate X="0.4291" Y="0.2614" Z="24.9914" />
        <rotate angle="282.6" axisX="-0.485" axisY="-0.784" axisZ="0.339" />
        <scale X="0.1158" Y="0.0938" Z="0.1389" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_019">
        <translate X="-7.8832" Y="-0.3365" Z="-24.4217" />
        <rotate angle="299.96" axisX="0.134" axisY="1.23" axisZ="1.245" />
        <scale X="0.1593" Y="0.0959" Z="0.1414" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_027">
        <translate X="-3.066" Y="-0.3773" Z="-25.2328" />
        <rotate angle="78.17" axisX="0.692" axisY="-0.237" axisZ="0.808" />
        <scale X="0.0777" Y="0.0656" Z="0.0444" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_034">
        <translate X="-17.4732" Y="-0.3046" Z="-17.3912" />
        <rotate angle="317.25" axisX="-1.418" axisY="0.981" axisZ="-0.672" />
        <scale X="0.1208" Y="0.1042" Z="0.1335" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_038">
        <translate X="4.1595" Y="-0.0294" Z="24.7754" />
        <rotate angle="62.32" axisX="-0.493" axisY="-0.774" axisZ="1.016" />
        <scale X="0.0736" Y="0.1646" Z="0.1279" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_041">
        <translate X="-17.399" Y="-0.0232" Z="-18.358" />
        <rotate angle="57.9" axisX="1.15" axisY="0.71" axisZ="-1.564" />
        <scale X="0.0995" Y="0.1276" Z="0.1484" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_043">
        <translate X="-25.0053" Y="0.4517" Z="2.9637" />
        <rotate angle="249.9" axisX="1.03" axisY="-0.55" axisZ="-0.951" />
        <scale X="0.0785" Y="0.1166" Z="0.1777" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_045">
        <translate X="9.0159" Y="-0.0479" Z="-23.1267" />
        <rotate angle="330.09" axisX="1.025" axisY="-0.724" axisZ="-0.306" />
        <scale X="0.0651" Y="0.0953" Z="0.0648" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_049">
        <translate X="20.1147" Y="-0.2599" Z="15.2838" />
        <rotate angle="281.46" axisX="0.678" axisY="-0.075" axisZ="-1.536" />
        <scale X="0.1068" Y="0.1149" Z="0.0579" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_056">
        <translate X="23.2668" Y="-0.2545" Z="9.3509" />
        <rotate angle="239.88" axisX="-1.182" axisY="1.128" axisZ="1.206" />
        <scale X="0.0839" Y="0.1038" Z="0.1224" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_058">
        <translate X="4.3452" Y="-0.083" Z="25.2567" />
        <rotate angle="90.41" axisX="0.014" axisY="-0.978" axisZ="0.568" />
        <scale X="0.0744" Y="0.0692" Z="0.0512" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_068">
        <translate X="25.0312" Y="0.032" Z="-5.3215" />
        <rotate angle="176.28" axisX="0.398" axisY="0.233" axisZ="0.226" />
        <scale X="0.1243" Y="0.066" Z="0.1388" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_072">
        <translate X="-24.1298" Y="-0.1308" Z="7.5112" />
        <rotate angle="11.24" axisX="-1.277" axisY="-0.714" axisZ="-0.317" />
        <scale X="0.1235" Y="0.148" Z="0.1378" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_075">
        <translate X="12.216" Y="-0.1934" Z="22.0105" />
        <rotate angle="228.3" axisX="1.802" axisY="-0.696" axisZ="0.603" />
        <scale X="0.164" Y="0.1132" Z="0.0997" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_076">
        <translate X="22.3155" Y="0.0321" Z="12.3662" />
        <rotate angle="292.24" axisX="0.303" axisY="-1.022" axisZ="-0.019" />
        <scale X="0.0909" Y="0.0745" Z="0.1167" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_077">
        <translate X="-19.287" Y="-0.4214" Z="-16.4869" />
        <rotate angle="221.2" axisX="-0.263" axisY="-2.325" axisZ="0.599" />
        <scale X="0.0805" Y="0.0922" Z="0.0804" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_081">
        <translate X="15.2211" Y="-0.1537" Z="-20.4027" />
        <rotate angle="135.47" axisX="-0.241" axisY="-0.063" axisZ="-0.086" />
        <scale X="0.1099" Y="0.0588" Z="0.1055" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_084">
        <translate X="22.2193" Y="0.1612" Z="12.1114" />
        <rotate angle="65.23" axisX="-0.895" axisY="-0.503" axisZ="-0.052" />
        <scale X="0.0568" Y="0.0988" Z="0.0593" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_091">
        <translate X="-23.8524" Y="0.1507" Z="-8.3725" />
        <rotate angle="325.73" axisX="1.817" axisY="-0.331" axisZ="-0.058" />
        <scale X="0.0537" Y="0.0571" Z="0.0847" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_095">
        <translate X="5.0868" Y="0.4093" Z="-24.3284" />
        <rotate angle="77.63" axisX="-0.386" axisY="-0.746" axisZ="0.529" />
        <scale X="0.121" Y="0.0754" Z="0.1593" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_100">
        <translate X="-9.9866" Y="-0.0515" Z="-23.5591" />
        <rotate angle="152.7" axisX="-0.246" axisY="-1.554" axisZ="0.596" />
        <scale X="0.0526" Y="0.0688" Z="0.0723" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_104">
        <translate X="23.6769" Y="-0.4538" Z="-8.8236" />
        <rotate angle="7.41" axisX="-1.181" axisY="-0.638" axisZ="-0.498" />
        <scale X="0.069" Y="0.0664" Z="0.0601" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_107">
        <translate X="21.2989" Y="-0.1298" Z="12.3582" />
        <rotate angle="339.52" axisX="-0.071" axisY="0.629" axisZ="0.813" />
        <scale X="0.0883" Y="0.0593" Z="0.0697" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_110">
        <translate X="3.5583" Y="0.5579" Z="-24.6463" />
        <rotate angle="21.3" axisX="0.004" axisY="0.714" axisZ="0.479" />
        <scale X="0.146" Y="0.1308" Z="0.1531" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_111">
        <translate X="17.9649" Y="-0.0362" Z="-17.9437" />
        <rotate angle="320.99" axisX="1.829" axisY="1.372" axisZ="-0.539" />
        <scale X="0.066" Y="0.0894" Z="0.0622" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_113">
        <translate X="-25.468" Y="-0.4413" Z="0.534" />
        <rotate angle="226.39" axisX="0.151" axisY="2.703" axisZ="0.098" />
        <scale X="0.0344" Y="0.0654" Z="0.0662" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_115">
        <translate X="11.1043" Y="0.1489" Z="-22.2423" />
        <rotate angle="253.78" axisX="-1.256" axisY="-0.867" axisZ="-0.366" />
        <scale X="0.0681" Y="0.1153" Z="0.1082" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_116">
        <translate X="16.0288" Y="0.1385" Z="19.258" />
        <rotate angle="87.81" axisX="0.342" axisY="-0.165" axisZ="-0.889" />
        <scale X="0.0796" Y="0.0697" Z="0.0568" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_119">
        <translate X="-12.0972" Y="-0.2703" Z="21.9604" />
        <rotate angle="194.36" axisX="-1.618" axisY="-0.071" axisZ="0.718" />
        <scale X="0.1132" Y="0.1379" Z="0.1351" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_122">
        <translate X="-5.1386" Y="0.2045" Z="-24.4624" />
        <rotate angle="70.48" axisX="-1.755" axisY="-1.046" axisZ="0.977" />
        <scale X="0.0567" Y="0.0586" Z="0.0661" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_124">
        <translate X="-17.1204" Y="0.139" Z="17.898" />
        <rotate angle="76.42" axisX="-0.608" axisY="-0.189" axisZ="0.001" />
        <scale X="0.0779" Y="0.0598" Z="0.0741" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_130">
        <translate X="16.7211" Y="-0.0193" Z="-19.2837" />
        <rotate angle="307.71" axisX="0.101" axisY="-1.04" axisZ="-0.762" />
        <scale X="0.1238" Y="0.1386" Z="0.0966" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_134">
        <translate X="3.0944" Y="-0.2099" Z="-25.3488" />
        <rotate angle="51.08" axisX="-0.02" axisY="1.856" axisZ="-0.951" />
        <scale X="0.0865" Y="0.1309" Z="0.1246" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_136">
        <translate X="6.7146" Y="-0.7893" Z="-24.7383" />
        <rotate angle="82.35" axisX="0.518" axisY="1.451" axisZ="-0.663" />
        <scale X="0.1118" Y="0.0874" Z="0.1041" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_139">
        <translate X="21.8147" Y="0.1333" Z="12.9093" />
        <rotate angle="294.06" axisX="0.111" axisY="0.021" axisZ="-0.658" />
        <scale X="0.0713" Y="0.0447" Z="0.0487" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_140">
        <translate X="24.0248" Y="-0.2103" Z="-6.2537" />
        <rotate angle="72.28" axisX="-1.011" axisY="-1.384" axisZ="1.871" />
        <scale X="0.0615" Y="0.1152" Z="0.095" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_143">
        <translate X="23.1171" Y="-0.9661" Z="-10.2457" />
        <rotate angle="309.8" axisX="1.73" axisY="-0.934" axisZ="-0.299" />
        <scale X="0.0738" Y="0.0957" Z="0.0601" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_145">
        <translate X="-24.827" Y="0.1901" Z="-5.5391" />
        <rotate angle="227.1" axisX="-0.57" axisY="0.542" axisZ="-1.251" />
        <scale X="0.0655" Y="0.0662" Z="0.0716" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_149">
        <translate X="1.7745" Y="0.1094" Z="25.4715" />
        <rotate angle="275.26" axisX="1.586" axisY="-0.063" axisZ="1.039" />
        <scale X="0.1295" Y="0.1153" Z="0.099" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_151">
        <translate X="14.6794" Y="0.2754" Z="20.2865" />
        <rotate angle="358.97" axisX="0.029" axisY="-0.916" axisZ="1.214" />
        <scale X="0.0645" Y="0.0675" Z="0.0923" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_152">
        <translate X="-10.2672" Y="-0.1888" Z="22.355" />
        <rotate angle="201.43" axisX="-1.386" axisY="1.171" axisZ="0.954" />
        <scale X="0.1563" Y="0.1561" Z="0.1893" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_153">
        <translate X="-2.2223" Y="-0.0141" Z="24.6381" />
        <rotate angle="64.28" axisX="-0.093" axisY="-0.765" axisZ="-0.226" />
        <scale X="0.1013" Y="0.1316" Z="0.0882" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_155">
        <translate X="12.6657" Y="0.6851" Z="-22.251" />
        <rotate angle="103.43" axisX="0.992" axisY="-0.557" axisZ="0.235" />
        <scale X="0.0704" Y="0.0755" Z="0.0588" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_161">
        <translate X="23.4255" Y="0.5143" Z="9.8512" />
        <rotate angle="149.45" axisX="0.645" axisY="1.287" axisZ="-0.987" />
        <scale X="0.1008" Y="0.0811" Z="0.0733" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_162">
        <translate X="14.1231" Y="-0.3383" Z="-20.8181" />
        <rotate angle="294.24" axisX="1.572" axisY="-0.932" axisZ="0.277" />
        <scale X="0.0403" Y="0.0519" Z="0.0547" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_169">
        <translate X="8.1751" Y="0.1179" Z="24.2264" />
        <rotate angle="97.96" axisX="1.282" axisY="-0.261" axisZ="-0.281" />
        <scale X="0.1099" Y="0.114" Z="0.1071" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_176">
        <translate X="12.6814" Y="0.3601" Z="21.4261" />
        <rotate angle="17.67" axisX="0.16" axisY="1.865" axisZ="0.625" />
        <scale X="0.1503" Y="0.0816" Z="0.1015" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_177">
        <translate X="-12.7729" Y="-0.084" Z="-21.5742" />
        <rotate angle="242.1" axisX="-0.313" axisY="-1.625" axisZ="-1.415" />
        <scale X="0.1059" Y="0.1228" Z="0.1202" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_178">
        <translate X="-11.9856" Y="0.3838" Z="21.6908" />
        <rotate angle="116.68" axisX="-1.687" axisY="0.726" axisZ="-0.765" />
        <scale X="0.1141" Y="0.0662" Z="0.072" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_180">
        <translate X="-24.0767" Y="-0.2989" Z="8.1083" />
        <rotate angle="336.67" axisX="1.402" axisY="-0.685" axisZ="-0.341" />
        <scale X="0.1815" Y="0.1492" Z="0.0815" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_181">
        <translate X="3.0074" Y="0.0716" Z="24.8456" />
        <rotate angle="225.6" axisX="-0.806" axisY="0.875" axisZ="-1.026" />
        <scale X="0.0469" Y="0.0696" Z="0.075" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_182">
        <translate X="23.1847" Y="-0.2458" Z="-10.0874" />
        <rotate angle="291.84" axisX="-1.133" axisY="-1.388" axisZ="-1.408" />
        <scale X="0.0663" Y="0.0542" Z="0.0545" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_184">
        <translate X="25.2938" Y="0.091" Z="-2.4603" />
        <rotate angle="343.34" axisX="0.952" axisY="0.251" axisZ="-1.102" />
        <scale X="0.0926" Y="0.0741" Z="0.0874" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_195">
        <translate X="23.8469" Y="0.0766" Z="-6.0599" />
        <rotate angle="337.06" axisX="1.886" axisY="-1.21" axisZ="-1.051" />
        <scale X="0.0908" Y="0.0777" Z="0.0987" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_198">
        <translate X="-24.2055" Y="-0.3417" Z="7.9906" />
        <rotate angle="142.76" axisX="1.065" axisY="-0.911" axisZ="1.453" />
        <scale X="0.057" Y="0.0765" Z="0.0874" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_200">
        <translate X="-20.8816" Y="0.158" Z="13.8539" />
        <rotate angle="84.13" axisX="0.75" axisY="1.554" axisZ="-1.051" />
        <scale X="0.1213" Y="0.0923" Z="0.0772" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_206">
        <translate X="0.0451" Y="-0.0495" Z="25.0256" />
        <rotate angle="55" axisX="-1.081" axisY="-0.99" axisZ="0.097" />
        <scale X="0.0574" Y="0.1208" Z="0.0783" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_207">
        <translate X="-6.7743" Y="0.0744" Z="24.6503" />
        <rotate angle="218.04" axisX="-0.32" axisY="-1.064" axisZ="0.387" />
        <scale X="0.0389" Y="0.05" Z="0.0504" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_208">
        <translate X="-23.7952" Y="0.2167" Z="8.3074" />
        <rotate angle="281.28" axisX="-0.263" axisY="1.021" axisZ="-0.005" />
        <scale X="0.0638" Y="0.0327" Z="0.0424" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_214">
        <translate X="-15.7204" Y="0.3961" Z="19.4535" />
        <rotate angle="359.19" axisX="0.178" axisY="-1.166" axisZ="1.335" />
        <scale X="0.074" Y="0.0809" Z="0.0772" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_216">
        <translate X="-23.5581" Y="-0.2588" Z="9.0414" />
        <rotate angle="340.79" axisX="-0.735" axisY="1.126" axisZ="-0.218" />
        <scale X="0.1026" Y="0.1674" Z="0.1368" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_217">
        <translate X="-19.8658" Y="-0.1233" Z="-15.1942" />
        <rotate angle="177.22" axisX="-0.803" axisY="-0.373" axisZ="-0.766" />
        <scale X="0.0592" Y="0.0717" Z="0.0736" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_219">
        <translate X="-18.2027" Y="0.2452" Z="-17.0011" />
        <rotate angle="0.87" axisX="-0.557" axisY="-3.661" axisZ="0.093" />
        <scale X="0.102" Y="0.0629" Z="0.1005" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_220">
        <translate X="-24.7465" Y="-0.5585" Z="-5.2674" />
        <rotate angle="78.32" axisX="-1.896" axisY="0.244" axisZ="1.131" />
        <scale X="0.1005" Y="0.1008" Z="0.0871" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_228">
        <translate X="-23.7371" Y="-0.0818" Z="-8.1622" />
        <rotate angle="346.33" axisX="1.465" axisY="1.088" axisZ="0.534" />
        <scale X="0.0795" Y="0.0442" Z="0.0916" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_229">
        <translate X="-5.7838" Y="-0.1282" Z="24.3546" />
        <rotate angle="9.87" axisX="-0.399" axisY="2.353" axisZ="0.393" />
        <scale X="0.0981" Y="0.0756" Z="0.0875" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_231">
        <translate X="-19.054" Y="0.173" Z="-15.8036" />
        <rotate angle="171.49" axisX="-1.335" axisY="0.407" axisZ="0.392" />
        <scale X="0.08" Y="0.0878" Z="0.1207" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_232">
        <translate X="16.1349" Y="0.235" Z="19.4207" />
        <rotate angle="254.49" axisX="-0.24" axisY="-1.172" axisZ="-1.442" />
        <scale X="0.0524" Y="0.0348" Z="0.053" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_233">
        <translate X="-22.2374" Y="-0.1779" Z="12.1414" />
        <rotate angle="119.7" axisX="-0.328" axisY="-1.456" axisZ="0.899" />
        <scale X="0.0674" Y="0.054" Z="0.1224" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
      <group name="asteroid_239">
        <translate X="10.3548" Y="0.2232" Z="-23.3165" />
        <rotate angle="13.77" axisX="-0.457" axisY="-1.389" axisZ="1.619" />
        <scale X="0.0661" Y="0.0853" Z="0.098" />
        <models>
          <model file="asteroid.3d" texture="textures/asteroid.png">
            <!-- generator sphere 1 6 4 asteroid.3d -->
          </model>
        </models>
      </group>
    </group>
  </group>
  <group name="Comet">
    <translate time="120" align="true">
      <point X="8.3554" Y="0" Z="-5.8505" />
      <point X="-3.6627" Y="2.7662" Z="-13.3226" />
      <point X="-14.9947" Y="4.1648" Z="-13.4203" />
      <point X="-23.7727" Y="4.7975" Z="-10.9076" />
      <point X="-30.6147" Y="5.0287" Z="-7.4446" />
      <point X="-36.0136" Y="5.0194" Z="-3.611" />
      <point X="-40.2855" Y="4.8516" Z="0.3439" />
      <point X="-43.6385" Y="4.5724" Z="4.2952" />
      <point X="-46.2167" Y="4.2116" Z="8.1727" />
      <point X="-48.1233" Y="3.7894" Z="11.9329" />
      <point X="-49.4354" Y="3.3201" Z="15.5467" />
      <point X="-50.2115" Y="2.8147" Z="18.9925" />
      <point X="-50.497" Y="2.2818" Z="22.2533" />
      <point X="-50.3277" Y="1.7282" Z="25.314" />
      <point X="-49.732" Y="1.16" Z="28.1605" />
      <point X="-48.7324" Y="0.5823" Z="30.7784" />
      <point X="-47.347" Y="0" Z="33.1527" />
      <point X="-45.5897" Y="-0.5823" Z="35.2667" />
      <point X="-43.4715" Y="-1.16" Z="37.1013" />
      <point X="-41.0005" Y="-1.7282" Z="38.6346" />
      <point X="-38.1823" Y="-2.2818" Z="39.8405" />
      <point X="-35.0205" Y="-2.8147" Z="40.6875" />
      <point X="-31.517" Y="-3.3201" Z="41.1368" />
      <point X="-27.6724" Y="-3.7894" Z="41.1398" />
      <point X="-23.4868" Y="-4.2116" Z="40.6342" />
      <point X="-18.9614" Y="-4.5724" Z="39.5378" />
      <point X="-14.1016" Y="-4.8516" Z="37.7383" />
      <point X="-8.9241" Y="-5.0194" Z="35.0768" />
      <point X="-3.4752" Y="-5.0287" Z="31.3146" />
      <point X="2.1191" Y="-4.7975" Z="26.0696" />
      <point X="7.4825" Y="-4.1648" Z="18.6804" />
      <point X="11.2665" Y="-2.7662" Z="7.9984" />
    </translate>
    <group name="Comet_teapot">
      <rotate angle="-90" axisX="1" axisY="0" axisZ="0" />
      <scale X="0.5" Y="0.5" Z="0.5" />
      <models>
        <model file="teapot.3d" texture="textures/comet.png" specR="0.6" specG="0.6" specB="0.6" shininess="64" expect="open" known="NON_MANIFOLD_VERTICES">
          <!-- generator patch teapot.patch 6 teapot.3d -->
        </model>
      </models>
    </group>
    <group name="Comet_tail">
      <translate X="-0.6" Y="0.6" Z="0" />
      <rotate angle="90" axisX="0" axisY="0" axisZ="1" />
      <models>
        <model file="tail.3d" texture="textures/comet.png" emisR="0.35" emisG="0.45" emisB="0.6">
          <!-- generator cone 0.5 4 16 1 tail.3d -->
        </model>
      </models>
    </group>
  </group>
</scene>
