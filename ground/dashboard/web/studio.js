// The page's other two modes, over app.js's drawing: Replay (a recording of a run, or a designed
// mission's preview, played with a scrubber on the same map and timeline) and Design (a mission file
// opened here: the validator's errors with their lines, the plan the mission controller would send, its
// shots' timing and rails edited, saved as YAML, and previewed in simulation before any drone flies).
"use strict";

const player = { doc: null, t: 0, playing: false, lastTick: 0, title: "" };
const design = { name: "", text: "", check: null, edits: [], previewTimer: null };

function setMode(m) {
  mode = m;
  document.body.className = m;
  for (const b of document.querySelectorAll("button.mode")) b.classList.toggle("on", b.id === `mode-${m}`);
  player.playing = false;
  fitted = false;
  if (layers && m !== "design") layers.edit.clearLayers();  // the rail points to drag are the design's
  if (m === "live" && map) connect();
  else if (stream) stream.close();
  const link = document.getElementById("link");
  link.textContent = m === "live" ? "connecting…" : m;
  link.className = "link";
}

document.getElementById("mode-live").onclick = () => setMode("live");
document.getElementById("mode-replay").onclick = async () => {
  setMode("replay");
  await listRecordings();
};
document.getElementById("mode-design").onclick = () => {
  setMode("design");
  if (design.check) showDesign();
};

// ---- Replay ----

// The view at mission time t: the last keyframe before it, then the deltas after it up to t (the flown
// paths extended from the drones' positions, as the live page does).
function sectionsAt(doc, t) {
  let k = 0;
  while (k + 1 < doc.keyframes.length && doc.keyframes[k + 1].t <= t) k++;
  const key = doc.keyframes[k];
  const s = structuredClone(key.sections);
  s.map = doc.map;
  const trails = s.trails || {};
  for (const d of doc.deltas) {
    if (d.t <= key.t) continue;
    if (d.t > t) break;
    Object.assign(s, d.sections);
    for (const [id, drone] of Object.entries(d.sections.drones || {})) {
      const trail = (trails[id] = trails[id] || []);
      const last = trail[trail.length - 1];
      const p = drone.position;
      if (!last || Math.hypot(p[0] - last[0], p[1] - last[1], p[2] - last[2]) >= 1) trail.push(p);
    }
  }
  s.trails = trails;
  return s;
}

function seek(t) {
  const doc = player.doc;
  if (!doc) return;
  player.t = Math.min(Math.max(t, doc.start), doc.end);
  show(sectionsAt(doc, player.t), player.t);
  document.getElementById("player-scrub").value = player.t;
  document.getElementById("player-time").textContent = `t=${player.t.toFixed(1)} / ${doc.end.toFixed(1)} s`;
  document.getElementById("player-play").textContent = player.playing ? "❚❚" : "▶";
}

function play(doc, title) {
  setMode("replay");
  player.doc = doc;
  player.title = title;
  const scrub = document.getElementById("player-scrub");
  scrub.min = doc.start;
  scrub.max = doc.end;
  document.getElementById("player-title").textContent = title;
  player.playing = true;
  player.lastTick = performance.now();
  seek(doc.start);
}

function tick() {
  const now = performance.now();
  if (player.playing && player.doc && mode === "replay") {
    const speed = +document.getElementById("player-speed").value;
    const t = player.t + ((now - player.lastTick) / 1000) * speed;
    if (t >= player.doc.end) player.playing = false;
    seek(t);
  }
  player.lastTick = now;
}
setInterval(tick, 100);

document.getElementById("player-play").onclick = () => {
  if (!player.doc) return;
  if (!player.playing && player.t >= player.doc.end) player.t = player.doc.start;
  player.playing = !player.playing;
  player.lastTick = performance.now();
  seek(player.t);
};
document.getElementById("player-scrub").oninput = (e) => seek(+e.target.value);

async function listRecordings() {
  const ul = document.getElementById("replay-list");
  const res = await fetch("/api/replays");
  const body = await res.json();
  ul.innerHTML = "";
  if (design.previewDoc) addReplayItem(ul, `preview of ${design.name}`, async () => play(design.previewDoc, `preview of ${design.name}`));
  for (const r of body.recordings || []) {
    addReplayItem(ul, `${r.file} (${(r.bytes / 1e6).toFixed(1)} MB)`, () => openRecording(r.file));
  }
  if (ul.children.length === 0) ul.innerHTML = "<li class='hint'>no recording yet (dashboard.recordings_dir)</li>";
}
function addReplayItem(ul, text, onclick) {
  const li = document.createElement("li");
  li.textContent = text;
  li.onclick = onclick;
  ul.appendChild(li);
}
async function openRecording(file) {
  const res = await fetch(`/api/replay?file=${encodeURIComponent(file)}`);
  const body = await res.json();
  if (!res.ok) return window.alert(`${file}: ${body.error}`);
  play(body, file);
}

// ---- Design ----

async function designPost(path, body) {
  const res = await post(path, body);
  return { status: res.status, body: await res.json().catch(() => ({})) };
}

async function openDesign(name, text) {
  design.name = name;
  design.text = text;
  design.edits = [];
  design.previewDoc = null;
  const r = await designPost("/api/design/check", { name, text });
  design.check = r.body;
  setMode("design");
  showDesign();
  return r.body;
}

