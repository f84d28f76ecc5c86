<robot name="r">
  <link name="a"/>
  <link name="a"/>
</robot>
