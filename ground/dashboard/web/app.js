// The director's page: the view the dashboard pushes (GET /api/stream, Server-Sent Events: sections that
// changed), drawn on a map in the mission's local ENU metres (tiles only from this machine), a table of drones, the
// events and alarms with their buttons, and a timeline. Commands are JSON POSTs; every one asks first.
"use strict";

const state = { revision: 0, sections: {} };
const palette = ["#4fc3f7", "#ffb74d", "#aed581", "#f06292", "#ba68c8", "#4db6ac", "#fff176", "#90a4ae"];
const colour = (i) => palette[i % palette.length];

// Without tiles: ENU metres on Leaflet's flat CRS, [north, east]. Over tiles (the host file names a
// folder or an MBTiles file: GET /api/tiles): Web Mercator, ENU metres placed about the mission's origin
// (a tangent plane: centimetres off over the kilometres of a shoot).
let map = null, layers = null, tiles = null, origin = null;
const kEarth = 6378137.0, kDeg = Math.PI / 180;
function at(p) {
  if (!origin) return [p[1], p[0]];
  return [origin.lat + p[1] / kEarth / kDeg, origin.lon + p[0] / (kEarth * Math.cos(origin.lat * kDeg)) / kDeg];
}
function fromLatLng(ll) {
  if (!origin) return [ll.lng, ll.lat];
  return [(ll.lng - origin.lon) * kDeg * kEarth * Math.cos(origin.lat * kDeg), (ll.lat - origin.lat) * kDeg * kEarth];
}
function createMap() {
  map = tiles
    ? L.map("map", { minZoom: tiles.min_zoom, maxZoom: tiles.max_zoom + 2, zoomSnap: 0.25, attributionControl: !!tiles.attribution })
    : L.map("map", { crs: L.CRS.Simple, minZoom: -4, maxZoom: 5, zoomSnap: 0.25, attributionControl: false });
  if (tiles) {
    L.tileLayer(tiles.url, { minZoom: tiles.min_zoom, maxNativeZoom: tiles.max_zoom, maxZoom: tiles.max_zoom + 2,
                             attribution: tiles.attribution }).addTo(map);
  }
  layers = {
    static: L.layerGroup().addTo(map), plans: L.layerGroup().addTo(map), trails: L.layerGroup().addTo(map),
    targets: L.layerGroup().addTo(map), conflicts: L.layerGroup().addTo(map), drones: L.layerGroup().addTo(map),
    edit: L.layerGroup().addTo(map),  // a designed mission's rail points, to drag
  };
}
const droneIndex = {};
let fitted = false;
// "live" (the fleet, pushed), "replay" (a recording or a preview, played) or "design" (a mission opened
// here); studio.js sets the other two.
let mode = "live";

function drawMap(m) {
  origin = tiles ? m.origin : null;
  layers.static.clearLayers();
  const bounds = [];
  if (m.geofence.length > 0) {
    L.polygon(m.geofence.map(at), { color: "#888", weight: 1, dashArray: "6 4", fill: false }).addTo(layers.static);
    m.geofence.forEach((p) => bounds.push(at(p)));
  }
  for (const z of m.no_fly_zones) {
    const heights = z.ceiling < 1e8 ? ` ${z.floor}–${z.ceiling} m` : z.floor > 0 ? ` above ${z.floor} m` : "";
    L.polygon(z.polygon.map(at), { color: "#e53935", weight: 1, fillOpacity: 0.2 })
      .bindTooltip(`no-fly ${z.id}${heights}`).addTo(layers.static);
    z.polygon.forEach((p) => bounds.push(at(p)));
  }
  for (const s of m.landing_sites) {
    L.circleMarker(at(s.position), { radius: 6, color: "#66bb6a" }).bindTooltip(`landing ${s.id}`).addTo(layers.static);
  }
  m.drones.forEach((d, i) => {
    droneIndex[d.id] = i;
    L.circleMarker(at(d.home), { radius: 3, color: colour(i) }).bindTooltip(`${d.id} home`).addTo(layers.static);
    bounds.push(at(d.home));
  });
  for (const t of m.targets) {
    if (t.route.length > 1) L.polyline(t.route.map(at), { color: "#ff7043", weight: 1, opacity: 0.5 }).addTo(layers.static);
    t.route.forEach((p) => bounds.push(at(p)));
  }
  for (const s of m.shots) {
    if (s.rt_path.length > 1) {
      L.polyline(s.rt_path.map(at), { color: "#fdd835", weight: 2, opacity: 0.6 }).bindTooltip(`rail of ${s.id}`)
        .addTo(layers.static);
    }
  }
  document.getElementById("mission-name").textContent = m.id;
  if (!fitted && bounds.length > 0) {
    map.fitBounds(L.latLngBounds(bounds).pad(0.15));
    fitted = true;
  }
}

