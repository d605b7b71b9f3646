"""A robot of many moving links for the aabb_publisher scale benchmark: `limbs` chains of revolute
joints off one base, a box on every link."""


def many_links_urdf(limbs=20, links_per_limb=25):
    parts = ['<robot name="many_links">', '<link name="base_link"><collision><geometry><box size="0.4 0.4 0.2"/>'
             '</geometry></collision></link>']
    joints = []
    for limb in range(limbs):
        parent = "base_link"
        for k in range(links_per_limb):
            link, joint = "limb%d_link%d" % (limb, k), "limb%d_joint%d" % (limb, k)
            origin = '<origin xyz="0.2 0 0" rpy="0 0 %.3f"/>' % (6.2832 * limb / limbs) if k == 0 else \
                '<origin xyz="0.05 0 0"/>'
            parts.append('<link name="%s"><collision><origin xyz="0.025 0 0"/><geometry><box size="0.05 0.02 0.02"/>'
                         '</geometry></collision></link>' % link)
            parts.append('<joint name="%s" type="revolute"><parent link="%s"/><child link="%s"/>%s<axis xyz="0 0 1"/>'
                         '<limit lower="-1" upper="1" effort="1" velocity="1"/></joint>' % (joint, parent, link, origin))
            joints.append(joint)
            parent = link
    parts.append("</robot>")
    return "\n".join(parts), joints
