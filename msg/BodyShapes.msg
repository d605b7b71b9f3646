# The robot's exact body: every counted collision shape as itself, posed in header.frame_id (the
# base frame) at header.stamp (the robot state's time). A filter needs one transform per message
# (header.frame_id <- the cloud's frame) and no link's tf.
std_msgs/Header header
BodyShape[] shapes
