<robot name="r"><link name="a"/><link name="b"/></robot>