// The flown paths come whole once; then each drone's position extends its own (a point a metre).
function extendTrails(drones) {
  const trails = (state.sections.trails = state.sections.trails || {});
  for (const [id, d] of Object.entries(drones)) {
    const t = (trails[id] = trails[id] || []);
    const last = t[t.length - 1];
    if (!last || Math.hypot(d.position[0] - last[0], d.position[1] - last[1], d.position[2] - last[2]) >= 1) {
      t.push(d.position);
    }
  }
}

function drawDrones(drones) {
  layers.drones.clearLayers();
  const tbody = document.querySelector("#drones tbody");
  tbody.innerHTML = "";
  for (const [id, d] of Object.entries(drones)) {
    const c = colour(droneIndex[id] ?? 0);
    const head = [d.position[0] + 6 * Math.cos(d.yaw), d.position[1] + 6 * Math.sin(d.yaw)];
    L.polyline([at(d.position), at(head)], { color: c, weight: 3 }).addTo(layers.drones);
    const action = d.action ? `${d.action.id} (${d.action.state})` : "";
    L.circleMarker(at(d.position), { radius: 7, color: c, fillOpacity: 0.9 })
      .bindTooltip(`<span class="drone-label">${id}</span> ${d.flight_state}, ${Math.round(100 * d.battery)} %, ` +
                   `z ${d.position[2].toFixed(1)} m<br>${action}`, { permanent: false })
      .addTo(layers.drones);
    const row = document.createElement("tr");
    row.id = `drone-${id}`;
    row.dataset.x = d.position[0];
    row.dataset.y = d.position[1];
    row.dataset.stamp = d.stamp;
    if (state.sections.hands && state.sections.hands[id]) row.classList.add("by-hand");
    row.innerHTML = `<td style="color:${c}">${id}</td><td>${d.flight_state}</td>` +
      `<td>${Math.round(100 * d.battery)} %</td><td>${action}</td><td></td>`;
    const alarm = document.createElement("button");
    alarm.className = "danger live-only";
    alarm.textContent = "alarm";
    alarm.id = `alarm-${id}`;
    alarm.onclick = () => command("/api/alarm", { drone: id }, `Land ${id} now (alarm)?`);
    const cam = document.createElement("button");
    cam.textContent = "camera";
    cam.className = "live-only";
    cam.id = `camera-${id}`;
    cam.onclick = () => watchCamera(id);
    const out = document.createElement("button");
    out.textContent = "take out";
    out.className = "live-only";
    out.id = `take-out-${id}`;
    out.disabled = takenOut("drone", id);
    out.onclick = () => command("/api/take_out", { drone: id },
      `Take ${id} out? It flies the action it runs to its end, then home; its shots left are re-planned on the others.`);
    row.lastChild.appendChild(cam);
    row.lastChild.appendChild(out);
    row.lastChild.appendChild(alarm);
    tbody.appendChild(row);
  }
}

function drawTrails(trails) {
  layers.trails.clearLayers();
  for (const [id, pts] of Object.entries(trails)) {
    if (pts.length > 1) L.polyline(pts.map(at), { color: colour(droneIndex[id] ?? 0), weight: 1.5 }).addTo(layers.trails);
  }
}

const takenOut = (kind, id) => (state.sections.taken_out || []).some((t) => t.kind === kind && t.id === id);

