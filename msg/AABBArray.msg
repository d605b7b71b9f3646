# One box per link of the robot at one moment: header.frame_id is the frame the poses are given in
# (aabb_publisher's ~base_frame) and header.stamp the time of the robot state they come from. A point
# is the robot's when it lies inside any of the boxes. Self-contained: a filter needs one transform
# per message (its cloud's frame <- header.frame_id), none per link.
std_msgs/Header header
LinkAABB[] boxes
