# One link's box: axis-aligned in the link's own frame (corner and size in metres, as AABB), and
# where the link is: its frame's pose in the enclosing AABBArray's header.frame_id.
string link
geometry_msgs/Pose pose
geometry_msgs/Point aabb_min
geometry_msgs/Vector3 aabb_size
