#!/usr/bin/env python3
"""Generates data/hrp2/hrp2.urdf, the project's HRP-2-like robot model.

No public model of HRP-2 exists; this one is built from the published figures collected in
notes/hrp2-model-facts.md (link masses, leg and arm lengths, foot size, joint order and axes,
some joint limits). Everything else (link shapes, centres of mass, the upper-body layout, the
remaining limits) is a plausible guess, chosen so that the half-sitting posture has its
whole-body centre of mass near the published height (about 0.81 m) and above the feet.

Rules the script follows:
  * every link is a uniform solid box or cylinder (its "mass shape"); the centre of mass is the
    shape's centre and the inertia is the shape's inertia about it, so every inertia is positive
    definite and satisfies the triangle inequality;
  * collision (and visual) geometry is the mass shape, except on the feet, where the only
    collision is the sole box (the mass shape of a foot is the foot volume above the sole);
  * all joint frames are parallel to the waist frame at zero angles (x forward, y left, z up);
  * the left side mirrors the right side in y; the limits of roll and yaw joints are mirrored.

Usage: make_hrp2_urdf.py [OUTPUT]   (default: hrp2.urdf next to this script; "-" for stdout).
Standard library only; the output is deterministic (same text on every run).
"""

import math
import os
import sys

HALF_PI = math.pi / 2.0

# ---------------------------------------------------------------------------------------------
# Published figures (notes/hrp2-model-facts.md).
HIP_LATERAL_M = 0.06        # waist origin -> hip yaw joint
HIP_EXTRA_LATERAL_M = 0.035  # hip yaw -> hip roll/pitch
THIGH_M = 0.30
SHANK_M = 0.30
ANKLE_HEIGHT_M = 0.105      # ankle joint above the sole's bottom face
SOLE_X_M = 0.2172
SOLE_Y_M = 0.138
UPPER_ARM_M = 0.25
FOREARM_M = 0.25

# Sole placement relative to the ankle (from the ankle-in-sole corner figures: the ankle is
# not centred on the sole): sole centre forward and outward of the ankle.
SOLE_FORWARD_M = 0.0153
SOLE_OUTWARD_M = 0.010
SOLE_THICKNESS_M = 0.03     # our choice (collision box only)
ANKLE_FT_BELOW_M = 0.035    # force sensor frame below the ankle joint, our choice

# Upper-body layout (plausible HRP-2-like guesses, not published in the facts).
CHEST_JOINT_XYZ = (0.032, 0.0, 0.35)
NECK_ABOVE_CHEST_M = 0.27
SHOULDER_LATERAL_M = 0.25
SHOULDER_ABOVE_CHEST_M = 0.20
ELBOW_TO_WRIST_Y_M = 0.10   # wrist yaw axis partway down the forearm
WRIST_P_TO_HAND_M = 0.06    # gripper joint below the wrist pitch

HALF_SITTING_LEG = (0.0, 0.0, -0.4538, 0.8727, -0.4189, 0.0)
HALF_SITTING_ARM_RIGHT = (0.2618, -0.1745, 0.0, -0.5236, 0.0, 0.0, 0.1)


def deg(d):
    return math.radians(d)


# ---------------------------------------------------------------------------------------------
# Shapes and their inertias. A shape is a dict: kind 'box' (size sx, sy, sz) or 'cyl' (radius,
# length, axis 'x' | 'y' | 'z'), centred at `xyz` in the link frame.

def box(sx, sy, sz, xyz):
    return {"kind": "box", "size": (sx, sy, sz), "xyz": xyz}


def cyl(radius, length, axis, xyz):
    return {"kind": "cyl", "radius": radius, "length": length, "axis": axis, "xyz": xyz}


