# One link's box: axis-aligned in the link's own frame (corner and size in metres, as AABB), and
# where the link is: its frame's pose in the enclosing AABBArray's header.frame_id.
string link
geometry_msgs/Pose pose
geometry_msgs/Point aabb_min
geometry_msgs/Vector3 aabb_size
# The margin (m) the box holds on every side beyond the link's own shapes (its padding and the
# smallest half ~tolerance): the ray test takes it off, it tests the link as it is.
float64 padding
