// Decodes a walk log's 3D scene channels with the reference libraries (@mcap/core, @foxglove/rosmsg
// parse, @foxglove/rosmsg-serialization MessageReader) and prints JSON on stdout:
//  - per channel: topic, schema name, how many messages decoded (every message of every ros1
//    channel is decoded; the first failure ends the script with exit 1);
//  - /tf: for every message, the world pose of every frame rebuilt by chaining the transforms
//    of that message and of /tf_static from "world" (x y z qx qy qz qw per frame; the frames of
//    /tf first, then those only /tf_static has), and the parent of each frame;
//  - /scene, /scene/footprints, /scene/static (every visualization_msgs/MarkerArray channel):
//    markers per namespace over all of them and messages per topic, the frame ids used, the
//    texts of labels, every frame id checked against the /tf and /tf_static frames (unknown
//    frames are listed);
//  - /robot_description: the text of its first message.
// Usage: node read_scene.js FILE
"use strict";
const fs = require("fs/promises");
const { McapIndexedReader } = require("@mcap/core");
const { loadDecompressHandlers } = require("@mcap/support");
const { FileHandleReadable } = require("@mcap/nodejs");
const { parse } = require("@foxglove/rosmsg");
const { MessageReader } = require("@foxglove/rosmsg-serialization");

function qmul(a, b) {  // quaternions as [x, y, z, w]
  return [a[3] * b[0] + a[0] * b[3] + a[1] * b[2] - a[2] * b[1],
          a[3] * b[1] - a[0] * b[2] + a[1] * b[3] + a[2] * b[0],
          a[3] * b[2] + a[0] * b[1] - a[1] * b[0] + a[2] * b[3],
          a[3] * b[3] - a[0] * b[0] - a[1] * b[1] - a[2] * b[2]];
}
function rotate(q, v) {
  const p = qmul(qmul(q, [v[0], v[1], v[2], 0]), [-q[0], -q[1], -q[2], q[3]]);
  return [p[0], p[1], p[2]];
}

async function main() {
  const path = process.argv[2];
  const handle = await fs.open(path, "r");
  const reader = await McapIndexedReader.Initialize({
    readable: new FileHandleReadable(handle), decompressHandlers: await loadDecompressHandlers() });
  const out = { channels: {}, tf: { frames: null, parents: null, stamps: [], poses: [], static_frames: [] },
                scene: { messages: 0, messages_by_topic: {}, namespaces: {}, frame_ids: [], unknown_frames: [],
                         labels: [], max_markers: 0, constants_ok: false },
                robot_description: null };
  const decoders = new Map();
  for (const [id, ch] of reader.channelsById) {
    const schema = reader.schemasById.get(ch.schemaId);
    const defs = parse(new TextDecoder().decode(schema.data));
    decoders.set(id, { topic: ch.topic, schema: schema.name, reader: new MessageReader(defs) });
    out.channels[ch.topic] = { schema_name: schema.name, encoding: ch.messageEncoding, decoded: 0,
                               types: defs.length };
    if (schema.name === "visualization_msgs/MarkerArray") {
      const marker = defs.find((d) => d.name === "visualization_msgs/Marker");
      const c = Object.fromEntries(marker.definitions.filter((f) => f.isConstant).map((f) => [f.name, f.value]));
      out.scene.constants_ok = c.CUBE === 1 && c.TEXT_VIEW_FACING === 9 && c.TRIANGLE_LIST === 11 && c.DELETE === 2;
    }
  }
  const frameIds = new Set(), sceneFrames = new Set();
  const staticParent = {}, staticLocal = {};
  for await (const msg of reader.readMessages({ validateCrcs: true })) {
    const d = decoders.get(msg.channelId);
    const value = d.reader.readMessage(msg.data);
    out.channels[d.topic].decoded++;
    if (d.topic === "/tf_static") {
      for (const t of value.transforms) {
        const tr = t.transform.translation, r = t.transform.rotation;
        staticParent[t.child_frame_id] = t.header.frame_id;
        staticLocal[t.child_frame_id] = { p: [tr.x, tr.y, tr.z], q: [r.x, r.y, r.z, r.w] };
        frameIds.add(t.child_frame_id);
        frameIds.add(t.header.frame_id);
        if (!out.tf.static_frames.includes(t.child_frame_id)) out.tf.static_frames.push(t.child_frame_id);
      }
    } else if (d.topic === "/tf") {
      const parent = { ...staticParent }, local = { ...staticLocal };
      for (const t of value.transforms) {
        const tr = t.transform.translation, r = t.transform.rotation;
        parent[t.child_frame_id] = t.header.frame_id;
        local[t.child_frame_id] = { p: [tr.x, tr.y, tr.z], q: [r.x, r.y, r.z, r.w] };
        frameIds.add(t.child_frame_id);
        frameIds.add(t.header.frame_id);
      }
      if (out.tf.frames === null) {
        const own = value.transforms.map((t) => t.child_frame_id);
        out.tf.frames = own.concat(Object.keys(staticParent).filter((f) => !own.includes(f)));
        out.tf.parents = out.tf.frames.map((f) => parent[f]);
      }
      const world = { world: { p: [0, 0, 0], q: [0, 0, 0, 1] } };
      const resolve = (f, depth) => {
        if (world[f]) return world[f];
        if (depth > 100 || !(f in parent)) throw new Error(`/tf: frame ${f} does not chain to world`);
        const P = resolve(parent[f], depth + 1), L = local[f];
        const rp = rotate(P.q, L.p);
        return (world[f] = { p: [P.p[0] + rp[0], P.p[1] + rp[1], P.p[2] + rp[2]], q: qmul(P.q, L.q) });
      };
      out.tf.stamps.push(value.transforms[0].header.stamp.sec * 1e9 + value.transforms[0].header.stamp.nsec);
      out.tf.poses.push(out.tf.frames.map((f) => { const w = resolve(f, 0); return [...w.p, ...w.q]; }));
    } else if (d.schema === "visualization_msgs/MarkerArray") {
      out.scene.messages++;
      out.scene.messages_by_topic[d.topic] = (out.scene.messages_by_topic[d.topic] || 0) + 1;
      out.scene.max_markers = Math.max(out.scene.max_markers, value.markers.length);
      for (const m of value.markers) {
        out.scene.namespaces[m.ns] = (out.scene.namespaces[m.ns] || 0) + 1;
        sceneFrames.add(m.header.frame_id);
        if (m.text && out.scene.labels.length < 200) out.scene.labels.push(m.text);
      }
    } else if (d.topic === "/robot_description" && out.robot_description === null) {
      out.robot_description = value.data;
    }
  }
  await handle.close();
  out.scene.frame_ids = [...sceneFrames].sort();
  out.scene.unknown_frames = out.scene.frame_ids.filter((f) => !frameIds.has(f));
  process.stdout.write(JSON.stringify(out));
}

main().catch((e) => {
  process.stderr.write("reference reader error: " + (e && e.stack ? e.stack : e) + "\n");
  process.exit(1);
});
