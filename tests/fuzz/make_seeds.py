#!/usr/bin/env python3
"""Writes the committed seed corpora under tests/fuzz/corpus/ (run it again after changing it).
Every seed is generated here by hand: nothing is copied from the shared asset folder."""
import base64, json, os, struct

HERE = os.path.dirname(os.path.abspath(__file__))


def put(target, name, data):
    d = os.path.join(HERE, "corpus", target)
    os.makedirs(d, exist_ok=True)
    with open(os.path.join(d, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def pad4(b, fill=b"\0"):
    return b + fill * (-len(b) % 4)


class Doc:
    def __init__(self):
        self.bin = b""
        self.j = {"asset": {"version": "2.0"}, "bufferViews": [], "accessors": []}

    def acc(self, fmt, values, ctype, typ, count, target=None, minmax=None):
        data = pad4(struct.pack("<" + fmt * len(values), *values))
        view = {"buffer": 0, "byteOffset": len(self.bin), "byteLength": len(data)}
        if target:
            view["target"] = target
        self.j["bufferViews"].append(view)
        self.bin += data
        a = {"bufferView": len(self.j["bufferViews"]) - 1, "componentType": ctype,
             "type": typ, "count": count}
        if minmax:
            a["min"], a["max"] = minmax
        self.j["accessors"].append(a)
        return len(self.j["accessors"]) - 1

    def gltf(self):
        j = dict(self.j)
        uri = "data:application/octet-stream;base64," + base64.b64encode(self.bin).decode()
        j["buffers"] = [{"byteLength": len(self.bin), "uri": uri}]
        return json.dumps(j, indent=1)

    def glb(self):
        j = dict(self.j)
        j["buffers"] = [{"byteLength": len(self.bin)}]
        js = pad4(json.dumps(j, separators=(",", ":")).encode(), b" ")
        bn = pad4(self.bin)
        body = struct.pack("<II", len(js), 0x4E4F534A) + js + struct.pack("<II", len(bn), 0x004E4942) + bn
        return struct.pack("<III", 0x46546C67, 2, 12 + len(body)) + body


def triangle(doc, normals=False):
    pos = doc.acc("f", [0, 0, 0, 1, 0, 0, 0, 1, 0], 5126, "VEC3", 3, 34962,
                  ([0, 0, 0], [1, 1, 0]))
    idx = doc.acc("H", [0, 1, 2], 5123, "SCALAR", 3, 34963)
    attrs = {"POSITION": pos}
    if normals:
        attrs["NORMAL"] = doc.acc("f", [0, 0, 1] * 3, 5126, "VEC3", 3, 34962)
    return attrs, idx


def gltf_seeds():
    d = Doc()
    attrs, idx = triangle(d)
    d.j.update(meshes=[{"primitives": [{"attributes": attrs, "indices": idx}]}],
               nodes=[{"mesh": 0}], scenes=[{"nodes": [0]}], scene=0)
    put("gltf", "triangle.gltf", d.gltf())
    put("gltf", "triangle.glb", d.glb())

    # Hierarchy, skin, animation, material, camera, KHR light with a radius.
    d = Doc()
    attrs, idx = triangle(d, normals=True)
    attrs["JOINTS_0"] = d.acc("B", [0, 1, 0, 0] * 3, 5121, "VEC4", 3)
    attrs["WEIGHTS_0"] = d.acc("f", [0.5, 0.5, 0, 0] * 3, 5126, "VEC4", 3)
    attrs["TEXCOORD_0"] = d.acc("f", [0, 0, 1, 0, 0, 1], 5126, "VEC2", 3)
    ibm = d.acc("f", [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1] * 2, 5126, "MAT4", 2)
    times = d.acc("f", [0, 0.5, 1], 5126, "SCALAR", 3, minmax=([0], [1]))
    rots = d.acc("f", [0, 0, 0, 1, 0, 0.7071, 0, 0.7071, 0, 1, 0, 0], 5126, "VEC4", 3)
    trans = d.acc("f", [0, 0, 0] * 3 * 3, 5126, "VEC3", 9)
    d.j.update(
        meshes=[{"primitives": [{"attributes": attrs, "indices": idx, "material": 0}]}],
        materials=[{"pbrMetallicRoughness": {"baseColorFactor": [1, 0.5, 0.2, 1]},
                    "doubleSided": True}],
        cameras=[{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1}}],
        extensionsUsed=["KHR_lights_punctual"],
        extensions={"KHR_lights_punctual": {"lights": [
            {"type": "point", "intensity": 5, "extras": {"radius": 0.25}}]}},
        nodes=[{"children": [1, 3], "rotation": [0, 0, 0, 1]},
               {"children": [2], "translation": [0, 1, 0]},
               {"mesh": 0, "skin": 0},
               {"camera": 0, "matrix": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 5, 1]},
               {"extensions": {"KHR_lights_punctual": {"light": 0}}}],
        skins=[{"joints": [0, 1], "inverseBindMatrices": ibm}],
        animations=[{"samplers": [{"input": times, "output": rots, "interpolation": "LINEAR"},
                                  {"input": times, "output": trans,
                                   "interpolation": "CUBICSPLINE"}],
                     "channels": [{"sampler": 0, "target": {"node": 1, "path": "rotation"}},
                                  {"sampler": 1, "target": {"node": 0, "path": "translation"}}]}],
        scenes=[{"nodes": [0, 4]}], scene=0)
    put("gltf", "skinned_animated.gltf", d.gltf())
    put("gltf", "skinned_animated.glb", d.glb())

    # Sparse positions, a morph target, u32 indices, a triangle strip without indices.
    d = Doc()
    pos = d.acc("f", [0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0], 5126, "VEC3", 4, minmax=([0, 0, 0], [1, 1, 0]))
    sp_idx = d.acc("I", [2], 5125, "SCALAR", 1)
    sp_val = d.acc("f", [0, 2, 0], 5126, "VEC3", 1)
    acc = d.j["accessors"]
    acc[pos]["sparse"] = {"count": 1,
                          "indices": {"bufferView": acc[sp_idx]["bufferView"], "componentType": 5125},
                          "values": {"bufferView": acc[sp_val]["bufferView"]}}
    morph = d.acc("f", [0, 0, 1] * 4, 5126, "VEC3", 4)
    idx = d.acc("I", [0, 1, 2, 2, 1, 3], 5125, "SCALAR", 6)
    d.j.update(meshes=[{"primitives": [
        {"attributes": {"POSITION": pos}, "indices": idx, "targets": [{"POSITION": morph}]},
        {"attributes": {"POSITION": pos}, "mode": 5, "targets": [{"POSITION": morph}]}], "weights": [0.5]}],
        nodes=[{"mesh": 0}], scenes=[{"nodes": [0]}], scene=0)
    put("gltf", "sparse_morph_strip.gltf", d.gltf())

    put("gltf", "empty.gltf", json.dumps({"asset": {"version": "2.0"}}))


