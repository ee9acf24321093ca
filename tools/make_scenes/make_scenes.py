#!/usr/bin/env python3
"""Writes the host's asset scenes (assets/scenes/*.gltf): glTF 2.0 files with embedded base64
buffers and polygon lights in the SHCLIP_polygon_light node extension (host/scene/README.md).

    python3 tools/make_scenes/make_scenes.py --output-dir assets/scenes   # (re)write the files
    python3 tools/make_scenes/make_scenes.py --check assets/scenes        # exit 1 if they differ

Scenes (world y up, metres; every light's vertices are given in its node's local frame):
  room_spheres.gltf    a floor and a back wall, one quad light over a row of 5 spheres from rough
                       to glossy (roughness 0.9 -> 0.1; the two glossiest are metallic).
  polygon_lights.gltf  7 lights of varied shapes over a floor and a sphere: a triangle, a tilted
                       quad, a pentagon, a concave L, a concave 4-point star (8 vertices), a quad
                       crossing the floor's plane (partly below the horizon of floor points) and a
                       two-sided quad whose plane contains the camera (seen edge-on).
  glossy_plane.gltf    in the spirit of Belcour et al. 2018, Fig. 3 (after Arvo 1995): one tilted
                       quad light over a large glossy plane (roughness 0.25), seen at a low angle.
  diffuse_quad.gltf    the smallest scene: one quad light over a plane of a diffuse-only material
                       (roughness 1, not metallic): no occluder, no glossy material, no effect beyond
                       polygon lights (host/features: its features are polygon-lights and diffuse).
  fog_quad.gltf        diffuse_quad's quad light and floor filled with a homogeneous
                       Henyey-Greenstein fog (SHCLIP_medium: extinction 0.15 / m, albedo 0.8, g = 0.5),
                       the camera looking past the light (features: polygon-lights, medium, diffuse).
  emitter_panel.gltf   diffuse_quad's light as a band-limited emitter (SHCLIP_polygon_light.emission:
                       Legendre coefficients 0.6, 0.9, 0.5 of cos theta, mostly forward), seen from
                       0.8 m up (features: emitters, diffuse).
  shadow_board.gltf    diffuse_quad with a 0.5 m board 0.75 m up between light and floor (features:
                       polygon-lights, shadows, diffuse).
  portal_window.gltf   diffuse_quad's floor lit only by the sky (assets/environments/sky.exr) through
                       a 1.2 m x 1.2 m skylight portal 1.5 m up, facing down (SHCLIP_portal; features:
                       portals, diffuse).
  portal_fog_room.gltf the effects combined (issue 7): a matte floor in Henyey-Greenstein fog
                       (extinction 0.2 / m, albedo 0.8, g = 0.3), lit by a 0.8 m x 0.8 m quad light
                       and by the sky through a 1.2 m x 1.2 m skylight portal, both 2 m up and facing
                       down, with a sphere (radius 0.35 m) under the skylight that shadows the floor
                       (features: polygon-lights, portals, medium, shadows, diffuse, glossy).

Python 3 standard library only. Coordinates are rounded to 6 decimals before they are stored, so
the files do not depend on the last bit of the platform's sin and cos.
"""

import argparse
import base64
import json
import math
import pathlib
import struct
import sys

GENERATOR = "shclip tools/make_scenes/make_scenes.py"
LIGHT_EXTENSION = "SHCLIP_polygon_light"
PORTAL_EXTENSION = "SHCLIP_portal"
SPHERE_SEGMENTS = 32  # around the axis
SPHERE_RINGS = 16  # pole to pole


def rounded(values):
    return [round(float(v), 6) + 0.0 for v in values]  # + 0.0 turns -0.0 into 0.0


def add(a, b):
    return [x + y for x, y in zip(a, b)]


def sub(a, b):
    return [x - y for x, y in zip(a, b)]


def scale(a, s):
    return [x * s for x in a]


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def normalize(a):
    length = math.sqrt(dot(a, a))
    return [x / length for x in a]