def shape_inertia(shape, mass):
    """Principal moments (ixx, iyy, izz) of a uniform solid shape about its centre, link axes."""
    if shape["kind"] == "box":
        sx, sy, sz = shape["size"]
        return (mass * (sy * sy + sz * sz) / 12.0,
                mass * (sx * sx + sz * sz) / 12.0,
                mass * (sx * sx + sy * sy) / 12.0)
    r, h = shape["radius"], shape["length"]
    along = mass * r * r / 2.0
    across = mass * (3.0 * r * r + h * h) / 12.0
    return {"x": (along, across, across),
            "y": (across, along, across),
            "z": (across, across, along)}[shape["axis"]]


def mirror_shape(shape):
    s = dict(shape)
    x, y, z = shape["xyz"]
    s["xyz"] = (x, -y, z)
    return s


# ---------------------------------------------------------------------------------------------
# The model as plain lists, right side first; the left side is derived by mirroring.

class Model:
    def __init__(self):
        self.links = []   # dicts: name, mass, shape, collisions
        self.joints = []  # dicts: name, parent, child, xyz, axis, lower, upper, effort, velocity
        self.frames = []  # dicts: name, parent, xyz

    def link(self, name, mass, shape, collisions=None):
        self.links.append({"name": name, "mass": mass, "shape": shape,
                           "collisions": [shape] if collisions is None else collisions})

    def joint(self, name, parent, child, xyz, axis, lower_deg, upper_deg, effort, velocity):
        self.joints.append({"name": name, "parent": parent, "child": child, "xyz": xyz,
                            "axis": axis, "lower": deg(lower_deg), "upper": deg(upper_deg),
                            "effort": effort, "velocity": velocity})

    def frame(self, name, parent, xyz):
        self.frames.append({"name": name, "parent": parent, "xyz": xyz})


AXES = {"x": (1, 0, 0), "y": (0, 1, 0), "z": (0, 0, 1)}


def add_leg(m, side):
    """side 'R' (y < 0) or 'L' (y > 0)."""
    s = -1.0 if side == "R" else 1.0

    def mir(lo, hi):  # limits are given for the right leg; mirrored for roll/yaw on the left
        return (lo, hi) if side == "R" else (-hi, -lo)

    def sh(shape):
        return shape if side == "R" else mirror_shape(shape)

    p = side + "_"
    # Right-leg limits (deg): published hip yaw, hip pitch, knee, ankle pitch, ankle roll;
    # hip roll as given in the project brief.
    m.joint(p + "HIP_Y", "WAIST", p + "HIP_Y_LINK", (0.0, s * HIP_LATERAL_M, 0.0), "z",
            *mir(-45.0, 30.0), 200.0, 5.0)
    m.link(p + "HIP_Y_LINK", 1.235, sh(box(0.10, 0.08, 0.05, (0.0, -HIP_EXTRA_LATERAL_M / 2, 0.025))))
    m.joint(p + "HIP_R", p + "HIP_Y_LINK", p + "HIP_R_LINK", (0.0, s * HIP_EXTRA_LATERAL_M, 0.0), "x",
            *mir(-35.0, 20.0), 250.0, 5.0)
    m.link(p + "HIP_R_LINK", 0.806, cyl(0.045, 0.10, "x", (0.0, 0.0, 0.0)))
    m.joint(p + "HIP_P", p + "HIP_R_LINK", p + "HIP_P_LINK", (0.0, 0.0, 0.0), "y",
            -125.0, 42.0, 300.0, 5.0)
    m.link(p + "HIP_P_LINK", 2.076, box(0.12, 0.11, 0.22, (0.0, 0.0, -0.15)))
    m.joint(p + "KNEE", p + "HIP_P_LINK", p + "KNEE_LINK", (0.0, 0.0, -THIGH_M), "y",
            0.0, 150.0, 300.0, 5.0)
    m.link(p + "KNEE_LINK", 1.748, box(0.11, 0.10, 0.22, (0.0, 0.0, -0.15)))
    m.joint(p + "ANKLE_P", p + "KNEE_LINK", p + "ANKLE_P_LINK", (0.0, 0.0, -SHANK_M), "y",
            -75.0, 42.0, 250.0, 5.0)
    m.link(p + "ANKLE_P_LINK", 0.654, cyl(0.04, 0.09, "y", (0.0, 0.0, 0.0)))
    m.joint(p + "ANKLE_R", p + "ANKLE_P_LINK", p + "ANKLE_R_LINK", (0.0, 0.0, 0.0), "x",
            *mir(-20.0, 35.0), 200.0, 5.0)
    sole_centre = (SOLE_FORWARD_M, s * SOLE_OUTWARD_M, -ANKLE_HEIGHT_M + SOLE_THICKNESS_M / 2)
    sole = box(SOLE_X_M, SOLE_Y_M, SOLE_THICKNESS_M, sole_centre)
    # Mass shape of the foot: the sole plate, force sensor and ankle housing, taken as a box over
    # the sole footprint from the sole's bottom face up to 0.025 m below the ankle joint.
    foot_mass_shape = box(SOLE_X_M, SOLE_Y_M, 0.08, (SOLE_FORWARD_M, s * SOLE_OUTWARD_M, -0.065))
    m.link(p + "ANKLE_R_LINK", 1.639, foot_mass_shape, collisions=[sole])
    m.frame(p + "ANKLE_FT", p + "ANKLE_R_LINK", (0.0, 0.0, -ANKLE_FT_BELOW_M))
    m.frame(p + "SOLE", p + "ANKLE_R_LINK", (SOLE_FORWARD_M, s * SOLE_OUTWARD_M, -ANKLE_HEIGHT_M))


