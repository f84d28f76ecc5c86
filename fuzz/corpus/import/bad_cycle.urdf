<robot name="r"><link name="root"/><link name="a"/><link name="b"/>
  <joint name="j0" type="fixed"><parent link="root"/><child link="root"/></joint>
</robot>