// Each shot of the mission: who flies it (the latest plans), how far it got, and a button to take it out
// of what is left (not once it runs: its drone flies it to its end).
function drawShots() {
  const m = state.sections.map;
  if (!m) return;
  const plans = state.sections.plans || {}, actions = state.sections.actions || {};
  const tbody = document.querySelector("#shots tbody");
  tbody.innerHTML = "";
  for (const shot of m.shots) {
    let drone = "", st = "not planned";
    for (const [id, p] of Object.entries(plans)) if (p.actions.some((a) => a.id === shot.id)) { drone = id; st = "planned"; }
    for (const [id, list] of Object.entries(actions)) {
      for (const a of list) if (a.id === shot.id && a.state !== "pending") { drone = id; st = a.state; }
    }
    if (takenOut("shot", shot.id)) st = "taken out";
    const row = document.createElement("tr");
    row.id = `shot-${shot.id}`;
    row.innerHTML = `<td>${shot.id}</td><td style="color:${drone ? colour(droneIndex[drone] ?? 0) : "#888"}">${drone}</td>` +
      `<td>${st}</td><td></td>`;
    const b = document.createElement("button");
    b.textContent = "take out";
    b.className = "live-only";
    b.id = `take-out-shot-${shot.id}`;
    b.disabled = !["planned", "not planned", "waiting-event"].includes(st) ||
      (state.sections.mission || {}).state !== "running";
    b.onclick = () => command("/api/take_out", { shot: shot.id }, `Take shot ${shot.id} out? What is left is re-planned.`);
    row.lastChild.appendChild(b);
    tbody.appendChild(row);
  }
}

function drawPlans(plans) {
  layers.plans.clearLayers();
  for (const [id, p] of Object.entries(plans)) {
    const pts = [];
    for (const a of p.actions) a.waypoints.forEach((w) => pts.push(at(w)));
    if (pts.length > 1) {
      L.polyline(pts, { color: colour(droneIndex[id] ?? 0), weight: 1, dashArray: "2 6", opacity: 0.8 })
        .bindTooltip(`${id}: planned (revision ${p.revision})`).addTo(layers.plans);
    }
  }
}

function drawTargets(targets) {
  layers.targets.clearLayers();
  for (const t of Object.values(targets)) {
    L.circle(at(t.position), { radius: Math.max(1, 2 * t.sigma), color: t.stale ? "#777" : "#ff7043", weight: 1 })
      .bindTooltip(`${t.target} (by ${t.estimator}'s tracker)`).addTo(layers.targets);
  }
}

function drawConflicts(conflicts) {
  layers.conflicts.clearLayers();
  const drones = state.sections.drones || {};
  for (const c of conflicts) {
    const [a, b] = c.drones.map((id) => drones[id]);
    if (c.active && a && b) {
      L.polyline([at(a.position), at(b.position)], { color: "#ff1744", weight: 2, dashArray: "4 4" })
        .bindTooltip(`conflict ${c.drones.join("–")}: ${c.distance.toFixed(1)} m`).addTo(layers.conflicts);
    }
  }
}

function drawEvents(events) {
  const box = document.getElementById("events");
  box.innerHTML = "";
  const m = state.sections.map;
  if (!m) return;
  for (const e of m.events) {
    const raised = events.raised.find((r) => r.id === e.id);
    const b = document.createElement("button");
    b.id = `event-${e.id}`;
    b.textContent = raised ? `${e.id} ✓ t=${raised.time.toFixed(1)} s` : e.id + (e.automatic ? " (auto)" : "");
    b.disabled = mode !== "live" || !events.raisable.includes(e.id);
    b.onclick = () => command("/api/event", { event: e.id }, `Raise ${e.id} now?`);
    box.appendChild(b);
  }
}

const kControllerRecords = new Set(["lost", "rejoined", "re-planned", "taken-out", "restarted", "ground-restarted",
                                    "link-down", "link-up"]);
