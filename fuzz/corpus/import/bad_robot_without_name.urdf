<robot xmlns:xacro="http://wiki.ros.org/xacro"><link name="a"/></robot>
