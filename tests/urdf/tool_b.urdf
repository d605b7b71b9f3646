<?xml version="1.0"?>
<!-- A base and a tool on it, tool B: a 0.2 m cube centred at (0 0.5 0) (tests/model_reload.test swaps them). -->
<robot name="tool_changer">
  <link name="base_link">
    <collision><geometry><box size="0.1 0.1 0.1"/></geometry></collision>
  </link>
  <link name="tool">
    <collision><origin xyz="0 0.5 0"/><geometry><box size="0.2 0.2 0.2"/></geometry></collision>
  </link>
  <joint name="tool_mount" type="fixed"><parent link="base_link"/><child link="tool"/></joint>
</robot>
