<robot name="r"><link name="root"/><link name="a"/><link name="b"/>
  <joint name="ja" type="fixed"><parent link="b"/><child link="a"/></joint>
  <joint name="jb" type="fixed"><parent link="a"/><child link="b"/></joint>
</robot>
