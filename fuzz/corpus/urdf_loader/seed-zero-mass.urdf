<robot name="z"><link name="a"/></robot>
