// csbp viewer page: decodes the binary frames of src/viewer/encoding.rs, draws the field,
// sends operator commands (src/viewer/command.rs) as JSON text. No build step, no libraries.
"use strict";

const viewer = {
  hello: null,
  names: new Map(),
  frame: null,
  framesReceived: 0,
  bytesReceived: 0,
  packets: [],      // {team, from, to, until}
  alarms: [],       // {team, robot, text, time_ms}
  errors: [],
  socket: null,
  draggingTimeline: false,
  drag: null,       // a push being aimed: {team, id, x, y} (field metres of the pointer)
  pushesSent: 0,
  selected: null,   // the robot whose camera is shown: {team, id}
  camera: null,     // the latest answer of /api/camera for it
};
window.csbpViewer = viewer;

const PHASES = ["INITIAL", "READY", "SET", "PLAYING", "FINISHED"];
const CERTAINTIES = ["localised", "uncertain", "ambiguous", "lost"];
const CERTAINTY_COLOURS = { localised: "#76ff03", uncertain: "#ffd740", ambiguous: "#ff9100", lost: "#ff1744" };
const PACKET_LINE_MS = 350;

// ---- decoding ------------------------------------------------------------------------------
function Reader(buffer) {
  this.view = new DataView(buffer);
  this.at = 0;
}
Reader.prototype.u8 = function () { const v = this.view.getUint8(this.at); this.at += 1; return v; };
Reader.prototype.u16 = function () { const v = this.view.getUint16(this.at, true); this.at += 2; return v; };
Reader.prototype.i16 = function () { const v = this.view.getInt16(this.at, true); this.at += 2; return v; };
Reader.prototype.u32 = function () { const v = this.view.getUint32(this.at, true); this.at += 4; return v; };
Reader.prototype.text = function (n) {
  const bytes = new Uint8Array(this.view.buffer, this.at, n);
  this.at += n;
  return new TextDecoder().decode(bytes);
};

function readName(r) {
  const index = r.u16();
  const len = r.u8();
  viewer.names.set(index, r.text(len));
}
function name(r) {
  const i = r.u16();
  return i === 0 ? null : (viewer.names.get(i) || "?" + i);
}

function decode(buffer) {
  const r = new Reader(buffer);
  const kind = r.u8();
  if (kind === 2) {
    const count = r.u16();
    for (let i = 0; i < count; i++) readName(r);
    return null;
  }
  if (kind !== 1) throw new Error("unknown message kind " + kind);
  const version = r.u8();
  if (version !== 3) throw new Error("frame version " + version);
  const f = { time_ms: r.u32(), phase: PHASES[r.u8()] || "?" };
  const flags = r.u8();
  f.first_half = (flags & 1) !== 0;
  const speedKind = r.u8(), factor = r.u16();
  f.speed = speedKind === 0 ? "paused" : speedKind === 1 ? "real time" : "×" + factor;
  f.seconds_remaining = r.i16();
  const bx = r.i16() / 1000, by = r.i16() / 1000;
  f.ball = (flags & 2) ? { x: bx, y: by } : null;
  f.view = (flags & 4) ? { team: r.u8(), robot: r.u8() } : null;
  const fresh = r.u8();
  for (let i = 0; i < fresh; i++) readName(r);
  f.teams = [];
  for (let n = r.u8(), i = 0; i < n; i++) {
    const t = { team: r.u8(), attacks: r.u8() === 0 ? "yellow" : "blue", score: r.u8(), strategy: name(r) };
    const captain = r.u8(), term = r.u16();
    t.captain = captain ? { robot: captain, term: term } : null;
    f.teams.push(t);
  }
  f.robots = [];
  for (let n = r.u8(), i = 0; i < n; i++) {
    const o = { team: r.u8(), id: r.u8(), x: r.i16() / 1000, y: r.i16() / 1000, heading: r.i16() / 1e4 };
    const s = r.u8(), more = r.u8();
    o.fallen = !!(s & 1); o.benched = !!(s & 2); o.penalised = !!(s & 4); o.stopped = !!(s & 8); o.dead = !!(s & 16);
    o.lost = !!(s & 64); o.sensor_fault = !!(s & 128);
    o.role = name(r); o.behavior = name(r); o.motion = name(r); o.strategy = name(r);
    o.pan = r.i16() / 1e4; o.fov = r.u8() * Math.PI / 180; o.range = r.u8() / 10;
    o.belief = (s & 32) ? { x: r.i16() / 1000, y: r.i16() / 1000 } : null;
    o.pose_belief = (more & 1) ? {
      x: r.i16() / 1000, y: r.i16() / 1000, heading: r.i16() / 1e4,
      major: r.u16() / 1000, minor: r.u16() / 1000, axis: r.i16() / 1e4, heading_sigma: r.u16() / 1e4,
      certainty: CERTAINTIES[r.u8()] || "?",
    } : null;
    f.robots.push(o);
  }
  f.packets = [];
  for (let n = r.u8(), i = 0; i < n; i++) {
    const p = { team: r.u8(), from: r.u8(), receivers: r.u16() };
    f.packets.push(p);
  }
  f.alarms = [];
  for (let n = r.u8(), i = 0; i < n; i++) {
    f.alarms.push({ team: r.u8(), robot: r.u8(), text: name(r) || "" });
  }
  if (r.at !== buffer.byteLength) throw new Error((buffer.byteLength - r.at) + " bytes left over");
  return f;
}