def path_seeds():
    put("camera_path", "orbit.path", """penumbra-path 1
# a short orbit
interpolation catmull-rom
duration 4
key 0 position 0 1 5 target 0 0 0 fov 50
key 1 position 5 1 0 target 0 0 0
key 2.5 position 0 2 -5 target 0 0.5 0 fov 40
key 4 position -5 1 0 target 0 0 0
light 0 0 position 0 4 0 radius 0.2
light 0 4 position 2 4 0 radius 1
light 1 1 radius 0.5
animation 0 1
animation 2 0.5
mark 1.5 thumbnail one
""")
    put("camera_path", "bounds_rotation.path", """penumbra-path 1
interpolation linear
space bounds
key 0 position 0 0 2 rotation 0 0 0 1
key 3 position 2 0 0 rotation 0 0.7071068 0 0.7071068 fov 30
mark 3
""")
    put("camera_path", "still.path", "penumbra-path 1\nkey 0 position 1 2 3 target 0 0 0\n")


def wedge_seed(name, flags, verts, tris, lights, probes=(), tail=b""):
    counts = (len(verts) - 3) | (len(tris) - 1) << 3 | (len(lights) - 1) << 6
    b = bytes([flags, counts, 40])  # scale exponent 40 - 40 = 0: grid unit 1/16
    enc = lambda v: bytes(int(x * 16) & 0xFF for x in v)
    for v in verts:
        b += enc(v)
    for t in tris:
        b += bytes(t)
    for c, r in lights:
        b += enc(c) + bytes([r])
    for p in (list(probes) + [(0, 0, -4)] * 3)[:3]:
        b += enc(p)
    put("wedge", name, b + tail + bytes([16] * len(verts)))


def wedge_seeds():
    tet = [(-2, -2, -2), (2, -2, -2), (0, 2, -2), (0, 0, 2)]
    tet_tris = [(0, 2, 1), (0, 1, 3), (1, 2, 3), (2, 0, 3)]
    wedge_seed("tetra_one_light", 0, tet, tet_tris, [((0, 0, 6), 100)], [(0, 0, -6), (1, 0, -5)])
    wedge_seed("tetra_point_light", 0x40, tet, tet_tris, [((1, 1, 6), 0)])
    wedge_seed("tetra_light_inside", 0, tet, tet_tris, [((0, 0, -1), 120), ((3, 0, 3), 200)])
    # An open quad of two triangles plus a zero-area sliver and a repeated vertex.
    quad = [(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0), (0, -1, 0), (-1, -1, 0)]
    wedge_seed("open_quad_sliver", 0x01, quad, [(0, 1, 2), (0, 2, 3), (0, 4, 1), (5, 1, 2)],
               [((0, 0, 4), 90), ((2, 2, 3), 0), ((0, 0, 0.5), 255)])
    # Non-manifold: three triangles sharing one edge; bad winding on one.
    nm = [(0, 0, 0), (0, 0, 1), (1, 0, 0), (-1, 0, 0), (0, 1, 0)]
    wedge_seed("non_manifold", 0x22, nm, [(0, 1, 2), (0, 1, 3), (1, 0, 4), (0, 1, 4)],
               [((0.5, 0.5, 4), 80)])


gltf_seeds()
path_seeds()
wedge_seeds()