// The drones' and the director's alarms, and the mission controller's own records (a drone lost or back,
// a re-plan, a take-out), newest first.
function drawAlarms(alarms) {
  const ul = document.getElementById("alarms");
  ul.innerHTML = "";
  const lines = alarms.map((a) => ({ t: a.stamp, cls: "alarm",
    text: `${a.source}${a.target_drone ? " → " + a.target_drone : ""}: ${a.kind}, ${a.message}` }));
  for (const c of state.sections.contingencies || []) {
    if (!kControllerRecords.has(c.kind)) continue;  // the alarms it logged are listed from the alarms
    lines.push({ t: c.time, cls: "record", text: `mission controller${c.drone ? " (" + c.drone + ")" : ""}: ${c.kind}, ${c.message}` });
  }
  lines.sort((a, b) => b.t - a.t);
  for (const l of lines) {
    const li = document.createElement("li");
    li.className = l.cls;
    li.textContent = `t=${l.t.toFixed(1)} ${l.text}`;
    ul.appendChild(li);
  }
}

function drawMission(m) {
  const s = document.getElementById("mission-state");
  s.textContent = m.state;
  s.className = `state ${m.state}`;
  document.getElementById("mission-time").textContent = `t=${m.stamp.toFixed(1)} s`;
  document.getElementById("mission-message").textContent = m.message;
}

// Per drone a lane: planned actions (outline), flown ones (filled, by state), events as lines, a now-line.
function drawTimeline() {
  const svg = document.getElementById("timeline");
  const plans = state.sections.plans || {}, actions = state.sections.actions || {};
  const events = (state.sections.events || { raised: [] }).raised;
  const now = state.now || 0;
  const ids = Object.keys(plans);
  let end = now + 10;
  for (const p of Object.values(plans)) for (const a of p.actions) end = Math.max(end, a.planned_end);
  const width = svg.clientWidth || 800, left = 70, lane = ids.length > 0 ? Math.min(24, 110 / ids.length) : 24;
  const x = (t) => left + (width - left - 10) * Math.max(0, t) / end;
  const fills = { done: "#2e7d32", running: "#1976d2", "waiting-event": "#f9a825", failed: "#c62828", cancelled: "#555" };
  let out = "";
  ids.forEach((id, i) => {
    const y = 4 + i * lane;
    out += `<text x="4" y="${y + lane * 0.7}" fill="${colour(droneIndex[id] ?? 0)}" font-size="11">${id}</text>`;
    for (const a of plans[id].actions) {
      out += `<rect x="${x(a.planned_start)}" y="${y}" width="${Math.max(1, x(a.planned_end) - x(a.planned_start))}" ` +
        `height="${lane - 4}" fill="none" stroke="#667"><title>${a.id} planned</title></rect>`;
    }
    for (const a of actions[id] || []) {
      if (a.start < 0) continue;
      const stop = a.end >= 0 ? a.end : now;
      out += `<rect x="${x(a.start)}" y="${y + 3}" width="${Math.max(1, x(stop) - x(a.start))}" height="${lane - 10}" ` +
        `fill="${fills[a.state] || "#888"}"><title>${a.id} ${a.state}</title></rect>`;
    }
  });
  for (const e of events) {
    out += `<line x1="${x(e.time)}" x2="${x(e.time)}" y1="0" y2="120" stroke="#fdd835" stroke-dasharray="3 3"/>` +
      `<text x="${x(e.time) + 3}" y="116" fill="#fdd835" font-size="10">${e.id}</text>`;
  }
  out += `<line id="now-line" x1="${x(now)}" x2="${x(now)}" y1="0" y2="120" stroke="#fff"/>`;
  svg.innerHTML = out;
}