// ---- connection ----------------------------------------------------------------------------
function send(command) {
  if (viewer.socket && viewer.socket.readyState === WebSocket.OPEN) {
    viewer.socket.send(JSON.stringify(command));
  }
}

function connect() {
  const socket = new WebSocket((location.protocol === "https:" ? "wss://" : "ws://") + location.host + "/ws");
  socket.binaryType = "arraybuffer";
  viewer.socket = socket;
  socket.onopen = () => setConnection(viewer.hello && viewer.hello.mode === "replay" ? "replay" : "connected", true);
  socket.onclose = () => { setConnection("disconnected — retrying", false); setTimeout(connect, 1000); };
  socket.onmessage = (event) => {
    if (typeof event.data === "string") return onText(event.data);
    try {
      const f = decode(event.data);
      if (f) onFrame(f, event.data.byteLength);
    } catch (e) {
      viewer.errors.push(String(e));
      status("bad frame: " + e);
    }
  };
}

function setConnection(text, good) {
  const el = document.getElementById("connection");
  el.textContent = text;
  el.className = good ? "good" : "bad";
}

function status(text) {
  document.getElementById("status").textContent = text;
}

function onText(text) {
  let message;
  try { message = JSON.parse(text); } catch (e) { return status("bad message: " + text); }
  if (message.type === "hello") {
    viewer.hello = message;
    setConnection(message.mode === "replay" ? "replay" : "live", true);
    buildTeams();
    buildTimeline();
    applyControls();
  } else if (message.type === "error") {
    viewer.errors.push(message.message);
    status("server: " + message.message);
  }
}

// Once the match is over the server offers its report at /report: show the link then.
function offerReport() {
  const link = document.getElementById("report-link");
  if (!link || !link.hidden || !viewer.hello || viewer.hello.mode !== "live") return;
  fetch("/report").then((r) => { if (r.ok) link.hidden = false; }).catch(() => {});
}
setInterval(offerReport, 2000);

function onFrame(f, size) {
  viewer.framesReceived += 1;
  viewer.bytesReceived += size;
  if (viewer.frame && f.time_ms < viewer.frame.time_ms) {
    // A jump back (replay seek): forget what belonged to the later time.
    viewer.packets = [];
    viewer.alarms = viewer.alarms.filter((a) => a.time_ms <= f.time_ms);
  }
  viewer.frame = f;
  for (const p of f.packets) {
    viewer.packets.push({ team: p.team, from: p.from, receivers: p.receivers, until: f.time_ms + PACKET_LINE_MS });
  }
  viewer.packets = viewer.packets.filter((p) => p.until >= f.time_ms && p.until - PACKET_LINE_MS <= f.time_ms);
  for (const a of f.alarms) viewer.alarms.push({ team: a.team, robot: a.robot, text: a.text, time_ms: f.time_ms });
  if (viewer.alarms.length > 20) viewer.alarms.splice(0, viewer.alarms.length - 20);
  updatePanels(f);
}

// ---- panels --------------------------------------------------------------------------------
function teamInfo(team) {
  const list = (viewer.hello && viewer.hello.teams) || [];
  return list.find((t) => t.team === team) || { team: team, name: "team " + team, colour: "#9e9e9e" };
}