def add_arm(m, side):
    s = -1.0 if side == "R" else 1.0

    def mir(lo, hi):
        return (lo, hi) if side == "R" else (-hi, -lo)

    p = side + "_"
    m.joint(p + "SHOULDER_P", "CHEST_P_LINK", p + "SHOULDER_P_LINK",
            (0.0, s * SHOULDER_LATERAL_M, SHOULDER_ABOVE_CHEST_M), "y", -180.0, 60.0, 100.0, 6.0)
    m.link(p + "SHOULDER_P_LINK", 0.810, cyl(0.05, 0.08, "y", (0.0, 0.0, 0.0)))
    m.joint(p + "SHOULDER_R", p + "SHOULDER_P_LINK", p + "SHOULDER_R_LINK", (0.0, 0.0, 0.0), "x",
            *mir(-95.0, 17.0), 100.0, 6.0)
    m.link(p + "SHOULDER_R_LINK", 1.034, cyl(0.05, 0.10, "x", (0.0, 0.0, -0.03)))
    m.joint(p + "SHOULDER_Y", p + "SHOULDER_R_LINK", p + "SHOULDER_Y_LINK", (0.0, 0.0, 0.0), "z",
            *mir(-90.0, 90.0), 60.0, 6.0)
    m.link(p + "SHOULDER_Y_LINK", 1.599, cyl(0.05, 0.12, "z", (0.0, 0.0, -0.16)))
    m.joint(p + "ELBOW", p + "SHOULDER_Y_LINK", p + "ELBOW_LINK", (0.0, 0.0, -UPPER_ARM_M), "y",
            -135.0, 0.0, 80.0, 6.0)
    m.link(p + "ELBOW_LINK", 0.777, cyl(0.045, 0.10, "z", (0.0, 0.0, -0.05)))
    m.joint(p + "WRIST_Y", p + "ELBOW_LINK", p + "WRIST_Y_LINK", (0.0, 0.0, -ELBOW_TO_WRIST_Y_M), "z",
            *mir(-90.0, 90.0), 50.0, 6.0)
    m.link(p + "WRIST_Y_LINK", 0.555, cyl(0.04, 0.13, "z", (0.0, 0.0, -0.075)))
    m.joint(p + "WRIST_P", p + "WRIST_Y_LINK", p + "WRIST_P_LINK",
            (0.0, 0.0, -(FOREARM_M - ELBOW_TO_WRIST_Y_M)), "y", -90.0, 90.0, 50.0, 6.0)
    m.link(p + "WRIST_P_LINK", 0.574, box(0.07, 0.06, 0.06, (0.0, 0.0, -0.03)))
    # The gripper joint, treated as a pitch; its link carries the hand (0.080 + 0.49 kg).
    m.joint(p + "HAND", p + "WRIST_P_LINK", p + "HAND_LINK", (0.0, 0.0, -WRIST_P_TO_HAND_M), "y",
            -17.0, 57.0, 20.0, 6.0)
    m.link(p + "HAND_LINK", 0.080 + 0.49, box(0.07, 0.08, 0.10, (0.0, 0.0, -0.05)))


