<!-- The walker platform; sim/walker.cpp fills the fields in braces. A torso on slides x, y, z
     and a yaw hinge, tracked by computed torque; the board in the hand on three wrist hinges,
     held by a spring-damper in the controller. No geoms: nothing collides, and the inertias
     are those of a 70 kg torso box and of the board (explicit, as inertiafromgeom is off).
     Contact, constraints, passive forces and actuators are off: every force is the
     controller's qfrc_applied, integrated by sim/rk4_stepper. -->
<mujoco model="walker">
  <compiler angle="radian" inertiafromgeom="false"/>
  <size nstack="20000"/>
  <option timestep="{dt}" integrator="Euler" gravity="0 0 {gz}">
    <flag contact="disable" constraint="disable" passive="disable" actuation="disable"/>
  </option>
  <worldbody>
    <body name="torso" pos="0 0 0">
      <joint name="torso_x" type="slide" axis="1 0 0"/>
      <joint name="torso_y" type="slide" axis="0 1 0"/>
      <joint name="torso_z" type="slide" axis="0 0 1"/>
      <joint name="torso_yaw" type="hinge" axis="0 0 1"/>
      <inertial pos="0 0 0" mass="70" diaginertia="{ti_x} {ti_y} {ti_z}"/>
      <body name="hand" pos="{hx} {hy} {hz}">
        <joint name="wrist_yaw" type="hinge" axis="0 0 1"/>
        <joint name="wrist_pitch" type="hinge" axis="0 1 0"/>
        <joint name="wrist_roll" type="hinge" axis="1 0 0"/>
        <inertial pos="{lever} 0 0" mass="{mass}" diaginertia="{bi_x} {bi_y} {bi_z}"/>
        <site name="imu" pos="{lever} 0 0"/>
      </body>
    </body>
  </worldbody>
  <sensor>
    <accelerometer name="imu_acc" site="imu"/>
    <gyro name="imu_gyro" site="imu"/>
    <framepos name="imu_pos" objtype="site" objname="imu"/>
    <framequat name="imu_quat" objtype="site" objname="imu"/>
    <framelinvel name="imu_vel" objtype="site" objname="imu"/>
  </sensor>
</mujoco>