function buildTeams() {
  const box = document.getElementById("teams");
  box.innerHTML = "";
  for (const t of viewer.hello.teams) {
    const div = document.createElement("div");
    div.className = "team";
    div.id = "team-" + t.team;
    div.style.borderColor = t.colour;
    const options = viewer.hello.strategies
      .map((s, i) => `<option value="${i}">${s.label}</option>`).join("");
    div.innerHTML =
      `<h2 style="color:${t.colour}">${t.name} <span class="strategy" id="strategy-${t.team}"></span>` +
      ` <span class="captain" id="captain-${t.team}"></span></h2>` +
      `<div class="controls" ${controls().strategy ? "" : "hidden"}>` +
      `<select id="strategy-select-${t.team}">${options}</select> ` +
      `<button id="switch-${t.team}">switch strategy</button></div>` +
      `<table id="robots-${t.team}"></table>`;
    box.appendChild(div);
    document.getElementById("switch-" + t.team).onclick = () => {
      const select = document.getElementById("strategy-select-" + t.team);
      const choice = viewer.hello.strategies[Number(select.value)];
      if (choice) send({ SwitchStrategy: { team: t.team, strategy: choice.value } });
    };
  }
  for (const button of document.querySelectorAll("#speedbar button[data-speed]")) {
    button.onclick = () => send({ SetSpeed: JSON.parse(button.dataset.speed) });
  }
  document.getElementById("speed-step").onclick = () => send("Step");
}

function robotButtons(r) {
  const c = controls();
  const b = (label, command) =>
    `<button data-command='${JSON.stringify(command)}' id="${label}-${r.team}-${r.id}">${label}</button>`;
  const who = { team: r.team, robot: r.id };
  // In a robot's own view it only controls itself.
  const own = !viewer.frame || !viewer.frame.view ||
    (viewer.frame.view.team === r.team && viewer.frame.view.robot === r.id);
  let html = "";
  if (c.start_stop && own) html += r.stopped ? b("start", { StartRobot: who }) : b("stop", { StopRobot: who });
  // R-EXT-2: the operator brings a benched robot back into play.
  if (c.start_stop && own && r.benched && !r.dead) html += b("reinstate", { BringBack: who });
  if (c.kill_revive) html += r.dead ? b("revive", { ReviveRobot: who }) : b("kill", { KillRobot: who });
  // The button pushes from behind (along the heading); drag on the field for any direction.
  if (c.push) html += b("push", pushCommand(r.team, r.id, r.heading, PUSH_SPEED));
  return html;
}

const PUSH_SPEED = 1.2;
const MAX_PUSH_SPEED = 3.0;
function pushCommand(team, robot, direction, speed) {
  return { PushRobot: { team: team, robot: robot, direction: direction, speed: speed } };
}

function updatePanels(f) {
  const [a, b] = f.teams;
  document.getElementById("score").textContent =
    a && b ? `${teamInfo(a.team).name} ${a.score} : ${b.score} ${teamInfo(b.team).name}` : "–";
  const s = Math.max(0, f.seconds_remaining);
  document.getElementById("clock").textContent =
    `${f.first_half ? "1st" : "2nd"} half ${Math.floor(s / 60)}:${String(s % 60).padStart(2, "0")}` +
    ` · t=${(f.time_ms / 1000).toFixed(1)} s`;
  document.getElementById("phase").textContent = f.phase;
  document.getElementById("speed").textContent = f.speed;
  document.getElementById("framecount").textContent = `${viewer.framesReceived} frames`;
  document.getElementById("viewof").textContent = f.view ?
    `beliefs of ${teamInfo(f.view.team).name} robot ${f.view.robot}` : "";
  for (const t of f.teams) {
    const strategy = document.getElementById("strategy-" + t.team);
    if (!strategy) continue;
    strategy.textContent = "· " + (t.strategy || "no strategy");
    // The menu shows what the team plays, unless the operator is choosing in it right now.
    const select = document.getElementById("strategy-select-" + t.team);
    const playing = viewer.hello.strategies.findIndex((s) => s.label === t.strategy);
    if (select && playing >= 0 && document.activeElement !== select && select.value !== String(playing)) {
      select.value = String(playing);
    }
    document.getElementById("captain-" + t.team).textContent =
      t.captain ? `· captain ${t.captain.robot} (term ${t.captain.term})` : "";
    const rows = f.robots.filter((r) => r.team === t.team).map((r) => {
      const state = [r.dead ? "DEAD" : "", r.benched ? "BENCHED" : "", r.fallen ? "fallen" : "",
        r.penalised ? "penalised" : "", r.stopped ? "stopped" : "", r.lost ? "LOST" : "",
        r.sensor_fault ? "SENSOR FAULT" : ""]
        .filter((x) => x).join(" ") || "ok";
      const cls = (r.benched ? "robot-benched " : "") + (r.fallen ? "robot-fallen " : "") + (r.lost ? "robot-lost" : "");
      return `<tr class="${cls}" id="robot-${r.team}-${r.id}"><td>#${r.id}</td>` +
        `<td class="ids">${r.role || "–"} / ${r.behavior || "–"} / ${r.motion || "–"}</td>` +
        `<td class="state">${state}</td><td>${robotButtons(r)}</td></tr>`;
    });
    const table = document.getElementById("robots-" + t.team);
    const html = rows.join("");
    if (table.dataset.html !== html) {
      table.innerHTML = html;
      table.dataset.html = html;
      for (const button of table.querySelectorAll("button[data-command]")) {
        button.onclick = () => send(JSON.parse(button.dataset.command));
      }
    }
  }
  updateAlarms(f);
  if (viewer.hello && viewer.hello.mode === "replay" && !viewer.draggingTimeline) {
    document.getElementById("timeline").value = f.time_ms;
    document.getElementById("timelabel").textContent = (f.time_ms / 1000).toFixed(1) + " s";
  }
}

