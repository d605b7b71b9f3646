# One collision shape of the robot as the filters test it, padded (aabb_publisher's ~padding x
# ~padding_scale plus ~shape_padding on every side).
string link                           # the URDF link it belongs to
geometry_msgs/Pose pose               # the shape's frame in the header's frame of the BodyShapes
# BOX (x, y, z), CYLINDER (height, radius: its axis is the frame's z), CONE (height, radius: its base
# at z = -height / 2, its tip at +height / 2) or SPHERE (radius) about the frame's origin; type 0 for a
# hull.
shape_msgs/SolidPrimitive primitive
# A mesh's convex hull, its planes moved out by the padding: vertices and triangles (counter-clockwise
# seen from outside); empty for a primitive.
shape_msgs/Mesh hull
# m: how much the shape was grown by on every side (the ray test tests the shape without it)
float64 padding