document.getElementById("design-file").onchange = async (e) => {
  const f = e.target.files[0];
  if (f) await openDesign(f.name, await f.text());
};

function showDesign() {
  const c = design.check;
  document.getElementById("design-name").textContent = `${design.name}: ${c.ok ? "valid" : "not valid"}`;
  const errors = document.getElementById("design-errors");
  errors.innerHTML = "";
  for (const e of c.errors || []) {
    const li = document.createElement("li");
    li.textContent = `line ${e.line}: ${e.path}: ${e.message}`;
    errors.appendChild(li);
  }
  if (c.plan_error) errors.innerHTML += `<li>the planner: ${c.plan_error}</li>`;
  const planBox = document.getElementById("design-plan");
  const tbody = document.querySelector("#design-shots tbody");
  tbody.innerHTML = "";
  layers.edit.clearLayers();
  document.getElementById("design-preview").disabled = !c.ok;
  document.getElementById("design-save").disabled = !c.ok;
  if (!c.map) {
    planBox.innerHTML = "";
    return;
  }
  const plan = c.plan || { plans: {}, shot_drone: {}, warnings: [], conflicts: [], uncovered: [] };
  const who = Object.entries(plan.shot_drone).map(([s, d]) => `${s} → ${d}`).join(", ");
  planBox.innerHTML = `<div>${who || "no shot planned"}; last landing at t≈${(plan.expected_end || 0).toFixed(0)} s</div>` +
    plan.warnings.map((w) => `<div class="warn">${w}</div>`).join("") +
    plan.uncovered.map((u) => `<div class="warn">not covered: ${u.shot}: ${u.reason}</div>`).join("");
  show({ map: c.map, plans: plan.plans, mission: { state: "design", message: `${plan.conflicts.length} planned conflict(s)`, stamp: 0 } }, 0);
  for (const s of c.map.shots) {
    const row = document.createElement("tr");
    row.innerHTML = `<td>${s.id}</td><td>${plan.shot_drone[s.id] || ""}</td>` +
      `<td>${s.start_event ? `<input id="delay-${s.id}" type="number" step="0.5" min="0" value="${s.start_delay}">` : ""}</td>` +
      `<td><input id="duration-${s.id}" type="number" step="0.5" min="0.5" value="${s.duration}"></td>`;
    tbody.appendChild(row);
    if (!s.rt_path_given) continue;
    s.rt_path.forEach((p, j) => {
      const m = L.marker(at(p), { draggable: true, title: `${s.id} rail point ${j}` }).addTo(layers.edit);
      m.on("dragend", () => {
        const [x, y] = fromLatLng(m.getLatLng());
        design.edits.push({ shot: s.id, rail_point: j, x: Math.round(x * 10) / 10, y: Math.round(y * 10) / 10 });
        applyEdits();
      });
    });
  }
}

// The timing fields changed in the table, with the rails moved, into the file's text; checked again.
async function applyEdits() {
  for (const s of design.check.map.shots) {
    const duration = document.getElementById(`duration-${s.id}`);
    const delay = document.getElementById(`delay-${s.id}`);
    const e = { shot: s.id };
    if (duration && +duration.value !== s.duration) e.duration = +duration.value;
    if (delay && +delay.value !== s.start_delay) e.delay = +delay.value;
    if (e.duration !== undefined || e.delay !== undefined) design.edits.push(e);
  }
  if (design.edits.length === 0) return design.check;
  const r = await designPost("/api/design/edit", { name: design.name, text: design.text, edits: design.edits });
  design.edits = [];
  if (r.status !== 200) {
    window.alert(`edit refused: ${r.body.error}`);
    return null;
  }
  design.check = r.body;
  design.text = r.body.text;
  showDesign();
  return r.body;
}
document.getElementById("design-apply").onclick = applyEdits;

document.getElementById("design-save").onclick = () => {
  if (!design.check || !design.check.ok) return;
  const a = document.createElement("a");
  a.href = URL.createObjectURL(new Blob([design.text], { type: "application/yaml" }));
  a.download = design.name;
  a.click();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
};

// A preview: the mission flown in simulation at preview speed on a domain of its own, then played here.
async function startPreview() {
  const box = document.getElementById("design-preview-state");
  const r = await designPost("/api/design/preview", { name: design.name, text: design.text });
  if (r.status !== 200) {
    box.textContent = `preview refused: ${r.body.error || "the mission is not valid"}`;
    return;
  }
  box.textContent = `simulating at ${r.body.preview.speed}×…`;
  clearInterval(design.previewTimer);
  design.previewTimer = setInterval(async () => {
    const s = await (await fetch("/api/design/preview")).json();
    if (s.state === "running") {
      box.textContent = `simulating at ${s.speed}×: t≈${s.mission_time.toFixed(0)} s`;
      return;
    }
    clearInterval(design.previewTimer);
    box.textContent = `simulated: ${s.final_state || "exit " + s.exit_code}: ${s.message || ""}`;
    const res = await fetch("/api/design/preview?replay=1");
    const doc = await res.json();
    if (!res.ok) {
      box.textContent += ` (no replay: ${doc.error})`;
      return;
    }
    design.previewDoc = doc;
    play(doc, `preview of ${design.name}`);
  }, 1000);
}
document.getElementById("design-preview").onclick = startPreview;

window.cinefleet.studio = { player, design, openDesign, applyEdits, startPreview, openRecording, setMode, sectionsAt };