function updateAlarms(f) {
  const lines = [];
  for (const r of f.robots) {
    if (r.benched) lines.push(`BENCHED: ${teamInfo(r.team).name} robot ${r.id}`);
  }
  for (const a of viewer.alarms.slice(-5)) {
    lines.push(`ALARM ${(a.time_ms / 1000).toFixed(1)} s — ${teamInfo(a.team).name} robot ${a.robot}: ${a.text}`);
  }
  const box = document.getElementById("alarms");
  const html = lines.map((l) => `<div>${l.replace(/</g, "&lt;")}</div>`).join("");
  if (box.dataset.html !== html) {
    box.innerHTML = html;
    box.dataset.html = html;
  }
  box.hidden = lines.length === 0;
}

// The controls the source obeys (hello.controls); the others are hidden.
function controls() {
  return (viewer.hello && viewer.hello.controls) ||
    { speed: false, strategy: false, start_stop: false, kill_revive: false, push: false };
}

function applyControls() {
  const c = controls();
  for (const button of document.querySelectorAll("#speedbar button")) button.hidden = !c.speed;
  const mode = document.getElementById("mode");
  const notes = { live: "simulation", replay: "replay", world: "world (real time, ground truth)",
    robot: "robot's own view (beliefs)" };
  mode.textContent = notes[viewer.hello.mode] || viewer.hello.mode;
  document.getElementById("pushhint").hidden = !c.push;
}

function buildTimeline() {
  const t = viewer.hello.timeline;
  const box = document.getElementById("timelinebox");
  box.hidden = !t;
  if (!t) return;
  const input = document.getElementById("timeline");
  input.min = t.start_ms;
  input.max = t.end_ms;
  input.oninput = () => { viewer.draggingTimeline = true; send({ Seek: { time_ms: Number(input.value) } }); };
  input.onchange = () => { viewer.draggingTimeline = false; send({ Seek: { time_ms: Number(input.value) } }); };
  const marks = document.getElementById("marks");
  marks.innerHTML = "";
  const span = Math.max(1, t.end_ms - t.start_ms);
  for (const m of t.marks) {
    const tick = document.createElement("span");
    tick.style.left = (100 * (m.time_ms - t.start_ms) / span) + "%";
    tick.title = `${(m.time_ms / 1000).toFixed(1)} s ${m.label}`;
    if (m.label.startsWith("goal")) tick.className = "goal";
    tick.onclick = () => send({ Seek: { time_ms: m.time_ms } });
    marks.appendChild(tick);
  }
}

