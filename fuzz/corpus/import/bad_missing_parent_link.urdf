<robot name="r"><link name="a"/><link name="b"/>
  <joint name="j" type="fixed"><parent link="nowhere"/><child link="b"/></joint>
</robot>