def newell_normal(points):
    """The area vector of a planar polygon; it points to the side that sees it counter-clockwise."""
    total = [0.0, 0.0, 0.0]
    for i, p in enumerate(points):
        total = add(total, cross(p, points[(i + 1) % len(points)]))
    return scale(total, 0.5)


def axis_angle_quaternion(axis, degrees):
    """glTF rotation [x, y, z, w] for a right-handed rotation about a unit axis."""
    half = math.radians(degrees) / 2
    return rounded([axis[0] * math.sin(half), axis[1] * math.sin(half), axis[2] * math.sin(half), math.cos(half)])


def rotate(quaternion, v):
    """Rotates v by a unit quaternion [x, y, z, w] (v' = v + 2 w (q x v) + 2 q x (q x v))."""
    q = quaternion[:3]
    w = quaternion[3]
    t = scale(cross(q, v), 2)
    return add(add(v, scale(t, w)), cross(q, t))


def look_at_quaternion(eye, target):
    """The rotation of a glTF camera node at eye looking at target (camera -Z forward, +Y up)."""
    backward = normalize(sub(eye, target))  # the camera's +Z
    right = normalize(cross([0.0, 1.0, 0.0], backward))
    up = cross(backward, right)
    # Rotation matrix with columns right, up, backward, to a quaternion (Shepperd's method).
    m = [[right[0], up[0], backward[0]], [right[1], up[1], backward[1]], [right[2], up[2], backward[2]]]
    trace = m[0][0] + m[1][1] + m[2][2]
    if trace > 0:
        s = 2 * math.sqrt(1 + trace)
        q = [(m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s, s / 4]
    elif m[0][0] > m[1][1] and m[0][0] > m[2][2]:
        s = 2 * math.sqrt(1 + m[0][0] - m[1][1] - m[2][2])
        q = [s / 4, (m[0][1] + m[1][0]) / s, (m[0][2] + m[2][0]) / s, (m[2][1] - m[1][2]) / s]
    elif m[1][1] > m[2][2]:
        s = 2 * math.sqrt(1 + m[1][1] - m[0][0] - m[2][2])
        q = [(m[0][1] + m[1][0]) / s, s / 4, (m[1][2] + m[2][1]) / s, (m[0][2] - m[2][0]) / s]
    else:
        s = 2 * math.sqrt(1 + m[2][2] - m[0][0] - m[1][1])
        q = [(m[0][2] + m[2][0]) / s, (m[1][2] + m[2][1]) / s, s / 4, (m[1][0] - m[0][1]) / s]
    return rounded(normalize(q))


class Mesh:
    """Triangles with per-vertex normals, counter-clockwise seen from the front (outside)."""

    def __init__(self):
        self.positions = []
        self.normals = []
        self.triangles = []

    def check_orientation(self, outward):
        """Asserts every triangle's counter-clockwise normal agrees with outward(centroid, normal)."""
        for a, b, c in self.triangles:
            pa, pb, pc = self.positions[a], self.positions[b], self.positions[c]
            face = cross(sub(pb, pa), sub(pc, pa))
            centroid = scale(add(add(pa, pb), pc), 1 / 3)
            assert dot(face, outward(centroid)) > 0, "a triangle is wound clockwise"


def quad_mesh(corner, edge_u, edge_v):
    """A rectangle corner + s edge_u + t edge_v, front side towards edge_u x edge_v."""
    mesh = Mesh()
    normal = normalize(cross(edge_u, edge_v))
    for point in (corner, add(corner, edge_u), add(add(corner, edge_u), edge_v), add(corner, edge_v)):
        mesh.positions.append(rounded(point))
        mesh.normals.append(rounded(normal))
    mesh.triangles = [(0, 1, 2), (0, 2, 3)]
    mesh.check_orientation(lambda centroid: normal)
    return mesh


def unit_sphere_mesh():
    """A UV sphere of radius 1: SPHERE_SEGMENTS around the y axis, SPHERE_RINGS pole to pole."""
    mesh = Mesh()
    mesh.positions.append([0.0, 1.0, 0.0])
    for ring in range(1, SPHERE_RINGS):
        theta = math.pi * ring / SPHERE_RINGS
        for segment in range(SPHERE_SEGMENTS):
            phi = 2 * math.pi * segment / SPHERE_SEGMENTS
            mesh.positions.append(rounded([math.sin(theta) * math.cos(phi), math.cos(theta),
                                           -math.sin(theta) * math.sin(phi)]))
    mesh.positions.append([0.0, -1.0, 0.0])
    mesh.normals = [list(p) for p in mesh.positions]
    south = len(mesh.positions) - 1

    def ring_vertex(ring, segment):  # ring 1 .. SPHERE_RINGS - 1
        return 1 + (ring - 1) * SPHERE_SEGMENTS + segment % SPHERE_SEGMENTS

    for segment in range(SPHERE_SEGMENTS):
        mesh.triangles.append((0, ring_vertex(1, segment), ring_vertex(1, segment + 1)))
        for ring in range(1, SPHERE_RINGS - 1):
            a, b = ring_vertex(ring, segment), ring_vertex(ring, segment + 1)
            c, d = ring_vertex(ring + 1, segment), ring_vertex(ring + 1, segment + 1)
            mesh.triangles.append((a, c, d))
            mesh.triangles.append((a, d, b))
        mesh.triangles.append((south, ring_vertex(SPHERE_RINGS - 1, segment + 1),
                               ring_vertex(SPHERE_RINGS - 1, segment)))
    mesh.check_orientation(lambda centroid: centroid)
    return mesh


def regular_polygon(count, radius, start_degrees=90.0):
    """A regular polygon in the local xy plane, counter-clockwise seen from +z."""
    return [rounded([radius * math.cos(math.radians(start_degrees + 360.0 * i / count)),
                     radius * math.sin(math.radians(start_degrees + 360.0 * i / count)), 0.0])
            for i in range(count)]


def star_polygon(points, outer_radius, inner_radius):
    """A concave star with 2 * points vertices in the local xy plane, counter-clockwise seen from +z."""
    vertices = []
    for i in range(2 * points):
        radius = outer_radius if i % 2 == 0 else inner_radius
        angle = math.radians(90.0 + 180.0 * i / points)
        vertices.append(rounded([radius * math.cos(angle), radius * math.sin(angle), 0.0]))
    return vertices


class GltfWriter:
    """Collects meshes, materials, nodes and lights, then writes one .gltf with one embedded buffer."""

    def __init__(self):
        self.buffer = bytearray()
        self.gltf = {
            "asset": {"version": "2.0", "generator": GENERATOR},
            "extensionsUsed": [LIGHT_EXTENSION],
            "scene": 0,
            "scenes": [{"name": "scene", "nodes": []}],
            "nodes": [],
            "meshes": [],
            "materials": [],
            "cameras": [],
            "accessors": [],
            "bufferViews": [],
            "buffers": [],
        }
        self.geometry = {}

    def add_view(self, data, target):
        while len(self.buffer) % 4:
            self.buffer.append(0)
        view = {"buffer": 0, "byteOffset": len(self.buffer), "byteLength": len(data), "target": target}
        self.buffer.extend(data)
        self.gltf["bufferViews"].append(view)
        return len(self.gltf["bufferViews"]) - 1

    def add_accessor(self, accessor):
        self.gltf["accessors"].append(accessor)
        return len(self.gltf["accessors"]) - 1

    def add_geometry(self, name, mesh):
        """Stores a mesh's buffers once; meshes sharing them differ only in material."""
        float_data = lambda vectors: b"".join(struct.pack("<3f", *v) for v in vectors)
        stored = [list(struct.unpack("<3f", struct.pack("<3f", *p))) for p in mesh.positions]
        position_view = self.add_view(float_data(mesh.positions), 34962)
        normal_view = self.add_view(float_data(mesh.normals), 34962)
        index_format = "<H" if len(mesh.positions) < 65536 else "<I"
        index_data = b"".join(struct.pack(index_format, i) for triangle in mesh.triangles for i in triangle)
        index_view = self.add_view(index_data, 34963)
        attributes = {
            "POSITION": self.add_accessor({
                "bufferView": position_view, "componentType": 5126, "count": len(mesh.positions), "type": "VEC3",
                "min": [min(p[k] for p in stored) for k in range(3)],
                "max": [max(p[k] for p in stored) for k in range(3)]}),
            "NORMAL": self.add_accessor({
                "bufferView": normal_view, "componentType": 5126, "count": len(mesh.normals), "type": "VEC3"}),
        }
        indices = self.add_accessor({"bufferView": index_view, "componentType": 5123 if index_format == "<H" else 5125,
                                     "count": 3 * len(mesh.triangles), "type": "SCALAR"})
        self.geometry[name] = (attributes, indices)

    def add_material(self, name, base_color, metallic, roughness):
        self.gltf["materials"].append({
            "name": name,
            "pbrMetallicRoughness": {"baseColorFactor": rounded(list(base_color) + [1.0]),
                                     "metallicFactor": metallic, "roughnessFactor": roughness}})
        return len(self.gltf["materials"]) - 1

    def add_node(self, node):
        self.gltf["nodes"].append(node)
        self.gltf["scenes"][0]["nodes"].append(len(self.gltf["nodes"]) - 1)

    def add_mesh_node(self, name, geometry, material, translation=None, scale_factor=None):
        attributes, indices = self.geometry[geometry]
        self.gltf["meshes"].append({"name": name, "primitives": [
            {"attributes": dict(attributes), "indices": indices, "material": material, "mode": 4}]})
        node = {"name": name, "mesh": len(self.gltf["meshes"]) - 1}
        if translation is not None:
            node["translation"] = rounded(translation)
        if scale_factor is not None:
            node["scale"] = rounded([scale_factor] * 3)
        self.add_node(node)

    def add_light(self, name, vertices, radiance, translation, rotation=None, two_sided=False, emission=None):
        """A light node; vertices in the node's frame, counter-clockwise seen from the front;
        `emission`: the Legendre coefficients of a band-limited emission profile (None: uniform)."""
        assert 3 <= len(vertices) <= 8
        light = {"vertices": [rounded(v) for v in vertices], "radiance": rounded(radiance)}
        if two_sided:
            light["twoSided"] = True
        if emission is not None:
            assert not two_sided  # a profile is defined about the front normal
            light["emission"] = {"zonal": rounded(emission)}
        node = {"name": name, "translation": rounded(translation)}
        if rotation is not None:
            node["rotation"] = rotation
        node["extensions"] = {LIGHT_EXTENSION: light}
        self.add_node(node)

    def add_portal(self, name, vertices, environment, translation):
        """A portal node onto an environment map (a file relative to the glTF's folder); vertices in
        the node's frame, counter-clockwise seen from the front (the side that looks through it)."""
        assert 3 <= len(vertices) <= 8
        self.add_node({"name": name, "translation": rounded(translation),
                       "extensions": {PORTAL_EXTENSION: {"vertices": [rounded(v) for v in vertices],
                                                         "environment": environment}}})

    def add_camera(self, eye, target, yfov_degrees):
        self.gltf["cameras"].append({"name": "camera", "type": "perspective", "perspective": {
            "yfov": round(math.radians(yfov_degrees), 6), "znear": 0.05, "zfar": 100.0}})
        self.add_node({"name": "camera", "camera": len(self.gltf["cameras"]) - 1, "translation": rounded(eye),
                       "rotation": look_at_quaternion(eye, target)})

    def text(self):
        self.gltf["buffers"] = [{"byteLength": len(self.buffer),
                                 "uri": "data:application/octet-stream;base64," +
                                        base64.b64encode(bytes(self.buffer)).decode("ascii")}]
        return format_json(self.gltf) + "\n"


def format_json(value, indent=0):
    """JSON with one key per line, but arrays of numbers (and arrays of those) on one line."""
    is_number = lambda v: isinstance(v, (int, float)) and not isinstance(v, bool)
    if isinstance(value, list) and all(is_number(v) or (isinstance(v, list) and all(map(is_number, v)))
                                       for v in value):
        return json.dumps(value)
    inner = " " * (indent + 1)
    if isinstance(value, dict):
        items = [f"{inner}{json.dumps(key)}: {format_json(item, indent + 1)}" for key, item in value.items()]
        return "{\n" + ",\n".join(items) + "\n" + " " * indent + "}" if items else "{}"
    if isinstance(value, list):
        items = [inner + format_json(item, indent + 1) for item in value]
        return "[\n" + ",\n".join(items) + "\n" + " " * indent + "]" if items else "[]"
    return json.dumps(value)


def light_world_vertices(vertices, translation, rotation):
    return [add(rotate(rotation, v) if rotation else v, translation) for v in vertices]


def room_spheres():
    writer = GltfWriter()
    # 12 m wide, so that floor and wall fill the camera's view (16:9 and wider up to 2:1).
    writer.add_geometry("floor", quad_mesh([-6.0, 0.0, 3.0], [12.0, 0.0, 0.0], [0.0, 0.0, -7.0]))
    writer.add_geometry("back_wall", quad_mesh([-6.0, 0.0, -4.0], [12.0, 0.0, 0.0], [0.0, 4.0, 0.0]))
    writer.add_geometry("sphere", unit_sphere_mesh())
    floor = writer.add_material("floor", (0.6, 0.6, 0.6), 0.0, 0.7)
    wall = writer.add_material("back_wall", (0.7, 0.65, 0.6), 0.0, 0.9)
    writer.add_mesh_node("floor", "floor", floor)
    writer.add_mesh_node("back_wall", "back_wall", wall)
    spheres = [  # (name, base colour, metallic, roughness): rough to glossy
        ("sphere_rough_red", (0.8, 0.15, 0.1), 0.0, 0.9),
        ("sphere_green", (0.15, 0.6, 0.2), 0.0, 0.7),
        ("sphere_blue", (0.15, 0.25, 0.8), 0.0, 0.5),
        ("sphere_gold", (1.0, 0.766, 0.336), 1.0, 0.3),
        ("sphere_glossy_silver", (0.95, 0.93, 0.88), 1.0, 0.1),
    ]
    for i, (name, color, metallic, roughness) in enumerate(spheres):
        material = writer.add_material(name, color, metallic, roughness)
        writer.add_mesh_node(name, "sphere", material, translation=[-2.0 + i, 0.45, -1.0], scale_factor=0.45)
    # A 3 m x 1 m quad 3.2 m up, facing down: counter-clockwise seen from below.
    quad = [[-1.5, 0.0, -0.5], [1.5, 0.0, -0.5], [1.5, 0.0, 0.5], [-1.5, 0.0, 0.5]]
    assert newell_normal(quad)[1] < 0
    writer.add_light("ceiling_light", quad, [10.0, 9.5, 9.0], translation=[0.0, 3.2, -1.1])
    writer.add_camera([0.0, 1.6, 4.0], [0.0, 0.6, -1.0], 40.0)
    return writer.text()


def polygon_lights():
    writer = GltfWriter()
    writer.add_geometry("floor", quad_mesh([-6.0, 0.0, 4.0], [12.0, 0.0, 0.0], [0.0, 0.0, -10.0]))
    writer.add_geometry("sphere", unit_sphere_mesh())
    writer.add_mesh_node("floor", "floor", writer.add_material("floor", (0.7, 0.7, 0.7), 0.0, 0.35))
    writer.add_mesh_node("sphere", "sphere", writer.add_material("sphere", (0.9, 0.9, 0.9), 0.0, 0.3),
                         translation=[-0.9, 0.5, -0.6], scale_factor=0.5)
    eye = [0.0, 2.2, 6.5]
    facing_down = axis_angle_quaternion([1.0, 0.0, 0.0], 90.0)  # local +z to world -y
    triangle = [[-0.6, 0.0, -0.4], [0.6, 0.0, -0.4], [0.0, 0.0, 0.6]]  # counter-clockwise from below
    assert newell_normal(triangle)[1] < 0
    writer.add_light("triangle", triangle, [6.0, 2.0, 1.0], translation=[-2.5, 2.5, -1.5])
    tilted = axis_angle_quaternion([1.0, 0.0, 0.0], 30.0)  # local +z to (0, -0.5, 0.87): down, towards the camera
    writer.add_light("tilted_quad", [[-0.5, -0.3, 0.0], [0.5, -0.3, 0.0], [0.5, 0.3, 0.0], [-0.5, 0.3, 0.0]],
                     [1.0, 3.0, 6.0], translation=[2.5, 1.6, -2.0], rotation=tilted)
    writer.add_light("pentagon", regular_polygon(5, 0.5), [4.0, 4.0, 4.0], translation=[0.3, 2.8, -1.0],
                     rotation=facing_down)
    concave_l = [[0.0, 0.0, 0.0], [1.2, 0.0, 0.0], [1.2, 0.4, 0.0], [0.4, 0.4, 0.0], [0.4, 1.2, 0.0], [0.0, 1.2, 0.0]]
    writer.add_light("concave_l", concave_l, [2.0, 5.0, 2.0], translation=[-3.2, 0.3, -3.5])
    writer.add_light("star", star_polygon(4, 0.6, 0.25), [5.0, 4.0, 1.5], translation=[1.6, 2.6, 0.6],
                     rotation=facing_down)
    # Vertical, facing +z turned 35 degrees about y, from 0.6 m below the floor to 1.0 m above it.
    crossing = [[-0.7, -0.6, 0.0], [0.7, -0.6, 0.0], [0.7, 1.0, 0.0], [-0.7, 1.0, 0.0]]
    crossing_rotation = axis_angle_quaternion([0.0, 1.0, 0.0], -35.0)
    world = light_world_vertices(crossing, [3.5, 0.0, -3.0], crossing_rotation)
    assert min(v[1] for v in world) < 0 < max(v[1] for v in world)
    writer.add_light("below_horizon_quad", crossing, [3.0, 3.0, 5.0], translation=[3.5, 0.0, -3.0],
                     rotation=crossing_rotation)
    # In the plane x = 0, which contains the camera: seen edge-on. Two-sided.
    edge_on = [[0.0, -0.5, -0.5], [0.0, -0.5, 0.5], [0.0, 0.5, 0.5], [0.0, 0.5, -0.5]]
    edge_on_translation = [0.0, 0.9, -3.0]
    normal = newell_normal(light_world_vertices(edge_on, edge_on_translation, None))
    assert abs(dot(normalize(normal), sub(eye, edge_on_translation))) < 1e-12
    writer.add_light("edge_on_two_sided_quad", edge_on, [4.0, 1.0, 4.0], translation=edge_on_translation,
                     two_sided=True)
    writer.add_camera(eye, [0.0, 0.6, -1.5], 50.0)
    return writer.text()


def glossy_plane():
    writer = GltfWriter()
    writer.add_geometry("plane", quad_mesh([-10.0, 0.0, 10.0], [20.0, 0.0, 0.0], [0.0, 0.0, -20.0]))
    writer.add_mesh_node("glossy_plane", "plane", writer.add_material("glossy_plane", (0.8, 0.8, 0.8), 1.0, 0.25))
    # 1.2 m x 0.8 m, its normal turned 60 degrees from +z down towards -y: it faces the camera and the plane.
    quad = [[-0.6, -0.4, 0.0], [0.6, -0.4, 0.0], [0.6, 0.4, 0.0], [-0.6, 0.4, 0.0]]
    writer.add_light("quad_light", quad, [8.0, 8.0, 8.0], translation=[0.0, 1.0, -1.5],
                     rotation=axis_angle_quaternion([1.0, 0.0, 0.0], 60.0))
    writer.add_camera([0.0, 0.9, 5.0], [0.0, 0.2, -1.0], 40.0)
    return writer.text()


def quad_light_over_matte_floor(emission=None):
    """A 1 m x 1 m quad light 1.5 m over an 8 m x 8 m matte floor (no camera yet); `emission`: the
    light's emission profile (add_light)."""
    writer = GltfWriter()
    writer.add_geometry("plane", quad_mesh([-4.0, 0.0, 4.0], [8.0, 0.0, 0.0], [0.0, 0.0, -8.0]))
    writer.add_mesh_node("diffuse_plane", "plane", writer.add_material("matte", (0.7, 0.7, 0.7), 0.0, 1.0))
    # Facing down: counter-clockwise seen from below.
    quad = [[-0.5, 0.0, -0.5], [0.5, 0.0, -0.5], [0.5, 0.0, 0.5], [-0.5, 0.0, 0.5]]
    assert newell_normal(quad)[1] < 0
    writer.add_light("quad_light", quad, [5.0, 5.0, 5.0], translation=[0.0, 1.5, 0.0], emission=emission)
    return writer


def diffuse_quad():
    writer = quad_light_over_matte_floor()
    writer.add_camera([0.0, 2.0, 4.0], [0.0, 0.0, 0.0], 45.0)
    return writer.text()


def fog_quad():
    writer = quad_light_over_matte_floor()
    # The medium (host/scene/README.md): forward scattering, so the fog glows most towards the light.
    writer.gltf["extensionsUsed"].append("SHCLIP_medium")
    writer.gltf["extensions"] = {"SHCLIP_medium": {"extinction": 0.15, "albedo": [0.8, 0.8, 0.8],
                                                   "phase": {"type": "henyey-greenstein", "g": 0.5}}}
    writer.add_camera([0.0, 1.0, 3.5], [0.0, 0.8, 0.0], 50.0)
    return writer.text()


def shadow_board():
    """diffuse_quad with a 0.5 m square board 0.75 m up between the light and the floor, facing up,
    of the floor's matte material: it shadows the floor's middle (penumbra and umbra)."""
    writer = quad_light_over_matte_floor()
    writer.add_geometry("board", quad_mesh([-0.25, 0.75, 0.25], [0.5, 0.0, 0.0], [0.0, 0.0, -0.5]))
    writer.add_mesh_node("board", "board", 0)
    writer.add_camera([0.0, 2.0, 4.0], [0.0, 0.0, 0.0], 45.0)
    return writer.text()


def emitter_panel():
    """diffuse_quad's light given a band-limited emission profile 0.6 + 0.9 P1 + 0.5 P2 of cos theta
    about its normal (2.0 straight down, 0.35 at grazing: mostly forward), seen from 0.8 m up so
    that the panel's emitting face is in view."""
    writer = quad_light_over_matte_floor(emission=[0.6, 0.9, 0.5])
    writer.add_camera([0.0, 0.8, 3.5], [0.0, 0.8, 0.0], math.degrees(0.9))
    return writer.text()


def portal_window():
    writer = GltfWriter()
    writer.gltf["extensionsUsed"] = [PORTAL_EXTENSION]
    writer.add_geometry("plane", quad_mesh([-4.0, 0.0, 4.0], [8.0, 0.0, 0.0], [0.0, 0.0, -8.0]))
    writer.add_mesh_node("diffuse_plane", "plane", writer.add_material("matte", (0.7, 0.7, 0.7), 0.0, 1.0))
    # Facing down (counter-clockwise seen from below): the floor looks up through it.
    window = [[-0.6, 0.0, -0.6], [0.6, 0.0, -0.6], [0.6, 0.0, 0.6], [-0.6, 0.0, 0.6]]
    assert newell_normal(window)[1] < 0
    writer.add_portal("skylight", window, "../environments/sky.exr", translation=[0.0, 1.5, 0.0])
    writer.add_camera([0.0, 2.0, 4.0], [0.0, 0.0, 0.0], 45.0)
    return writer.text()


def portal_fog_room():
    """The combined scene: polygon light + portal window + fog + an occluder (portal_fog_room.gltf)."""
    writer = GltfWriter()
    writer.gltf["extensionsUsed"].extend([PORTAL_EXTENSION, "SHCLIP_medium"])
    writer.gltf["extensions"] = {"SHCLIP_medium": {"extinction": 0.2, "albedo": [0.8, 0.8, 0.8],
                                                   "phase": {"type": "henyey-greenstein", "g": 0.3}}}
    writer.add_geometry("plane", quad_mesh([-3.0, 0.0, 3.0], [6.0, 0.0, 0.0], [0.0, 0.0, -6.0]))
    writer.add_mesh_node("floor", "plane", writer.add_material("matte", (0.7, 0.7, 0.7), 0.0, 1.0))
    writer.add_geometry("sphere", unit_sphere_mesh())
    writer.add_mesh_node("occluder", "sphere", writer.add_material("occluder", (0.6, 0.5, 0.4), 0.0, 0.5),
                         translation=[0.8, 0.6, 0.0], scale_factor=0.35)
    # Both facing down (counter-clockwise seen from below): the floor looks up at them.
    quad = [[-0.4, 0.0, -0.4], [0.4, 0.0, -0.4], [0.4, 0.0, 0.4], [-0.4, 0.0, 0.4]]
    window = [[-0.6, 0.0, -0.6], [0.6, 0.0, -0.6], [0.6, 0.0, 0.6], [-0.6, 0.0, 0.6]]
    assert newell_normal(quad)[1] < 0 and newell_normal(window)[1] < 0
    writer.add_light("quad_light", quad, [4.0, 4.0, 4.0], translation=[-1.2, 2.0, 0.0])
    writer.add_portal("skylight", window, "../environments/sky.exr", translation=[0.8, 2.0, 0.0])
    writer.add_camera([0.0, 1.3, 4.5], [0.0, 0.7, 0.0], 50.0)
    return writer.text()


SCENES = {
    "room_spheres.gltf": room_spheres,
    "polygon_lights.gltf": polygon_lights,
    "glossy_plane.gltf": glossy_plane,
    "diffuse_quad.gltf": diffuse_quad,
    "fog_quad.gltf": fog_quad,
    "portal_window.gltf": portal_window,
    "emitter_panel.gltf": emitter_panel,
    "shadow_board.gltf": shadow_board,
    "portal_fog_room.gltf": portal_fog_room,
}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    group = parser.add_mutually_exclusive_group(required=True)
    group.add_argument("--output-dir", type=pathlib.Path, help="write the scenes into this folder")
    group.add_argument("--check", type=pathlib.Path, metavar="DIR",
                       help="compare the scenes in DIR with what this script writes; exit 1 on a difference")
    arguments = parser.parse_args()
    differences = 0
    for name, make in SCENES.items():
        text = make()
        if arguments.output_dir:
            arguments.output_dir.mkdir(parents=True, exist_ok=True)
            (arguments.output_dir / name).write_text(text, encoding="ascii")
            print(f"wrote {arguments.output_dir / name} ({len(text)} bytes)")
            continue
        path = arguments.check / name
        if not path.exists():
            print(f"{path}: missing (run make_scenes.py --output-dir {arguments.check})")
            differences += 1
        elif path.read_text(encoding="ascii") != text:
            print(f"{path}: differs from what make_scenes.py writes now (run make_scenes.py --output-dir "
                  f"{arguments.check})")
            differences += 1
        else:
            print(f"{path}: up to date")
    return 1 if differences else 0


if __name__ == "__main__":
    sys.exit(main())