// ---- drawing -------------------------------------------------------------------------------
function draw() {
  requestAnimationFrame(draw);
  const canvas = document.getElementById("field");
  const g = canvas.getContext("2d");
  const hello = viewer.hello;
  if (!hello) return;
  const fd = hello.field;
  const scale = fieldScale(canvas, fd);
  const X = (x) => canvas.width / 2 + x * scale;
  const Y = (y) => canvas.height / 2 - y * scale;
  g.fillStyle = "#2e7d32";
  g.fillRect(0, 0, canvas.width, canvas.height);
  drawField(g, fd, X, Y, scale);
  const f = viewer.frame;
  if (!f) return;
  const byKey = new Map(f.robots.map((r) => [r.team + "/" + r.id, r]));
  // Team packets: short-lived lines from sender to receiver(s).
  g.lineWidth = 1.5;
  for (const p of viewer.packets) {
    const from = byKey.get(p.team + "/" + p.from);
    if (!from) continue;
    const targets = p.receivers
      ? f.robots.filter((r) => r.team === p.team && (p.receivers & (1 << (r.id - 1))) !== 0)
      : f.robots.filter((r) => r.team === p.team && r.id !== p.from);
    g.strokeStyle = teamInfo(p.team).colour + "99";
    for (const to of targets) {
      if (!to) continue;
      g.beginPath(); g.moveTo(X(from.x), Y(from.y)); g.lineTo(X(to.x), Y(to.y)); g.stroke();
    }
  }
  const showFov = document.getElementById("show-fov").checked;
  const showBeliefs = document.getElementById("show-beliefs").checked;
  const showLocalisation = document.getElementById("show-localisation").checked;
  if (showLocalisation) for (const r of f.robots) if (r.pose_belief) drawPoseBelief(g, X, Y, scale, fd, r);
  for (const r of f.robots) {
    const colour = teamInfo(r.team).colour;
    if (showFov && !r.dead && r.fov > 0) {
      const dir = r.heading + r.pan;
      g.fillStyle = "rgba(255,255,255,0.06)";
      g.beginPath();
      g.moveTo(X(r.x), Y(r.y));
      g.arc(X(r.x), Y(r.y), r.range * scale, -(dir + r.fov / 2), -(dir - r.fov / 2));
      g.closePath();
      g.fill();
    }
    if (showBeliefs && r.belief) {
      g.strokeStyle = colour; g.lineWidth = 1; g.setLineDash([3, 3]);
      g.beginPath(); g.moveTo(X(r.x), Y(r.y)); g.lineTo(X(r.belief.x), Y(r.belief.y)); g.stroke();
      g.setLineDash([]);
      g.beginPath(); g.arc(X(r.belief.x), Y(r.belief.y), fd.ball_radius * scale, 0, 2 * Math.PI); g.stroke();
    }
    const radius = fd.robot_radius * scale;
    g.globalAlpha = r.lost ? 0.35 : 1;
    g.fillStyle = r.dead ? "#212121" : r.fallen ? "#757575" : colour;
    g.beginPath(); g.arc(X(r.x), Y(r.y), radius, 0, 2 * Math.PI); g.fill();
    g.lineWidth = 2; g.strokeStyle = r.benched ? "#ff1744" : "#000";
    if (r.benched) g.setLineDash([4, 3]);
    g.stroke(); g.setLineDash([]);
    if (viewer.selected && viewer.selected.team === r.team && viewer.selected.id === r.id) {
      g.strokeStyle = "#ffeb3b"; g.lineWidth = 2;
      g.beginPath(); g.arc(X(r.x), Y(r.y), radius + 4, 0, 2 * Math.PI); g.stroke();
    }
    g.strokeStyle = "#fff"; g.lineWidth = 2;
    g.beginPath(); g.moveTo(X(r.x), Y(r.y));
    g.lineTo(X(r.x + Math.cos(r.heading) * fd.robot_radius * 1.6), Y(r.y + Math.sin(r.heading) * fd.robot_radius * 1.6));
    g.stroke();
    if (r.fallen) {
      g.strokeStyle = "#ffb74d"; g.lineWidth = 3;
      g.beginPath();
      g.moveTo(X(r.x) - radius, Y(r.y) - radius); g.lineTo(X(r.x) + radius, Y(r.y) + radius);
      g.moveTo(X(r.x) + radius, Y(r.y) - radius); g.lineTo(X(r.x) - radius, Y(r.y) + radius);
      g.stroke();
    }
    const team = f.teams.find((t) => t.team === r.team);
    const captain = team && team.captain && team.captain.robot === r.id;
    g.fillStyle = "#fff"; g.font = "bold 12px sans-serif"; g.textAlign = "center";
    g.fillText((captain ? "C" : "") + r.id, X(r.x), Y(r.y) + 4);
    g.font = "10px sans-serif";
    g.fillText(r.role || "", X(r.x), Y(r.y) + radius + 11);
    g.fillStyle = "#e0e0e0";
    g.fillText((r.behavior || "") + " · " + (r.motion || ""), X(r.x), Y(r.y) + radius + 22);
    g.globalAlpha = 1;
  }
  if (viewer.drag) {
    const from = byKey.get(viewer.drag.team + "/" + viewer.drag.id);
    if (from) {
      g.strokeStyle = "#ffeb3b"; g.lineWidth = 3;
      g.beginPath(); g.moveTo(X(from.x), Y(from.y)); g.lineTo(X(viewer.drag.x), Y(viewer.drag.y)); g.stroke();
    }
  }
  if (f.ball) {
    // In a robot's view this is its own belief of the ball, drawn the same way.
    g.fillStyle = "#ff9800"; g.strokeStyle = "#000"; g.lineWidth = 1;
    g.beginPath(); g.arc(X(f.ball.x), Y(f.ball.y), Math.max(3, fd.ball_radius * scale), 0, 2 * Math.PI);
    g.fill(); g.stroke();
  }
}