def build():
    m = Model()
    # Waist: the free-floating root. Its mass shape is tuned (with the torso's) so that the
    # half-sitting centre of mass lands near 0.81 m, above the feet.
    m.link("WAIST", 15.03, box(0.20, 0.24, 0.25, (-0.015, 0.0, 0.19)))
    m.frame("IMU", "WAIST", (0.0, 0.0, 0.1))
    add_leg(m, "R")
    add_leg(m, "L")
    m.joint("CHEST_Y", "WAIST", "CHEST_Y_LINK", CHEST_JOINT_XYZ, "z", -45.0, 45.0, 200.0, 4.0)
    m.link("CHEST_Y_LINK", 0.786, cyl(0.05, 0.06, "z", (0.0, 0.0, 0.0)))
    m.joint("CHEST_P", "CHEST_Y_LINK", "CHEST_P_LINK", (0.0, 0.0, 0.0), "y", -5.0, 60.0, 250.0, 4.0)
    m.link("CHEST_P_LINK", 11.52, box(0.24, 0.30, 0.24, (-0.03, 0.0, 0.155)))
    m.joint("HEAD_Y", "CHEST_P_LINK", "HEAD_Y_LINK", (0.0, 0.0, NECK_ABOVE_CHEST_M), "z",
            -45.0, 45.0, 20.0, 6.0)
    m.link("HEAD_Y_LINK", 0.375, cyl(0.04, 0.03, "z", (0.0, 0.0, 0.015)))
    m.joint("HEAD_P", "HEAD_Y_LINK", "HEAD_P_LINK", (0.0, 0.0, 0.0), "y", -30.0, 45.0, 20.0, 6.0)
    m.link("HEAD_P_LINK", 0.993, box(0.16, 0.14, 0.16, (0.01, 0.0, 0.12)))
    add_arm(m, "R")
    add_arm(m, "L")
    return m


# ---------------------------------------------------------------------------------------------
# Half-sitting forward kinematics (rotation matrices as nested lists), for the summary.

def rot(axis, q):
    c, s = math.cos(q), math.sin(q)
    if axis == "x":
        return [[1, 0, 0], [0, c, -s], [0, s, c]]
    if axis == "y":
        return [[c, 0, s], [0, 1, 0], [-s, 0, c]]
    return [[c, -s, 0], [s, c, 0], [0, 0, 1]]


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def matvec(a, v):
    return tuple(sum(a[i][k] * v[k] for k in range(3)) for i in range(3))


def add(a, b):
    return tuple(x + y for x, y in zip(a, b))


def half_sitting_angles():
    q = {}
    for side in ("R", "L"):
        for name, v in zip(("HIP_Y", "HIP_R", "HIP_P", "KNEE", "ANKLE_P", "ANKLE_R"), HALF_SITTING_LEG):
            q[side + "_" + name] = v
        for name, v in zip(("SHOULDER_P", "SHOULDER_R", "SHOULDER_Y", "ELBOW", "WRIST_Y", "WRIST_P",
                            "HAND"), HALF_SITTING_ARM_RIGHT):
            q[side + "_" + name] = v
    q["L_SHOULDER_R"] = -q["R_SHOULDER_R"]
    return q


def link_poses(m, q):
    """World poses (waist frame at the origin) of every link, for joint angles q."""
    poses = {"WAIST": ([[1, 0, 0], [0, 1, 0], [0, 0, 1]], (0.0, 0.0, 0.0))}
    for j in m.joints:  # joints are listed parent before child
        R_p, p_p = poses[j["parent"]]
        poses[j["child"]] = (matmul(R_p, rot(j["axis"], q.get(j["name"], 0.0))),
                             add(p_p, matvec(R_p, j["xyz"])))
    return poses


