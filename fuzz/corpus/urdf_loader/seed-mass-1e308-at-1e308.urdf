<robot name="n"><link name="a"><inertial><origin xyz="1e308 0 0"/><mass value="1e308"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link></robot>