// A robot's localisation belief against its true pose: the two-sigma ellipse of the position,
// the believed heading, a line from the truth to the belief, coloured by the filter's certainty.
function drawPoseBelief(g, X, Y, scale, fd, r) {
  const b = r.pose_belief;
  const colour = CERTAINTY_COLOURS[b.certainty] || "#fff";
  g.strokeStyle = colour; g.lineWidth = 1.5;
  g.setLineDash([2, 3]);
  g.beginPath(); g.moveTo(X(r.x), Y(r.y)); g.lineTo(X(b.x), Y(b.y)); g.stroke();
  g.setLineDash([]);
  g.beginPath();
  g.ellipse(X(b.x), Y(b.y), Math.max(2, 2 * b.major * scale), Math.max(2, 2 * b.minor * scale), -b.axis, 0, 2 * Math.PI);
  g.stroke();
  const length = fd.robot_radius * 2;
  g.beginPath(); g.moveTo(X(b.x), Y(b.y));
  g.lineTo(X(b.x + Math.cos(b.heading) * length), Y(b.y + Math.sin(b.heading) * length)); g.stroke();
  for (const side of [-1, 1]) {
    const h = b.heading + side * 2 * b.heading_sigma;
    g.globalAlpha = 0.5;
    g.beginPath(); g.moveTo(X(b.x), Y(b.y));
    g.lineTo(X(b.x + Math.cos(h) * length * 0.8), Y(b.y + Math.sin(h) * length * 0.8)); g.stroke();
    g.globalAlpha = 1;
  }
  g.fillStyle = colour; g.font = "9px sans-serif"; g.textAlign = "center";
  g.fillText(b.certainty, X(b.x), Y(b.y) - 2 * b.major * scale - 4);
}

// ---- the selected robot's camera: its own frame and what its vision found there -------------
function selectRobot(team, id) {
  viewer.selected = { team: team, id: id };
  viewer.camera = null;
  document.getElementById("camerabox").hidden = false;
  document.getElementById("camera-title").textContent = `${teamInfo(team).name} robot ${id}: camera`;
  pollCamera();
}

function pollCamera() {
  const s = viewer.selected;
  if (!s) return;
  fetch(`/api/camera/${s.team}/${s.id}`).then((r) => r.json()).then((answer) => {
    if (!viewer.selected || viewer.selected.team !== s.team || viewer.selected.id !== s.id) return;
    const note = document.getElementById("camera-note");
    if (!answer.available) {
      viewer.camera = answer;
      note.textContent = answer.reason || answer.error || "no image";
      return;
    }
    if (viewer.camera && viewer.camera.available && viewer.camera.time_ms === answer.time_ms) return;
    const image = new Image();
    image.onload = () => {
      viewer.camera = answer;
      drawCamera(image, answer);
      note.textContent = `t = ${(answer.time_ms / 1000).toFixed(2)} s (${answer.source}), ${answer.width}×${answer.height}: ` +
        describeDetections(answer.detections);
    };
    image.src = answer.image + "?t=" + answer.time_ms;
  }).catch((e) => { document.getElementById("camera-note").textContent = "camera: " + e; });
}
setInterval(pollCamera, 300);