def summary(m):
    poses = link_poses(m, half_sitting_angles())
    total = sum(l["mass"] for l in m.links)
    com = [0.0, 0.0, 0.0]
    for l in m.links:
        R, p = poses[l["name"]]
        c = add(p, matvec(R, l["shape"]["xyz"]))
        for i in range(3):
            com[i] += l["mass"] * c[i] / total
    frames = {}
    for f in m.frames:
        R, p = poses[f["parent"]]
        frames[f["name"]] = add(p, matvec(R, f["xyz"]))
    sole_z = 0.5 * (frames["R_SOLE"][2] + frames["L_SOLE"][2])
    ankle_x = 0.5 * (poses["R_ANKLE_R_LINK"][1][0] + poses["L_ANKLE_R_LINK"][1][0])
    sole_x = 0.5 * (frames["R_SOLE"][0] + frames["L_SOLE"][0])
    return {"total_mass_kg": total,
            "waist_height_m": -sole_z,
            "com_height_m": com[2] - sole_z,
            "com_x_from_ankles_m": com[0] - ankle_x,
            "com_x_from_sole_centres_m": com[0] - sole_x,
            "com_y_m": com[1]}


def collision_overlaps(m, q):
    """Pairs of links that are not parent and child whose collision shapes' axis-aligned bounding
    boxes (a conservative test) overlap at joint angles q. The model keeps this list empty at zero
    angles and in half-sitting, so a simulator with self-collision starts from a clean state."""
    poses = link_poses(m, q)

    def aabb(shape, R, p):
        c = add(p, matvec(R, shape["xyz"]))
        if shape["kind"] == "box":
            h = [x / 2.0 for x in shape["size"]]
        else:
            h = [shape["length"] / 2.0 if shape["axis"] == a else shape["radius"] for a in "xyz"]
        e = [sum(abs(R[i][k]) * h[k] for k in range(3)) for i in range(3)]
        return [c[i] - e[i] for i in range(3)], [c[i] + e[i] for i in range(3)]

    parent = {j["child"]: j["parent"] for j in m.joints}
    boxes = [(l["name"], [aabb(c, *poses[l["name"]]) for c in l["collisions"]]) for l in m.links]
    found = []
    for i, (a, ba) in enumerate(boxes):
        for b, bb in boxes[i + 1:]:
            if parent.get(a) == b or parent.get(b) == a:
                continue
            for lo1, hi1 in ba:
                for lo2, hi2 in bb:
                    if all(lo1[k] < hi2[k] and lo2[k] < hi1[k] for k in range(3)):
                        found.append((a, b))
    return found


# ---------------------------------------------------------------------------------------------
# URDF text.

def num(v):
    t = "%.15g" % v
    return "0" if t in ("-0", "0") else t


def vec(v):
    return " ".join(num(x) for x in v)


def geometry_xml(shape, indent):
    pad = " " * indent
    rpy = {"x": (0.0, HALF_PI, 0.0), "y": (HALF_PI, 0.0, 0.0), "z": (0.0, 0.0, 0.0)}
    if shape["kind"] == "box":
        origin_rpy = (0.0, 0.0, 0.0)
        geom = '<box size="%s"/>' % vec(shape["size"])
    else:
        origin_rpy = rpy[shape["axis"]]
        geom = '<cylinder radius="%s" length="%s"/>' % (num(shape["radius"]), num(shape["length"]))
    return ['%s<origin xyz="%s" rpy="%s"/>' % (pad, vec(shape["xyz"]), vec(origin_rpy)),
            '%s<geometry>%s</geometry>' % (pad, geom)]