// One drone's camera, twice a second, with the visual detector's blobs over it (the dashboard reads the
// camera only while a page asks: a simulator renders images only while they are read).
let watched = null;
function watchCamera(id) {
  watched = id;
  document.getElementById("camera-section").hidden = false;
  document.getElementById("camera-drone").textContent = id;
}
document.getElementById("camera-close").onclick = () => {
  watched = null;
  document.getElementById("camera-section").hidden = true;
};
async function refreshCamera() {
  if (!watched) return;
  const id = watched, img = document.getElementById("camera-img"), note = document.getElementById("camera-note");
  const res = await fetch(`/api/camera/${id}.jpg?t=${Date.now()}`);
  if (res.status === 204) {
    note.textContent = `waiting for ${id}'s first image`;
    return;
  }
  if (!res.ok) {
    note.textContent = (await res.json().catch(() => ({}))).error || `camera: ${res.status}`;
    return;
  }
  const stamp = res.headers.get("X-Stamp");
  const previous = img.src;
  img.src = URL.createObjectURL(await res.blob());
  await img.decode().catch(() => {});
  if (previous.startsWith("blob:")) URL.revokeObjectURL(previous);
  const about = await (await fetch(`/api/camera/${id}.json`)).json();
  const det = about.detections || {};
  showGimbal(id, about.gimbal || {});
  const canvas = document.getElementById("camera-boxes");
  canvas.width = img.naturalWidth;
  canvas.height = img.naturalHeight;
  const g = canvas.getContext("2d");
  g.clearRect(0, 0, canvas.width, canvas.height);
  g.strokeStyle = "#00e676";
  g.lineWidth = 2;
  for (const b of det.blobs || []) {
    const r = Math.max(4, Math.sqrt(b.area / Math.PI));
    g.strokeRect(b.u - r, b.v - r, 2 * r, 2 * r);
  }
  note.textContent = `image t=${(+stamp).toFixed(1)} s, ${(det.blobs || []).length} detection(s)`;
  img.dataset.stamp = stamp;
}
setInterval(refreshCamera, 500);