function describeDetections(d) {
  const parts = [];
  if (d.ball) parts.push("ball");
  if (d.goals.length) parts.push(d.goals.length + " goal(s)");
  if (d.posts.length) parts.push(d.posts.length + " post(s)");
  if (d.poles.length) parts.push(d.poles.length + " pole(s)");
  if (d.robots.length) parts.push(d.robots.length + " robot(s)");
  parts.push(d.line_points.length + " line points", d.field_border.length + " border points");
  const crossings = d.crossings || [];
  if (crossings.length) parts.push(crossings.map((c) => ({ Corner: "L", Junction: "T", Cross: "X" })[c.kind]).join(" ") + " crossing(s)");
  return parts.join(", ");
}

// The frame at the camera's resolution (a logged frame may be smaller: it is scaled up), then
// the detections in the frame's pixels.
function drawCamera(image, answer) {
  const canvas = document.getElementById("camera");
  canvas.width = answer.width; canvas.height = answer.height;
  const g = canvas.getContext("2d");
  g.imageSmoothingEnabled = false;
  g.drawImage(image, 0, 0, answer.width, answer.height);
  const d = answer.detections;
  const mark = (colour) => { g.strokeStyle = colour; g.fillStyle = colour; g.lineWidth = 2; };
  mark("#00e5ff");
  g.beginPath();
  for (const [i, p] of d.field_border.entries()) i ? g.lineTo(p.image.x, p.image.y) : g.moveTo(p.image.x, p.image.y);
  g.stroke();
  mark("#ff4081");
  for (const p of d.line_points) g.fillRect(p.image.x - 1.5, p.image.y - 1.5, 3, 3);
  // Line crossings (L, T, X) at the line point nearest each.
  mark("#ffffff");
  g.font = "bold 14px sans-serif";
  for (const c of d.crossings || []) {
    g.strokeRect(c.image.x - 6, c.image.y - 6, 12, 12);
    g.fillText(({ Corner: "L", Junction: "T", Cross: "X" })[c.kind] || "?", c.image.x + 8, c.image.y - 8);
  }
  for (const goal of d.goals) {
    mark(goal.colour === "Yellow" || goal.colour === "yellow" ? "#ffff00" : "#2979ff");
    g.strokeRect(goal.image.x - goal.width_px / 2, goal.image.y - 4, goal.width_px, 8);
  }
  for (const post of d.posts) {
    mark(post.colour === "Yellow" || post.colour === "yellow" ? "#ffff00" : "#2979ff");
    g.beginPath(); g.moveTo(post.foot.x, post.foot.y); g.lineTo(post.foot.x, post.foot.y - post.height_px); g.stroke();
    g.strokeRect(post.foot.x - 4, post.foot.y - 4, 8, 8);
  }
  for (const pole of d.poles) {
    mark("#e040fb");
    g.strokeRect(pole.foot.x - 5, pole.foot.y - pole.height_px, 10, pole.height_px);
  }
  for (const robot of d.robots) {
    mark(robot.marker === "cyan" ? "#18ffff" : robot.marker === "magenta" ? "#ff00ff" : "#b0bec5");
    g.strokeRect(robot.foot.x - robot.width_px / 2, robot.foot.y - robot.height_px, robot.width_px, robot.height_px);
  }
  if (d.ball) {
    mark("#ff6d00");
    g.beginPath(); g.arc(d.ball.centre.x, d.ball.centre.y, Math.max(2, d.ball.radius_px), 0, 2 * Math.PI); g.stroke();
    g.beginPath(); g.moveTo(d.ball.centre.x - 6, d.ball.centre.y); g.lineTo(d.ball.centre.x + 6, d.ball.centre.y);
    g.moveTo(d.ball.centre.x, d.ball.centre.y - 6); g.lineTo(d.ball.centre.x, d.ball.centre.y + 6); g.stroke();
  }
}

function drawField(g, fd, X, Y, scale) {
  const hl = fd.length / 2, hw = fd.width / 2;
  g.strokeStyle = "#fff"; g.lineWidth = 2;
  g.strokeRect(X(-hl), Y(hw), fd.length * scale, fd.width * scale);
  g.beginPath(); g.moveTo(X(0), Y(hw)); g.lineTo(X(0), Y(-hw)); g.stroke();
  g.beginPath(); g.arc(X(0), Y(0), fd.centre_circle_diameter / 2 * scale, 0, 2 * Math.PI); g.stroke();
  for (const sign of [1, -1]) {
    const inner = sign * (hl - fd.penalty_area_depth), w = fd.penalty_area_width / 2;
    g.beginPath();
    g.moveTo(X(sign * hl), Y(w)); g.lineTo(X(inner), Y(w)); g.lineTo(X(inner), Y(-w)); g.lineTo(X(sign * hl), Y(-w));
    g.stroke();
    const mark = sign * (hl - fd.penalty_mark_distance);
    g.fillStyle = "#fff"; g.fillRect(X(mark) - 2, Y(0) - 2, 4, 4);
    g.fillStyle = sign > 0 ? "#fdd835" : "#1e88e5";
    const gx = sign > 0 ? X(hl) : X(-hl - fd.goal_depth);
    g.fillRect(gx, Y(fd.goal_width / 2), fd.goal_depth * scale, fd.goal_width * scale);
  }
}

