// The camera's pointing as the autopilot logged it, from its own flight log, for a test to set beside the
// gimbal attitude the vehicle layer reported over MAVLink.
//   node gimbal_log.mjs LOG
// LOG: a PX4 ulog (.ulg), read with npm's @foxglove/ulog; or an ArduPilot dataflash log (.BIN), read
// below: no packaged reader of it exists in Debian or npm, and the format describes itself (FMT
// records), so the reader needs no ArduPilot definitions.
// Prints one JSON object: {format, armed_at (s of the log's clock), samples: [[t, heading_deg, tilt_deg]]}:
// the optical axis's heading (clockwise from north) and tilt (positive below the horizon).
import { readFileSync } from "node:fs";

const file = process.argv[2];
const deg = 180 / Math.PI;

// The direction an axis (north, east, down) points.
function heading_and_tilt([n, e, d]) {
  const norm = Math.hypot(n, e, d);
  return [Math.atan2(e, n) * deg, Math.asin(d / norm) * deg];
}

// A vector rotated by the quaternion [w, x, y, z].
function rotate([w, x, y, z], [vx, vy, vz]) {
  const tx = 2 * (y * vz - z * vy), ty = 2 * (z * vx - x * vz), tz = 2 * (x * vy - y * vx);
  return [vx + w * tx + (y * tz - z * ty), vy + w * ty + (z * tx - x * tz), vz + w * tz + (x * ty - y * tx)];
}

// The optical axis of a camera on joints at `yaw` then `pitch` (nose up positive) relative to the body,
// radians, in the body's frame (forward, right, down).
function axis_in_body(pitch, yaw) {
  return [Math.cos(pitch) * Math.cos(yaw), Math.cos(pitch) * Math.sin(yaw), -Math.sin(pitch)];
}

// The quaternion of a body at Euler angles (roll, pitch, yaw; z-y-x), radians.
function quat_of_euler(roll, pitch, yaw) {
  const [cr, sr, cp, sp, cy, sy] = [roll, roll, pitch, pitch, yaw, yaw].map((a, i) => (i % 2 ? Math.sin : Math.cos)(a / 2));
  return [cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy];
}

// PX4: with its own AUX outputs as the gimbal (MNT_MODE_OUT 0), gimbal_controls holds the angles it
// drives relative to the body (roll, pitch, yaw, each scaled by 2/MNT_RANGE_*); the body is
// vehicle_attitude's (FRD to NED).
async function from_ulog() {
  const { ULog } = await import("@foxglove/ulog");
  const { FileReader } = await import("@foxglove/ulog/node.js");
  const log = new ULog(new FileReader(file));
  await log.open();
  const names = new Map();
  for (const [id, s] of log.subscriptions) names.set(id, s.name);
  const range = { MNT_RANGE_PITCH: 90, MNT_RANGE_YAW: 360 };
  for (const k of Object.keys(range)) if (log.header.parameters.has(k)) range[k] = log.header.parameters.get(k).value;
  let attitude = null, armed_at = null;
  const samples = [];
  for await (const m of log.readMessages()) {
    if (m.type === 80 && m.key.split(" ")[1] in range) range[m.key.split(" ")[1]] = Number(m.value);
    if (m.type !== 68) continue;
    const name = names.get(m.msgId), v = m.value, t = Number(v.timestamp) * 1e-6;
    if (name === "vehicle_attitude") attitude = v.q;
    if (name === "vehicle_status" && v.arming_state === 2 && armed_at === null) armed_at = t;
    if (name !== "gimbal_controls" || attitude === null) continue;
    const pitch = (v.control[1] * range.MNT_RANGE_PITCH) / 2 / deg, yaw = (v.control[2] * range.MNT_RANGE_YAW) / 2 / deg;
    samples.push([t, ...heading_and_tilt(rotate(attitude, axis_in_body(pitch, yaw)))]);
  }
  return { format: "ulog", armed_at, samples };
}

// ArduPilot: MNT holds the angles a servo mount drives its servos to, relative to the body (Roll, Pitch
// nose up positive, YawB; degrees; its YawE is YawB plus the vehicle's yaw, which leaves the vehicle's
// lean out), and ATT the vehicle's attitude; ARM or the ARMED event (EV 10) its arming. By default
// ArduPilot starts its log at the arming.
function from_dataflash() {
  const bytes = readFileSync(file);
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const sizes = { b: 1, B: 1, M: 1, h: 2, H: 2, c: 2, C: 2, i: 4, I: 4, e: 4, E: 4, L: 4, f: 4, d: 8, q: 8, Q: 8,
                  n: 4, N: 16, Z: 64, a: 64 };
  const read = (c, at) => {
    switch (c) {
      case "b": return view.getInt8(at);
      case "B": case "M": return view.getUint8(at);
      case "h": return view.getInt16(at, true);
      case "H": return view.getUint16(at, true);
      case "c": return view.getInt16(at, true) / 100;
      case "C": return view.getUint16(at, true) / 100;
      case "i": case "L": return view.getInt32(at, true);
      case "I": return view.getUint32(at, true);
      case "e": return view.getInt32(at, true) / 100;
      case "E": return view.getUint32(at, true) / 100;
      case "f": return view.getFloat32(at, true);
      case "d": return view.getFloat64(at, true);
      case "q": return Number(view.getBigInt64(at, true));
      case "Q": return Number(view.getBigUint64(at, true));
      default: return bytes.subarray(at, at + sizes[c]).toString("latin1").replace(/\0.*$/s, "");
    }
  };
  const formats = new Map([[128, { name: "FMT", length: 89, format: "BBnNZ", columns: ["Type", "Length", "Name", "Format", "Columns"] }]]);
  let armed_at = null, attitude = null;
  const samples = [];
  for (let at = 0; at + 3 <= bytes.length; ) {
    const f = bytes[at] === 0xa3 && bytes[at + 1] === 0x95 ? formats.get(bytes[at + 2]) : undefined;
    if (!f || at + f.length > bytes.length) { at++; continue; }  // between records: a torn write
    const r = {};
    let field = at + 3;
    for (let k = 0; k < f.format.length; k++) { r[f.columns[k]] = read(f.format[k], field); field += sizes[f.format[k]]; }
    at += f.length;
    if (f.name === "FMT") formats.set(r.Type, { name: r.Name, length: r.Length, format: r.Format, columns: r.Columns.split(",") });
    const t = r.TimeUS * 1e-6, rad = 1 / deg;
    if (armed_at === null && ((f.name === "ARM" && r.ArmState === 1) || (f.name === "EV" && r.Id === 10))) armed_at = t;
    if (f.name === "ATT") attitude = quat_of_euler(r.Roll * rad, r.Pitch * rad, r.Yaw * rad);
    if (f.name === "MNT" && r.I === 0 && attitude !== null && Number.isFinite(r.Pitch) && Number.isFinite(r.YawB))
      samples.push([t, ...heading_and_tilt(rotate(attitude, axis_in_body(r.Pitch * rad, r.YawB * rad)))]);
  }
  return { format: "dataflash", armed_at, samples };
}

const out = file.endsWith(".ulg") ? await from_ulog() : from_dataflash();
console.log(JSON.stringify(out));