// The watched drone's gimbal and lens by hand: the stick (pad or arrow keys) gives pan and tilt rates,
// posted at 4 Hz while held (the dashboard hands back for a page that stops posting); Esc hands back.
const pageId = Math.random().toString(36).slice(2, 12);
const hand = { drone: null, pan: 0, tilt: 0, zoom: 1, autofocus: true, keys: new Set(), pad: [0, 0] };
const gimbalLog = [];  // {t, heading_deg, tilt_deg} of the watched drone, for tests
const kHandRate = 0.6;  // rad/s at full stick
function showGimbal(id, g) {
  const held = state.sections.hands && state.sections.hands[id];
  const line = document.getElementById("gimbal-state");
  if (g.stamp === undefined) {
    line.textContent = "";
  } else {
    gimbalLog.push({ t: g.stamp, drone: id, heading_deg: g.heading_deg, tilt_deg: g.tilt_deg });
    if (gimbalLog.length > 2000) gimbalLog.splice(0, 1000);
    line.textContent = `camera heading ${((g.heading_deg + 360) % 360).toFixed(0)}°, ` +
      `tilt ${g.tilt_deg.toFixed(0)}° down${g.at_limit ? " (at its stop)" : ""}` +
      (held ? ` · by hand: ${held.who}` : " · the shot points it");
  }
}
function stickRates() {
  const k = hand.keys;
  const pan = hand.pad[0] !== 0 || hand.pad[1] !== 0 ? -hand.pad[0] : (k.has("ArrowLeft") ? 1 : 0) - (k.has("ArrowRight") ? 1 : 0);
  const tilt = hand.pad[0] !== 0 || hand.pad[1] !== 0 ? hand.pad[1] : (k.has("ArrowDown") ? 1 : 0) - (k.has("ArrowUp") ? 1 : 0);
  return [pan * kHandRate, tilt * kHandRate];
}
async function postHand(taken) {
  if (!hand.drone) return null;
  const [pan, tilt] = taken ? stickRates() : [0, 0];
  const body = taken ? { drone: hand.drone, taken, pan, tilt, zoom: hand.zoom, autofocus: hand.autofocus }
                     : { drone: hand.drone, taken };
  const res = await post("/api/gimbal", body);
  if (!res.ok) {
    const reply = await res.json().catch(() => ({}));
    if (taken) releaseLocally();
    window.alert(`/api/gimbal: ${res.status} ${reply.error || ""}`);
  }
  return res;
}
function releaseLocally() {
  hand.drone = null;
  hand.keys.clear();
  hand.pad = [0, 0];
  document.getElementById("gimbal-held").hidden = true;
  document.getElementById("gimbal-take").hidden = false;
}
document.getElementById("gimbal-take").onclick = async () => {
  if (!watched) return;
  if (!window.confirm(`Take ${watched}'s gimbal and lens by hand? Its shot stops pointing the camera until you hand it back.`)) return;
  hand.drone = watched;
  hand.zoom = +document.getElementById("gimbal-zoom").value;
  hand.autofocus = document.getElementById("gimbal-autofocus").checked;
  sent.push({ path: "/api/gimbal", body: { drone: watched, taken: true }, confirmed_at: missionNow() });
  document.getElementById("gimbal-held").hidden = false;
  document.getElementById("gimbal-take").hidden = true;
  await postHand(true);
};
async function handBack() {
  if (!hand.drone) return;
  sent.push({ path: "/api/gimbal", body: { drone: hand.drone, taken: false }, confirmed_at: missionNow() });
  await postHand(false);
  releaseLocally();
}
document.getElementById("gimbal-release").onclick = handBack;
setInterval(() => { if (hand.drone) postHand(true); }, 250);
const zoomInput = document.getElementById("gimbal-zoom");
function setZoom(z) {
  hand.zoom = Math.min(8, Math.max(1, Math.round(z * 10) / 10));
  zoomInput.value = hand.zoom;
  document.getElementById("gimbal-zoom-value").textContent = `${hand.zoom.toFixed(1)}×`;
  postHand(true);
}
zoomInput.oninput = () => setZoom(+zoomInput.value);
document.getElementById("gimbal-autofocus").onchange = (e) => { hand.autofocus = e.target.checked; postHand(true); };
const arrows = new Set(["ArrowLeft", "ArrowRight", "ArrowUp", "ArrowDown"]);
document.addEventListener("keydown", (e) => {
  if (!hand.drone || e.target.tagName === "INPUT" && e.target.type !== "range" && e.target.type !== "checkbox") return;
  if (arrows.has(e.key)) {
    e.preventDefault();
    if (!hand.keys.has(e.key)) { hand.keys.add(e.key); postHand(true); }
  } else if (e.key === "+" || e.key === "=") {
    setZoom(hand.zoom + 0.5);
  } else if (e.key === "-") {
    setZoom(hand.zoom - 0.5);
  } else if (e.key === "f" || e.key === "F") {
    const box = document.getElementById("gimbal-autofocus");
    box.checked = !box.checked;
    box.onchange({ target: box });
  } else if (e.key === "Escape") {
    handBack();
  }
});
document.addEventListener("keyup", (e) => {
  if (hand.drone && hand.keys.delete(e.key)) postHand(true);
});
const pad = document.getElementById("gimbal-pad"), knob = document.getElementById("gimbal-knob");
function padAt(e) {
  const r = pad.getBoundingClientRect();
  let x = (e.clientX - r.left) / (r.width / 2) - 1, y = (e.clientY - r.top) / (r.height / 2) - 1;
  const n = Math.hypot(x, y);
  if (n > 1) { x /= n; y /= n; }
  hand.pad = [x, y];
  knob.style.left = `${42 + x * 42}px`;
  knob.style.top = `${42 + y * 42}px`;
}
pad.onpointerdown = (e) => { pad.setPointerCapture(e.pointerId); padAt(e); postHand(true); };
pad.onpointermove = (e) => { if (pad.hasPointerCapture(e.pointerId)) padAt(e); };
pad.onpointerup = () => { hand.pad = [0, 0]; knob.style.left = knob.style.top = "42px"; postHand(true); };

const drawers = {
  map: drawMap, drones: drawDrones, trails: drawTrails, plans: drawPlans, targets: drawTargets,
  conflicts: drawConflicts, events: drawEvents, alarms: drawAlarms, mission: drawMission,
  hands: () => drawDrones(state.sections.drones || {}),
  taken_out: () => drawDrones(state.sections.drones || {}),
  contingencies: () => drawAlarms(state.sections.alarms || []),
};

