// csbp colour calibration page: the camera image and the classified image of
// src/viewer/calibration_page.rs; click or drag on the camera image to give the pixels' YUV
// values a colour class; save writes the table file the calibration was started with.
"use strict";

const calibration = { state: null, drag: null, edits: 0, errors: [] };
window.csbpCalibration = calibration;

function status(text) { document.getElementById("status").textContent = text; }

async function post(path, body) {
  const response = await fetch(path, { method: "POST", headers: { "Content-Type": "application/json" }, body: JSON.stringify(body) });
  const answer = await response.json().catch(() => ({ error: "no JSON answer" }));
  if (!response.ok) {
    calibration.errors.push(answer.error || String(response.status));
    status("refused: " + (answer.error || response.status));
    return null;
  }
  return answer;
}

function loadImage(canvasId, url) {
  return new Promise((resolve) => {
    const image = new Image();
    image.onload = () => {
      const canvas = document.getElementById(canvasId);
      canvas.width = image.width; canvas.height = image.height;
      canvas.getContext("2d").drawImage(image, 0, 0);
      resolve(true);
    };
    image.onerror = () => resolve(false);
    image.src = url + "?frame=" + (calibration.state ? calibration.state.frame : 0) + "&edit=" + calibration.edits;
  });
}

async function refresh() {
  const response = await fetch("/api/calibration").catch(() => null);
  if (!response || !response.ok) {
    const answer = response ? await response.json().catch(() => ({})) : {};
    status(answer.error || "the calibration is not reachable");
    return;
  }
  const state = await response.json();
  const changed = !calibration.state || state.frame !== calibration.state.frame || state.edits !== calibration.edits;
  calibration.state = state;
  document.getElementById("source").textContent = state.source;
  if (state.source_error) status("camera: " + state.source_error + " (the image shown is the last one received)");
  document.getElementById("tablefile").textContent = state.table_file;
  document.getElementById("frameno").textContent = state.frame ? `frame ${state.frame} (${state.width}×${state.height})` : "no frame yet";
  document.getElementById("saved").textContent = state.saved ? "saved" : "not saved";
  document.getElementById("freeze").checked = state.frozen;
  const select = document.getElementById("class");
  if (select.options.length === 0) {
    for (const name of state.classes) select.add(new Option(name, name));
    select.value = "orange";
  }
  if (changed && state.frame) {
    calibration.edits = state.edits;
    await loadImage("camera", "/api/calibration/image.png");
    await loadImage("classified", "/api/calibration/classified.png");
    drawDrag();
  }
}

function imagePoint(event) {
  const canvas = document.getElementById("camera");
  const rect = canvas.getBoundingClientRect();
  const x = Math.floor((event.clientX - rect.left) * canvas.width / rect.width);
  const y = Math.floor((event.clientY - rect.top) * canvas.height / rect.height);
  return { x: Math.max(0, Math.min(canvas.width - 1, x)), y: Math.max(0, Math.min(canvas.height - 1, y)) };
}

function drawDrag() {
  if (!calibration.drag) return;
  const g = document.getElementById("camera").getContext("2d");
  const d = calibration.drag;
  g.strokeStyle = "#ff0"; g.lineWidth = 1;
  g.strokeRect(Math.min(d.x0, d.x1), Math.min(d.y0, d.y1), Math.abs(d.x1 - d.x0) + 1, Math.abs(d.y1 - d.y0) + 1);
}

// Assigns the rectangle of the frame the page shows (the server refuses it if the frame changed).
calibration.assign = async function (x0, y0, x1, y1, className) {
  if (!calibration.state) return null;
  const done = await post("/api/calibration/assign",
    { frame: calibration.state.frame, x0: x0, y0: y0, x1: x1, y1: y1, class: className });
  if (done) status(`${done.pixels} pixels → ${className}: ${done.cells_changed} table cells changed`);
  await refresh();
  return done;
};

function setUp() {
  const canvas = document.getElementById("camera");
  canvas.addEventListener("mousedown", (event) => {
    const p = imagePoint(event);
    calibration.drag = { x0: p.x, y0: p.y, x1: p.x, y1: p.y };
    // Editing needs the frame to stay: freeze it while the pointer is down.
    if (calibration.state && !calibration.state.frozen) post("/api/calibration/freeze", { frozen: true });
  });
  canvas.addEventListener("mousemove", (event) => {
    if (!calibration.drag) return;
    const p = imagePoint(event);
    calibration.drag.x1 = p.x; calibration.drag.y1 = p.y;
  });
  window.addEventListener("mouseup", () => {
    const d = calibration.drag;
    calibration.drag = null;
    if (d) calibration.assign(d.x0, d.y0, d.x1, d.y1, document.getElementById("class").value);
  });
  document.getElementById("freeze").onchange = (event) => post("/api/calibration/freeze", { frozen: event.target.checked }).then(refresh);
  document.getElementById("save").onclick = async () => {
    const done = await post("/api/calibration/save", {});
    if (done) status("saved " + done.saved);
    refresh();
  };
  setInterval(refresh, 300);
  refresh();
}

setUp();