// ---- pushing by drag: press on a robot, release where it should be pushed to ---------------
// Pixels per metre of the drawing, as draw() computes it.
function fieldScale(canvas, fd) {
  const margin = fd.border + fd.goal_depth * 0.5;
  return Math.min(canvas.width / (fd.length + 2 * margin), canvas.height / (fd.width + 2 * margin));
}

// The field point (metres) under a mouse event.
function fieldPoint(event) {
  const canvas = document.getElementById("field");
  const fd = viewer.hello && viewer.hello.field;
  if (!fd) return null;
  const rect = canvas.getBoundingClientRect();
  const px = (event.clientX - rect.left) * canvas.width / rect.width;
  const py = (event.clientY - rect.top) * canvas.height / rect.height;
  const scale = fieldScale(canvas, fd);
  return { x: (px - canvas.width / 2) / scale, y: (canvas.height / 2 - py) / scale };
}

// Where a field point (metres) is in the window (for tests that drag on the field).
viewer.clientOf = function (x, y) {
  const canvas = document.getElementById("field");
  const rect = canvas.getBoundingClientRect();
  const scale = fieldScale(canvas, viewer.hello.field);
  return {
    x: rect.left + (canvas.width / 2 + x * scale) * rect.width / canvas.width,
    y: rect.top + (canvas.height / 2 - y * scale) * rect.height / canvas.height,
  };
};

function setUpPushDrag() {
  const canvas = document.getElementById("field");
  canvas.addEventListener("mousedown", (event) => {
    const p = fieldPoint(event);
    if (!p || !controls().push || !viewer.frame) return;
    const reach = viewer.hello.field.robot_radius * 1.5;
    const hit = viewer.frame.robots.find((r) => Math.hypot(r.x - p.x, r.y - p.y) <= reach);
    if (hit) viewer.drag = { team: hit.team, id: hit.id, x: p.x, y: p.y };
  });
  canvas.addEventListener("mousemove", (event) => {
    const p = viewer.drag && fieldPoint(event);
    if (p) { viewer.drag.x = p.x; viewer.drag.y = p.y; }
  });
  window.addEventListener("mouseup", (event) => {
    const drag = viewer.drag;
    viewer.drag = null;
    const p = drag && fieldPoint(event);
    const robot = drag && viewer.frame && viewer.frame.robots.find((r) => r.team === drag.team && r.id === drag.id);
    if (!p || !robot) return;
    const dx = p.x - robot.x, dy = p.y - robot.y;
    const length = Math.hypot(dx, dy);
    if (length < 0.05) return;
    // One metre of drag is a 2 m/s push.
    const speed = Math.min(MAX_PUSH_SPEED, Math.max(0.3, 2 * length));
    send(pushCommand(robot.team, robot.id, Math.atan2(dy, dx), Math.round(speed * 100) / 100));
    viewer.pushesSent += 1;
    status(`push ${teamInfo(robot.team).name} robot ${robot.id} towards ` +
      `${Math.round(Math.atan2(dy, dx) * 180 / Math.PI)}° at ${speed.toFixed(2)} m/s`);
  });
}

// A click on a robot shows its camera (a drag from it still pushes it).
function setUpSelection() {
  const canvas = document.getElementById("field");
  canvas.addEventListener("click", (event) => {
    const p = fieldPoint(event);
    if (!p || !viewer.frame) return;
    const reach = viewer.hello.field.robot_radius * 1.5;
    const hit = viewer.frame.robots.find((r) => Math.hypot(r.x - p.x, r.y - p.y) <= reach);
    if (hit) selectRobot(hit.team, hit.id);
  });
  document.getElementById("camera-close").onclick = () => {
    viewer.selected = null;
    document.getElementById("camerabox").hidden = true;
  };
}
viewer.selectRobot = selectRobot;

setUpPushDrag();
setUpSelection();
connect();
requestAnimationFrame(draw);
