<robot name="r"><link/></robot>
