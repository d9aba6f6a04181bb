// A small scripted PX4-like vehicle on npm's node-mavlink (installed at test time, never linked into
// cinefleet), for tests/peers/mavlink/mavlink_peer_test.cpp: cinefleet's vehicle layer flies it over UDP.
//   node peer_vehicle.mjs PORT LAT LON ALT
// It listens on 127.0.0.1:PORT and answers whoever sends to it, as PX4 does a companion: HEARTBEAT (PX4,
// its mode and armed state), positions, attitude, landed state and GPS at 20 Hz; COMMAND_LONG answered
// with COMMAND_ACK (arm, NAV_TAKEOFF to an altitude above mean sea level, DO_SET_MODE, NAV_LAND,
// SET_MESSAGE_INTERVAL); OFFBOARD refused without a setpoint in the last 0.5 s; setpoints flown; in
// OFFBOARD without setpoints for 1 s it holds. Its local origin is where it starts, LAT LON ALT: its
// mission's origin is not its business. Each command and mode change is printed as a JSON line, and a
// summary when it is stopped (SIGTERM).
import dgram from 'dgram'
import mavlink from 'node-mavlink'

const { MavLinkPacketSplitter, MavLinkPacketParser, MavLinkProtocolV2, minimal, common } = mavlink
const REGISTRY = { ...minimal.REGISTRY, ...common.REGISTRY }
const [port, lat0, lon0, alt0] = process.argv.slice(2).map(Number)
const json = (o) => console.log(JSON.stringify(o, (k, v) => (typeof v === 'bigint' ? Number(v) : v)))

const socket = dgram.createSocket('udp4')
const protocol = new MavLinkProtocolV2(1, 1)
let peer = null
let seq = 0
const start = performance.now()
const now = () => (performance.now() - start) / 1000

// A message by its common.xml field names.
function send(id, values) {
  const clazz = REGISTRY[id]
  const m = new clazz()
  for (const f of clazz.FIELDS) {
    if (f.source in values) m[f.name] = values[f.source]
  }
  if (peer) socket.send(protocol.serialize(m, seq++ & 255), peer.port, peer.address)
}

const PX4 = { hold: (4 << 16) | (3 << 24), takeoff: (4 << 16) | (2 << 24), land: (4 << 16) | (6 << 24), offboard: 6 << 16 }
const state = { armed: false, mode: 'hold', x: 0, y: 0, z: 0, vx: 0, vy: 0, vz: 0, takeoffZ: 0 }
const target = { at: -1e9, velocity: [0, 0, 0], position: null }
let setpoints = 0
let framesIn = 0
let crcErrors = 0

function setMode(mode) {
  if (state.mode === mode) return
  state.mode = mode
  json({ event: 'mode', mode, t: now() })
}

function onCommand(c) {
  let result = 3 // UNSUPPORTED
  switch (c.command) {
    case 511: result = 0; break
    case 400:
      state.armed = c.param1 === 1
      result = 0
      break
    case 22:
      if (!state.armed) { result = 2; break }
      state.takeoffZ = -(c.param7 - alt0)
      setMode('takeoff')
      result = 0
      break
    case 21: setMode('land'); result = 0; break
    case 176: {
      const custom = (c.param2 << 16) | (c.param3 << 24)
      if (custom === PX4.offboard) {
        if (now() - target.at > 0.5) {
          result = 1 // TEMPORARILY_REJECTED
          json({ event: 'offboard_refused', t: now() })
        } else {
          setMode('offboard')
          result = 0
        }
      } else if (custom === PX4.hold) { setMode('hold'); result = 0 } else if (custom === PX4.land) { setMode('land'); result = 0 }
      break
    }
  }
  json({ event: 'command', command: c.command, result, t: now() })
  send(77, { command: c.command, result, target_system: 191, target_component: 191 })
}

function onSetpoint(s) {
  setpoints++
  target.at = now()
  if ((s.type_mask & 7) === 7) {
    target.position = null
  } else {
    target.position = [s.x, s.y, s.z]
  }
  target.velocity = (s.type_mask & 0x38) === 0x38 ? [0, 0, 0] : [s.vx, s.vy, s.vz]
}

const splitter = new MavLinkPacketSplitter({}, { onCrcError: () => { crcErrors++ } })
const parser = splitter.pipe(new MavLinkPacketParser())
parser.on('data', (packet) => {
  framesIn++
  const clazz = REGISTRY[packet.header.msgid]
  if (!clazz) return
  const data = packet.protocol.data(packet.payload, clazz)
  const fields = {}
  for (const f of clazz.FIELDS) fields[f.source] = data[f.name]
  if (packet.header.msgid === 76) onCommand(fields)
  if (packet.header.msgid === 84) onSetpoint(fields)
})
socket.on('message', (msg, rinfo) => {
  peer = rinfo
  splitter.write(msg)
})

const dt = 0.05
setInterval(() => {
  // Its flight: the mode's velocity, integrated.
  let v = [0, 0, 0]
  if (state.mode === 'takeoff') {
    v = [0, 0, -1.5]
    if (state.z <= state.takeoffZ + 0.05) setMode('hold')
  } else if (state.mode === 'land') {
    v = [0, 0, 1.0]
  } else if (state.mode === 'offboard') {
    if (now() - target.at > 1.0) {
      setMode('hold')
    } else {
      v = [...target.velocity]
      if (target.position) for (let i = 0; i < 3; i++) v[i] += 1.0 * (target.position[i] - [state.x, state.y, state.z][i])
    }
  }
  if (!state.armed) v = [0, 0, 0]
  state.x += v[0] * dt; state.y += v[1] * dt; state.z += v[2] * dt
  ;[state.vx, state.vy, state.vz] = v
  if (state.z >= 0) {
    state.z = 0
    if (state.mode === 'land' && state.armed) { state.armed = false; json({ event: 'disarmed', t: now() }) }
  }
  const boot = Math.floor(now() * 1000)
  const landed = !state.armed || state.z > -0.05 ? 1 : state.mode === 'land' ? 4 : state.mode === 'takeoff' ? 3 : 2
  send(0, { type: 2, autopilot: 12, base_mode: 1 | (state.armed ? 128 : 0), custom_mode: PX4[state.mode], system_status: state.armed ? 4 : 3, mavlink_version: 3 })
  send(32, { time_boot_ms: boot, x: state.x, y: state.y, z: state.z, vx: state.vx, vy: state.vy, vz: state.vz })
  // Flat earth about its start: a scripted peer, not a geodesy reference (metres of error over km).
  const lat = lat0 + state.x / 111132.954
  const lon = lon0 + state.y / (111319.49 * Math.cos((lat0 * Math.PI) / 180))
  send(33, { time_boot_ms: boot, lat: Math.round(lat * 1e7), lon: Math.round(lon * 1e7), alt: Math.round((alt0 - state.z) * 1000), relative_alt: Math.round(-state.z * 1000), vx: Math.round(state.vx * 100), vy: Math.round(state.vy * 100), vz: Math.round(state.vz * 100), hdg: 0 })
  send(31, { time_boot_ms: boot, q1: 1, q2: 0, q3: 0, q4: 0 })
  send(245, { landed_state: landed })
  send(24, { fix_type: 3, satellites_visible: 12, eph: 80, lat: Math.round(lat * 1e7), lon: Math.round(lon * 1e7) })
}, dt * 1000)

socket.bind(port, '127.0.0.1', () => json({ event: 'listening', port }))
process.on('SIGTERM', () => {
  json({ event: 'summary', setpoints, frames_in: framesIn, crc_errors: crcErrors })
  process.exit(0)
})
