# An axis-aligned bounding box around the robot body.
# The box is axis-aligned in header.frame_id (normally base_link); header.stamp is the
# time of the robot configuration it encloses.
std_msgs/Header header
# Minimum corner of the box in header.frame_id, metres.
geometry_msgs/Point aabb_min
# Extent of the box along the x, y and z axes of header.frame_id, metres (each > 0).
# The maximum corner is aabb_min + aabb_size.
geometry_msgs/Vector3 aabb_size