def urdf_text(m, info):
    out = []
    out.append('<?xml version="1.0"?>')
    out.append("<!--")
    out.append("  HRP-2-like humanoid: an APPROXIMATION of HRP-2 (Kawada/AIST) built from public figures")
    out.append("  (notes/hrp2-model-facts.md: link masses, leg and arm lengths, foot size, joint order,")
    out.append("  some joint limits). Shapes, centres of mass, the upper-body layout and most limits are")
    out.append("  plausible guesses, not the manufacturer's data. Inertias are those of uniform boxes and")
    out.append("  cylinders of the stated masses.")
    out.append("  GENERATED by data/hrp2/make_hrp2_urdf.py; edit the script, not this file.")
    out.append("  Frames: x forward, y left, z up; every joint frame is parallel to the waist at zero angles.")
    out.append("  Half-sitting (computed by the script): total mass %.3f kg, waist %.4f m above the soles," %
               (info["total_mass_kg"], info["waist_height_m"]))
    out.append("  centre of mass %.4f m above the soles and %+.4f m (x) from the point between the ankles." %
               (info["com_height_m"], info["com_x_from_ankles_m"]))
    out.append("-->")
    out.append('<robot name="hrp2_like">')
    frames_by_parent = {}
    for f in m.frames:
        frames_by_parent.setdefault(f["parent"], []).append(f)
    joint_by_child = {j["child"]: j for j in m.joints}
    for l in m.links:
        if l["name"] in joint_by_child:
            j = joint_by_child[l["name"]]
            out.append('  <joint name="%s" type="revolute">' % j["name"])
            out.append('    <parent link="%s"/>' % j["parent"])
            out.append('    <child link="%s"/>' % j["child"])
            out.append('    <origin xyz="%s" rpy="0 0 0"/>' % vec(j["xyz"]))
            out.append('    <axis xyz="%s"/>' % vec(AXES[j["axis"]]))
            out.append('    <limit lower="%s" upper="%s" effort="%s" velocity="%s"/>' %
                       (num(j["lower"]), num(j["upper"]), num(j["effort"]), num(j["velocity"])))
            out.append("  </joint>")
        ixx, iyy, izz = shape_inertia(l["shape"], l["mass"])
        out.append('  <link name="%s">' % l["name"])
        out.append("    <inertial>")
        out.append('      <origin xyz="%s" rpy="0 0 0"/>' % vec(l["shape"]["xyz"]))
        out.append('      <mass value="%s"/>' % num(l["mass"]))
        out.append('      <inertia ixx="%s" ixy="0" ixz="0" iyy="%s" iyz="0" izz="%s"/>' %
                   (num(ixx), num(iyy), num(izz)))
        out.append("    </inertial>")
        for tag in ("visual", "collision"):
            for c in l["collisions"]:
                out.append("    <%s>" % tag)
                out.extend(geometry_xml(c, 6))
                out.append("    </%s>" % tag)
        out.append("  </link>")
        for f in frames_by_parent.get(l["name"], []):
            out.append("  <!-- frame (massless, fixed) -->")
            out.append('  <joint name="%s_FIXED" type="fixed">' % f["name"])
            out.append('    <parent link="%s"/>' % f["parent"])
            out.append('    <child link="%s"/>' % f["name"])
            out.append('    <origin xyz="%s" rpy="0 0 0"/>' % vec(f["xyz"]))
            out.append("  </joint>")
            out.append('  <link name="%s"/>' % f["name"])
    out.append("</robot>")
    return "\n".join(out) + "\n"


def main(argv):
    m = build()
    for q in ({}, half_sitting_angles()):
        overlaps = collision_overlaps(m, q)
        if overlaps:
            sys.stderr.write("collision shapes overlap: %s\n" % overlaps)
            return 1
    info = summary(m)
    text = urdf_text(m, info)
    target = argv[1] if len(argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "hrp2.urdf")
    if target == "-":
        sys.stdout.write(text)
    else:
        with open(target, "w", encoding="utf-8", newline="\n") as f:
            f.write(text)
    for k, v in info.items():
        sys.stderr.write("%s: %.4f\n" % (k, v))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
