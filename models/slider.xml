<!-- forcebench reference plant (paper §IV): a 1 kg tool on a vertical slide, a 3-axis force
     sensor, and a roller pressing on a workpiece. The workpiece is not in this file: SliderPlant
     pastes its fragment (the spring plate of src/plant/spring_plate/, a rigid plate carried by
     a vertical spring k_e(t)) in at the marker below and its contact pairs into <contact>.
     Units: SI. World frame: x along the workpiece, z up. At tool_z = 0 the roller's lowest point
     touches the plate's top face at its rest height (z = 0). Masses, friction, spring stiffness,
     contact parameters, timestep and integrator are written from the scenario at load time. -->
<mujoco model="forcebench-slider">
  <compiler angle="radian" inertiafromgeom="true"/>
  <option timestep="0.0005" integrator="Euler" gravity="0 0 -9.81"/>
  <size nconmax="50" njmax="100"/>

  <visual>
    <global offwidth="1280" offheight="960"/>
    <!-- Off-screen frames (forcebench run --frames) render on llvmpipe, a software GL:
         multisampling is off, it takes a large part of the time per frame (bench/render_bench
         BM_RenderFrame). -->
    <quality shadowsize="0" offsamples="0"/>
    <!-- Contact force arrows: length force * map.force / meanmass (30 N -> about 8 cm), widths
         in units of meansize; colours that stand out from the plate. -->
    <map force="0.001"/>
    <scale forcewidth="0.1" contactwidth="0.25" contactheight="0.05"/>
    <rgba contactpoint="0.1 0.9 0.2 1" contactforce="0.95 0.1 0.1 1"/>
  </visual>

  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.2 0.25 0.3" rgb2="0.25 0.3 0.35"
             width="256" height="256"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance="0"/>
    <material name="steel" rgba="0.65 0.67 0.7 1"/>
    <material name="tool" rgba="0.2 0.45 0.8 1"/>
    <material name="sensor" rgba="0.9 0.8 0.2 1"/>
    <!-- Half transparent: MuJoCo draws the contact force arrows inside the roller. -->
    <material name="roller" rgba="0.15 0.15 0.15 0.5"/>
  </asset>

  <default>
    <geom contype="0" conaffinity="0" condim="3" friction="0.3 0.005 0.0001"/>
  </default>

  <worldbody>
    <light name="key" pos="0.3 -0.6 0.8" dir="-0.3 0.6 -0.8" diffuse="0.8 0.8 0.8"/>
    <geom name="floor" type="plane" pos="0 0 -0.12" size="0.4 0.4 0.01" material="grid"/>
    <!-- side: the whole plate, its mount and the tool from the front, a little above; contact: a
         close-up of the roller on the plate (forcebench run --frames, /outputs/frames_camera). -->
    <camera name="side" pos="-0.1 -0.36 0.15" xyaxes="0.964 -0.268 0 0.079 0.283 0.956"/>
    <camera name="contact" pos="-0.09 -0.17 0.06" xyaxes="0.884 -0.468 0 0.113 0.214 0.970"/>

    <!-- Here, before the tool in the body order: -->
    <!-- the workpiece -->

    <!-- The tool: slide joint driven by a PD force servo through the motor below. -->
    <geom name="rail" type="box" pos="0 0.03 0.2" size="0.006 0.004 0.12" material="steel"/>
    <body name="tool" pos="0 0 0.07">
      <joint name="tool_z" type="slide" axis="0 0 1" damping="1" frictionloss="3"/>
      <geom name="flange" type="box" size="0.03 0.025 0.02" mass="0.7" material="tool"/>
      <body name="sensor" pos="0 0 -0.03">
        <site name="ft_site" pos="0 0 0" size="0.005"/>
        <geom name="sensor" type="cylinder" size="0.02 0.01" mass="0.2" material="sensor"/>
        <body name="roller" pos="0 0 -0.02">
          <joint name="roller_spin" type="hinge" axis="0 1 0" damping="1e-5"/>
          <geom name="roller" type="capsule" fromto="0 -0.015 0 0 0.015 0" size="0.02"
                mass="0.1" material="roller"/>
        </body>
      </body>
    </body>
  </worldbody>

  <actuator>
    <motor name="tool_servo" joint="tool_z" gear="1" ctrllimited="false"/>
  </actuator>

  <sensor>
    <force name="ft_force" site="ft_site"/>
  </sensor>
</mujoco>
