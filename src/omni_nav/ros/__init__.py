"""rospy glue: message conversions, parameters and one module per node."""