// How old each drone's new state is when the page has it (ms, from its stamp on the mission clock): the
// last 5000, for the load bench; shown in the header as the worst of the last second.
const latencies = [];
const lastStamp = {};
function noteLatencies(drones) {
  const now = Date.now();
  for (const [id, d] of Object.entries(drones)) {
    if (lastStamp[id] === d.stamp) continue;
    lastStamp[id] = d.stamp;
    latencies.push(now - (state.epochMs + (d.stamp * 1000) / state.rate));
  }
  if (latencies.length > 5000) latencies.splice(0, latencies.length - 5000);
}

// Everything drawn again from `sections` (a replay's moment, a designed mission) at mission time `now`.
function show(sections, now) {
  state.sections = sections;
  state.now = now;
  state.rate = 0;
  state.receivedAt = performance.now();
  if (sections.map) drawMap(sections.map);
  for (const [name, draw] of Object.entries(drawers)) {
    if (name === "map" || name === "hands" || name === "taken_out" || name === "contingencies") continue;
    const none = { alarms: [], conflicts: [], events: { raised: [], raisable: [] },
                   mission: { state: mode, message: "", stamp: now } }[name] || {};
    draw(sections[name] || none);
  }
  drawEvents(sections.events || { raised: [], raisable: [] });
  drawShots();
  drawTimeline();
}

function apply(update) {
  if (mode !== "live") return;
  state.revision = update.revision;
  state.now = update.now;
  state.rate = update.rate;
  state.receivedAt = performance.now();
  state.epochMs = update.epoch_ms;
  if (update.sections.drones) noteLatencies(update.sections.drones);
  const names = Object.keys(update.sections);
  for (const name of names) state.sections[name] = update.sections[name];
  // The map first: the drones' colours and the events' buttons come from it.
  for (const name of ["map", ...names.filter((n) => n !== "map")]) {
    if (name in update.sections && drawers[name]) drawers[name](state.sections[name]);
  }
  if (names.includes("events") || names.includes("map")) drawEvents(state.sections.events || { raised: [], raisable: [] });
  if (names.includes("drones") && !names.includes("trails")) {
    extendTrails(state.sections.drones);
    drawTrails(state.sections.trails);
  }
  if (names.includes("drones")) drawConflicts(state.sections.conflicts || []);
  if (["map", "plans", "actions", "taken_out", "mission"].some((n) => names.includes(n))) drawShots();
  drawTimeline();
}

// The director's commands of this page, with the mission time each was confirmed at and its answer.
const sent = [];

function post(path, body) {
  return fetch(path, { method: "POST", body: JSON.stringify(body),
                       headers: { "Content-Type": "application/json", "X-Cinefleet-Page": pageId } });
}

async function command(path, body, question) {
  if (!window.confirm(question)) return;
  const entry = { path, body, confirmed_at: missionNow(), status: null };
  sent.push(entry);
  const res = await post(path, body);
  const reply = await res.json().catch(() => ({}));
  entry.status = res.status;
  if (!res.ok) window.alert(`${path}: ${res.status} ${reply.error || ""}`);
}

document.getElementById("alarm-all").onclick = () => command("/api/alarm", { drone: null }, "Land EVERY drone now (alarm)?");

let stream = null;
function connect() {
  if (stream) stream.close();
  state.revision = 0;
  state.sections = {};
  stream = new EventSource("/api/stream");
  const link = document.getElementById("link");
  stream.onmessage = (m) => {
    if (mode !== "live") return;
    link.textContent = "live";
    link.className = "link";
    apply(JSON.parse(m.data));
  };
  stream.onerror = () => {
    link.textContent = "reconnecting…";
    link.className = "link lost";
  };
}

// Mission time now, as the last push gave it and the clock's rate since (for tests and the now-line).
const missionNow = () => state.now + ((performance.now() - state.receivedAt) / 1000) * state.rate;
window.cinefleet = { state, missionNow, sent, latencies, gimbalLog, hand, tiles: () => tiles };
fetch("/api/tiles")
  .then((r) => (r.ok ? r.json() : null))
  .catch(() => null)
  .then((t) => {
    tiles = t;
    createMap();
    if (mode === "live") connect();
    window.cinefleet.ready = true;
  });
