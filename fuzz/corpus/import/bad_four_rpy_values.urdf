<robot name="r"><link name="a"/><link name="b"/>
  <joint name="j" type="fixed"><parent link="a"/><child link="b"/><origin rpy="0 0 0 1"/></joint>
</robot>
