<robot name="a"><link name="&#xZZ;"/></robot>
