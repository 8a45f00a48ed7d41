#!/usr/bin/python3
"""Write an SDF (1.8) model from a URDF, link for link and joint for joint.

usage: tools/make_sdf.py ROBOT.urdf [-o ROBOT.sdf]

Debian ships no `gz sdf` command, and libsdformat's own URDF conversion merges links joined by
fixed joints (a camera mount would disappear); this one keeps every link and joint. Numbers are
copied as the URDF spells them, so the two files describe the same masses to the last digit.
Frames follow URDF: each joint's pose is relative to its parent link, and the child link sits at
its joint (pose relative_to the joint), so a joint's axis is expressed in its child link's frame.
Materials named at the top of the URDF are resolved to their colours. SDF names links and joints
in one namespace: a joint named like a link (URDF allows it; the dog's fixed nose_camera joint
carries the nose_camera link) becomes NAME_joint.
"""
import argparse
import sys
import xml.etree.ElementTree as ET
from pathlib import Path


def fail(where, what):
    print(f"{where}: {what}", file=sys.stderr)
    sys.exit(2)


def sub(parent, tag, text=None, **attrs):
    e = ET.SubElement(parent, tag, attrs)
    if text is not None:
        e.text = text
    return e


def pose_of(element, relative_to=None):
    """`x y z roll pitch yaw` of a URDF <origin> child (URDF's rpy is SDF's roll pitch yaw)."""
    origin = element.find("origin") if element is not None else None
    xyz = origin.get("xyz", "0 0 0") if origin is not None else "0 0 0"
    rpy = origin.get("rpy", "0 0 0") if origin is not None else "0 0 0"
    return (f"{xyz} {rpy}", {"relative_to": relative_to} if relative_to else {})


def add_pose(parent, element, relative_to=None):
    text, attrs = pose_of(element, relative_to)
    sub(parent, "pose", text, **attrs)


def add_geometry(parent, urdf_geometry, where):
    g = sub(parent, "geometry")
    shapes = list(urdf_geometry)
    if len(shapes) != 1:
        fail(where, "a <geometry> needs exactly one shape")
    s = shapes[0]
    if s.tag == "box":
        sub(sub(g, "box"), "size", s.get("size"))
    elif s.tag == "cylinder":
        c = sub(g, "cylinder")
        sub(c, "radius", s.get("radius"))
        sub(c, "length", s.get("length"))
    elif s.tag == "sphere":
        sub(sub(g, "sphere"), "radius", s.get("radius"))
    elif s.tag == "mesh":
        m = sub(g, "mesh")
        sub(m, "uri", s.get("filename"))
        if s.get("scale"):
            sub(m, "scale", s.get("scale"))
    else:
        fail(where, f"unsupported geometry <{s.tag}> (expected box, cylinder, sphere or mesh)")


def colour_of(material, named):
    if material is None:
        return None
    colour = material.find("color")
    if colour is not None:
        return colour.get("rgba")
    return named.get(material.get("name"))


def convert(urdf_file):
    robot = ET.parse(urdf_file).getroot()
    if robot.tag != "robot":
        fail(urdf_file, "not a URDF (expected a <robot> root element)")
    named = {m.get("name"): colour_of(m, {}) for m in robot.findall("material")}
    links = {l.get("name") for l in robot.findall("link")}

    def joint_name(j):
        return j.get("name") + "_joint" if j.get("name") in links else j.get("name")

    joint_of_child = {j.find("child").get("link"): joint_name(j) for j in robot.findall("joint")}

    sdf = ET.Element("sdf", version="1.8")
    model = sub(sdf, "model", name=robot.get("name"))
    for link in robot.findall("link"):
        name = link.get("name")
        out = sub(model, "link", name=name)
        if name in joint_of_child:
            sub(out, "pose", "0 0 0 0 0 0", relative_to=joint_of_child[name])
        inertial = link.find("inertial")
        if inertial is not None:
            i = sub(out, "inertial")
            add_pose(i, inertial)
            sub(i, "mass", inertial.find("mass").get("value"))
            tensor = sub(i, "inertia")
            for k in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz"):
                sub(tensor, k, inertial.find("inertia").get(k, "0"))
        for kind in ("visual", "collision"):
            for n, v in enumerate(link.findall(kind)):
                e = sub(out, kind, name=f"{kind}_{n}")
                add_pose(e, v)
                add_geometry(e, v.find("geometry"), f"{urdf_file}: link '{name}' {kind}")
                rgba = colour_of(v.find("material"), named) if kind == "visual" else None
                if rgba:
                    m = sub(e, "material")
                    sub(m, "ambient", rgba)
                    sub(m, "diffuse", rgba)
    for joint in robot.findall("joint"):
        name, kind = joint_name(joint), joint.get("type")
        if kind not in ("revolute", "continuous", "prismatic", "fixed"):
            fail(urdf_file, f"joint '{name}': type '{kind}' (expected revolute, continuous, prismatic or fixed)")
        parent = joint.find("parent").get("link")
        out = sub(model, "joint", name=name, type=kind)
        add_pose(out, joint, relative_to=parent)
        sub(out, "parent", parent)
        sub(out, "child", joint.find("child").get("link"))
        if kind == "fixed":
            continue
        axis = sub(out, "axis")
        a = joint.find("axis")
        sub(axis, "xyz", a.get("xyz") if a is not None else "1 0 0")
        limit = joint.find("limit")
        if limit is not None:
            lim = sub(axis, "limit")
            for urdf_key, sdf_key in (("lower", "lower"), ("upper", "upper"), ("effort", "effort"), ("velocity", "velocity")):
                if limit.get(urdf_key) is not None and (kind != "continuous" or urdf_key in ("effort", "velocity")):
                    sub(lim, sdf_key, limit.get(urdf_key))
    ET.indent(sdf, "  ")
    source = Path(urdf_file).name
    return (f'<?xml version="1.0"?>\n<!-- Generated by tools/make_sdf.py from {source}; edit the URDF and '
            f'regenerate. -->\n' + ET.tostring(sdf, encoding="unicode") + "\n")


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("urdf")
    p.add_argument("-o", "--output", help="the SDF file (default: beside the URDF, .sdf)")
    a = p.parse_args()
    try:
        text = convert(a.urdf)
    except (ET.ParseError, OSError) as e:
        fail(a.urdf, str(e))
    Path(a.output or Path(a.urdf).with_suffix(".sdf")).write_text(text)


if __name__ == "__main__":
    main()
