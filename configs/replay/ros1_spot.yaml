# Bags of the Spot ROS 1 driver (spot_ros): the ROS 2 driver's topics under the /spot namespace.
#   amco navigate --backend replay --config configs/replay/ros1_spot.yaml \
#       --set backend.replay.path=walk.bag --goal 10,0
# ROS 1 bags embed their message definitions, spot_msgs included; docs/replay.md.
backend:
  replay:
    topics:
      image: /spot/camera/frontleft/image     # sensor_msgs/Image (mono8 on the grey cameras); .../compressed tried too
      joint_states: /spot/joint_states
      battery: /spot/status/battery_states    # spot_msgs/BatteryStateArray
      odometry: /spot/odometry                # nav_msgs/Odometry (odom or vision frame, as the driver was set)
      feet: /spot/status/feet                 # spot_msgs/FootStateArray
      imu: null                               # the ROS 1 driver publishes no IMU
      cmd_vel: /spot/cmd_vel                  # geometry_msgs/Twist, when the bag recorded the commands
