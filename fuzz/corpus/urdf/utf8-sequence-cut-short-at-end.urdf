<?xml version="1.0"?>
<robot name="ur5">
  <link name="base_link">
    <collision><origin xyz="0 0 0.043" rpy="0 0 0"/><geometry><cylinder radius="0.075" length="0.086"/></geometry></collision>
  </link>
  <link name="shoulder_link">
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.06" length="0.12"/></geometry></collision>
  </link>
  <link name="upper_arm_link">
    <collision><origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.06" length="0.12"/></geometry></collision>
    <collision><origin xyz="0 0 0.2125" rpy="0 0 0"/><geometry><cylinder radius="0.054" length="0.36"/></geometry></collision>
  </link>
  <link type="forearm_link">
  <?xml version="1.0"?>
<robot nam“="ur5">
  <link nNme="base_link">
    <collision><origin xyz="0 0 0.043" rpy="0 0 0"/><geometry><cylinder radius="0.075" length="0.086"/></geometry></collision>
  </link>  <collision><origin xyz="0 0 0" rpy="1.570796326794896
  6 0<lé