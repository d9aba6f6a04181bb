// An independent MAVLink peer for cinefleet's codec tests: npm's node-mavlink (installed at test time,
// never linked into cinefleet). Written for tests/peers/mavlink/mavlink_peer_test.cpp.
//   node peer.mjs decode FILE          every frame in FILE: one JSON line each (fields by their
//                                      common.xml or ardupilotmega.xml names), then a line with the CRC error count
//   node peer.mjs encode FILE ID...    one frame per message id into FILE, each field set by the rule
//                                      below; prints the values set as one JSON object per line
//   node peer.mjs known ID...          the ids among ID... that node-mavlink has a definition of, one
//                                      JSON array
import { readFileSync, writeFileSync } from 'fs'
import { Readable } from 'stream'
// node-mavlink is CommonJS: its default export holds every name (named imports depend on node's guess).
import mavlink from 'node-mavlink'

const { MavLinkPacketSplitter, MavLinkPacketParser, MavLinkProtocolV2, minimal, common, ardupilotmega } = mavlink

// ArduPilot's own dialect too: cinefleet reads EKF_STATUS_REPORT from it.
const REGISTRY = { ...minimal.REGISTRY, ...common.REGISTRY, ...ardupilotmega.REGISTRY }
const json = (o) => JSON.stringify(o, (k, v) => (typeof v === 'bigint' ? Number(v) : v))
const [mode, file, ...ids] = process.argv.slice(2)

// Field i of a message gets i + 1 (floats i + 1.5; text "field<i>"; array element k: i + 1 + k), so
// that a field read from the wrong offset shows.
function value(field, i) {
  const base = field.type.replace('[]', '')
  const one = (k) => {
    if (base === 'float' || base === 'double') return i + 1.5 + k
    if (base === 'uint64_t' || base === 'int64_t') return BigInt(i + 1 + k)
    return i + 1 + k
  }
  if (field.type === 'char[]') return 'field' + i
  if (field.length > 0) return Array.from({ length: field.length }, (_, k) => one(k))
  return one(0)
}

if (mode === 'decode') {
  let crcErrors = 0
  const splitter = new MavLinkPacketSplitter({}, { onCrcError: () => { crcErrors++ } })
  const reader = Readable.from([readFileSync(file)]).pipe(splitter).pipe(new MavLinkPacketParser())
  reader.on('data', (packet) => {
    const clazz = REGISTRY[packet.header.msgid]
    const fields = {}
    if (clazz) {
      const data = packet.protocol.data(packet.payload, clazz)
      for (const f of clazz.FIELDS) fields[f.source] = data[f.name]
    }
    console.log(json({ msgid: packet.header.msgid, name: clazz ? clazz.MSG_NAME : null, seq: packet.header.seq,
                       sysid: packet.header.sysid, compid: packet.header.compid, fields }))
  })
  reader.on('end', () => console.log(json({ crc_errors: crcErrors })))
} else if (mode === 'known') {
  console.log(json([file, ...ids].map(Number).filter((id) => REGISTRY[id] !== undefined)))
} else if (mode === 'encode') {
  const protocol = new MavLinkProtocolV2(1, 1)
  const buffers = []
  ids.forEach((id, seq) => {
    const clazz = REGISTRY[Number(id)]
    const message = new clazz()
    const set = {}
    clazz.FIELDS.forEach((f, i) => {
      message[f.name] = value(f, i)
      set[f.source] = message[f.name]
    })
    buffers.push(protocol.serialize(message, seq))
    console.log(json({ msgid: Number(id), fields: set }))
  })
  writeFileSync(file, Buffer.concat(buffers))
}
