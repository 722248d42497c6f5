<!-- forcebench 2-DOF planar arm: two hinges about y, 0.4 m links, a flange, a 3-axis
     force sensor and a roller below it. The workpiece is not in this file: ArmPlant pastes a
     workpiece fragment (spring plate, steel tape) into the sections below and writes the
     scenario's masses, friction, timestep and integrator at load time.
     Units: SI, angles in radians. World frame: x along the workpiece, z up, y out of the arm's
     plane. Hinges turn about -y, so a positive angle turns +x towards +z. At qpos = 0 both links
     point along +x; the working pose is link 1 up (q1 = pi/2) and link 2 forward (q2 = -pi/2),
     which puts the roller's lowest point at (0.1, 0, 0), the middle of the default path.
     The tool is rigid on link 2 (a 2-DOF arm cannot also hold its orientation): it tilts by
     q1 + q2, and the roller, a cylinder about y, touches the workpiece below its axis whatever
     the tilt. The sensor body's subtree is sensor + roller (0.3 kg), as on the slider. -->
<mujoco model="forcebench-arm">
  <compiler angle="radian" inertiafromgeom="true"/>
  <option timestep="0.0005" integrator="Euler" gravity="0 0 -9.81"/>
  <size nconmax="50" njmax="200"/>

  <visual>
    <global offwidth="1280" offheight="960"/>
    <!-- As in slider.xml: no multisampling (software GL), visible contact points and arrows. -->
    <quality shadowsize="0" offsamples="0"/>
    <map force="0.003"/>
    <scale forcewidth="0.05" contactwidth="0.08" contactheight="0.02"/>
    <rgba contactpoint="0.1 0.9 0.2 1" contactforce="0.95 0.1 0.1 1"/>
  </visual>

  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.2 0.25 0.3" rgb2="0.25 0.3 0.35"
             width="256" height="256"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance="0"/>
    <material name="steel" rgba="0.65 0.67 0.7 1"/>
    <material name="link" rgba="0.2 0.45 0.8 1"/>
    <material name="motor" rgba="0.3 0.3 0.35 1"/>
    <material name="tool" rgba="0.2 0.45 0.8 1"/>
    <material name="sensor" rgba="0.9 0.8 0.2 1"/>
    <!-- Half transparent: MuJoCo draws the contact force arrows inside the roller. -->
    <material name="roller" rgba="0.15 0.15 0.15 0.5"/>
  </asset>

  <default>
    <geom contype="0" conaffinity="0" condim="3" friction="0.3 0.005 0.0001"/>
  </default>

  <worldbody>
    <light name="key" pos="0.1 -0.8 1.0" dir="0 0.6 -0.8" diffuse="0.8 0.8 0.8"/>
    <geom name="floor" type="plane" pos="0 0 -0.4" size="0.8 0.5 0.01" material="grid"/>
    <camera name="side" pos="0.05 -1.4 0.33" xyaxes="1 0 0 0 0.259 0.966"/>
    <geom name="pedestal" type="cylinder" fromto="-0.3 0 -0.4 -0.3 0 -0.33" size="0.06"
          material="steel"/>

    <body name="link1" pos="-0.3 0 -0.28">
      <joint name="shoulder" type="hinge" axis="0 -1 0"/>
      <geom name="shoulder_motor" type="cylinder" fromto="0 -0.05 0 0 0.05 0" size="0.05"
            mass="1.0" material="motor"/>
      <geom name="link1" type="capsule" fromto="0 0 0 0.4 0 0" size="0.03" mass="2.0"
            material="link"/>
      <body name="link2" pos="0.4 0 0">
        <joint name="elbow" type="hinge" axis="0 -1 0"/>
        <geom name="elbow_motor" type="cylinder" fromto="0 -0.04 0 0 0.04 0" size="0.04"
              mass="0.6" material="motor"/>
        <geom name="link2" type="capsule" fromto="0 0 0 0.4 0 0" size="0.025" mass="1.4"
              material="link"/>
        <!-- The tool: flange, sensor 0.05 m below it, roller axis 0.05 m below the sensor (the
             stems are massless, for the picture). -->
        <body name="flange" pos="0.4 0 0">
          <geom name="flange" type="box" size="0.03 0.025 0.02" mass="0.7" material="tool"/>
          <geom name="flange_stem" type="cylinder" fromto="0 0 -0.02 0 0 -0.04" size="0.006"
                mass="0" material="steel"/>
          <body name="sensor" pos="0 0 -0.05">
            <site name="ft_site" pos="0 0 0" size="0.005"/>
            <geom name="sensor" type="cylinder" size="0.02 0.01" mass="0.2" material="sensor"/>
            <geom name="roller_stem" type="cylinder" fromto="0 0 -0.01 0 0 -0.03" size="0.005"
                  mass="0" material="steel"/>
            <body name="roller" pos="0 0 -0.05">
              <camera name="contact" mode="trackcom" pos="0 -0.25 0" xyaxes="1 0 0 0 0 1"/>
              <joint name="roller_spin" type="hinge" axis="0 1 0" damping="1e-5"/>
              <geom name="roller" type="capsule" fromto="0 -0.015 0 0 0.015 0" size="0.02"
                    mass="0.1" material="roller"/>
            </body>
          </body>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <motor name="shoulder_servo" joint="shoulder" gear="1" ctrllimited="false"/>
    <motor name="elbow_servo" joint="elbow" gear="1" ctrllimited="false"/>
  </actuator>

  <sensor>
    <force name="ft_force" site="ft_site"/>
  </sensor>
</mujoco>
