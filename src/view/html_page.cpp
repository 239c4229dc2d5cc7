// The page `extract --html` writes, everything inline (no network): a WebGL canvas (orbit: drag,
// pan: shift- or right-drag, zoom: wheel, reset), each TF drawn as one range of triangles in its
// palette colour with the PNG's Lambert shading, TEs as lines, TVs as points; check boxes per
// region, shell and surface tag and "interfaces only"; above 300k triangles (#decimate=N: above N)
// the TFs are drawn from a vertex clustering of about 250k (N) triangles, each TF's own, the TEs
// and TVs in full; a click picks the TF under the cursor by a ray cast on the CPU against the
// exact triangles of the shown TFs (the nearest hit not cut away: exact); the summary box
// and the per-shell table (paper §9 checks), the notes. window.meshbrep: ready, status, faceAt(x,
// y) (the TF at a canvas pixel, -1 for none), visibleFaces(), draw(), reset(). Errors go into
// body[data-status] and #errors, which is "ok" once the first picture is drawn; #selftest in the
// address runs the toggles once for the tests. The data blocks leave the DOM once decoded.
// With the meshbrep-report block (`remesh --report`): SVG histograms before and after, the region
// table, the checks, and the worst tets in red over the BRep (a toggle; #noworst starts with it
// off); window.meshbrep.report and .worstTets, and under #selftest both as JSON in
// #selftest-report. A cut: everything above a slider's plane normal to x, y or z is discarded in
// the fragment shader (the view and picking); setCut(axis, 0..1000), #cut=N in the address.
#include "view/html_page.hpp"

namespace meshbrep::view {

const std::string_view kViewerPage = R"MBPAGE(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<title>meshbrep BRep</title>
<style>
body{margin:0;font:13px system-ui,sans-serif;display:flex;height:100vh;overflow:hidden;color:#222}
#view{flex:1;position:relative;background:#fff}
#gl{width:100%;height:100%;display:block;cursor:grab}
#side{width:380px;overflow:auto;padding:8px 10px;border-left:1px solid #ccc;background:#f7f7f7}
h1{font-size:15px;margin:4px 0 8px}h2{font-size:13px;margin:12px 0 4px}
table{border-collapse:collapse;width:100%}td,th{border:1px solid #ccc;padding:1px 3px;text-align:right}
th{background:#e8e8e8}#pick{min-height:90px;background:#fff;border:1px solid #ccc;padding:4px}
label{display:inline-block;margin-right:8px}#errors{color:#b00;white-space:pre-wrap}
button{margin:4px 0}svg{background:#fff;border:1px solid #ccc}.bad{color:#b00}.swatch{display:inline-block;width:10px;height:10px;border:1px solid #444;margin-right:4px}
</style></head>
<body data-status="loading">
<div id="view"><canvas id="gl"></canvas></div>
<div id="side">
<h1 id="title">meshbrep</h1>
<button id="reset">reset view</button>
<h2>summary</h2><table id="summary"></table>
<h2>picked face</h2><div id="pick">click a face</div>
<h2>show</h2>
<div><label><input type="checkbox" id="interfaces"> interfaces only</label></div>
<div><label>cut away <select id="cutaxis"><option>x</option><option>y</option><option>z</option></select> above
<input type="range" id="cut" min="0" max="1000" value="1000"></label></div>
<div id="regions"></div><div id="shellboxes"></div><div id="tags"></div>
<h2>shells</h2><table id="shells"></table>
<h2>notes</h2><div id="notes"></div>
<div id="report"></div>
<div id="errors"></div>
</div>
<!--MESHBREP-DATA-->
<script>
"use strict";
(function () {
const api = window.meshbrep = {ready: false, status: "loading"};
function fail(msg) {
  api.status = "error";
  document.body.setAttribute("data-status", "error");
  document.getElementById("errors").textContent += msg + "\n";
}
window.addEventListener("error", e => fail(String(e.message)));
try {
const el = id => document.getElementById(id);
const D = JSON.parse(el("meshbrep-data").textContent);
// A base64 block's bytes; the block leaves the document (tens of MB of text in the DOM would slow
// down whatever reads it back, --dump-dom for one).
function bytes(id) {
  const e = el(id);
  if (!e) return new Uint8Array(0);
  const s = e.textContent.trim();
  e.remove();
  if (Uint8Array.fromBase64) return Uint8Array.fromBase64(s);
  const b = atob(s), a = new Uint8Array(b.length);
  for (let i = 0; i < b.length; ++i) a[i] = b.charCodeAt(i);
  return a;
}
const floats = id => new Float32Array(bytes(id).buffer), uints = id => new Uint32Array(bytes(id).buffer);
// The TFs' triangles: positions (3 floats an MV) and 3 indices a triangle, TF after TF.
const P = floats("meshbrep-positions"), I = uints("meshbrep-indices");
const seg = floats("meshbrep-segments"), tv = floats("meshbrep-vertices");
function text(tag, s) { const e = document.createElement(tag); e.textContent = s; return e; }
el("title").textContent = D.title;
const R = el("meshbrep-report") ? JSON.parse(el("meshbrep-report").textContent) : null;
const worst = R ? floats("meshbrep-worst") : new Float32Array(0);
let worstOn = worst.length > 0 && !location.hash.includes("noworst");
document.title = D.title + " (meshbrep)";

// Summary box and shell table.
const sum = el("summary"), hr = document.createElement("tr"), vr = document.createElement("tr");
for (const k of ["TV", "TE", "TL", "TF", "TS", "TR"]) { hr.appendChild(text("th", k)); vr.appendChild(text("td", D.summary[k])); }
sum.append(hr, vr);
const st = el("shells");
const sh = document.createElement("tr");
for (const k of ["TS", "region", "TFs", "closed", "orientable", "\u03c7", "b", "genus"]) sh.appendChild(text("th", k));
st.appendChild(sh);
for (const s of D.shells) {
  const r = document.createElement("tr");
  for (const v of [s.id, s.tag, s.faces, s.closed ? "yes" : "no", s.orientable ? "yes" : "no", s.euler, s.boundary,
                   s.genus === null ? "-" : s.genus]) r.appendChild(text("td", v));
  st.appendChild(r);
}
for (const n of D.notes) el("notes").appendChild(text("div", n));
if (!D.notes.length) el("notes").textContent = "none";

// Toggles: a TF is shown when one of its shells is shown (and that shell's region), its surface
// tag is shown, and, with "interfaces only", it has a region on both sides.
const regionOn = {}, shellOn = D.shells.map(() => true), tagOn = {};
function box(parent, label, on, change) {
  const l = document.createElement("label"), c = document.createElement("input");
  c.type = "checkbox"; c.checked = on; c.addEventListener("change", () => { change(c.checked); draw(); });
  l.append(c, " " + label); parent.appendChild(l); return c;
}
const regionKeys = D.shells.map(s => s.region === null ? "outside" : String(s.region));
el("regions").appendChild(text("div", "regions:"));
for (const r of D.regions) { regionOn[r.id] = true; box(el("regions"), "TR " + r.id + " (tag " + r.tag + ")", true, v => regionOn[r.id] = v); }
if (regionKeys.includes("outside")) { regionOn.outside = true; box(el("regions"), "outside", true, v => regionOn.outside = v); }
el("shellboxes").appendChild(text("div", "shells:"));
D.shells.forEach((s, i) => box(el("shellboxes"), "TS " + s.id, true, v => shellOn[i] = v));
const tags = [...new Set(D.faces.map(f => f.surface === null ? "none" : String(f.surface)))];
el("tags").appendChild(text("div", "surface tags:"));
for (const t of tags) { tagOn[t] = true; box(el("tags"), t, true, v => tagOn[t] = v); }
let interfacesOnly = false;
el("cut").addEventListener("input", e => { cut.at = +e.target.value; draw(); });
el("cutaxis").addEventListener("change", e => { cut.axis = e.target.selectedIndex; draw(); });
el("interfaces").addEventListener("change", e => { interfacesOnly = e.target.checked; draw(); });
function faceShown(f) {
  if (interfacesOnly && !f.interface) return false;
  if (!tagOn[f.surface === null ? "none" : String(f.surface)]) return false;
  if (!f.shells.length) return true;
  return f.shells.some(s => shellOn[s] && regionOn[regionKeys[s]]);
}
api.visibleFaces = () => D.faces.filter(faceShown).map(f => f.id);

// WebGL.
const canvas = el("gl");
const gl = canvas.getContext("webgl", {antialias: true, preserveDrawingBuffer: true});
if (!gl) throw new Error("no WebGL in this browser");
function shader(type, src) {
  const s = gl.createShader(type); gl.shaderSource(s, src); gl.compileShader(s);
  if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error(gl.getShaderInfoLog(s));
  return s;
}
function program(vs, fs) {
  const p = gl.createProgram();
  gl.attachShader(p, shader(gl.VERTEX_SHADER, vs)); gl.attachShader(p, shader(gl.FRAGMENT_SHADER, fs));
  gl.bindAttribLocation(p, 0, "p"); gl.bindAttribLocation(p, 1, "n"); gl.linkProgram(p);
  if (!gl.getProgramParameter(p, gl.LINK_STATUS)) throw new Error(gl.getProgramInfoLog(p));
  return p;
}
const shaded = program(
  "attribute vec3 p; attribute vec3 n; uniform mat4 m; uniform vec3 eye; uniform vec4 cut; varying float s; varying float w;" +
  "void main(){ gl_Position = m * vec4(p, 1.0); s = 0.35 + 0.65 * abs(dot(n, eye)); w = dot(cut.xyz, p) - cut.w;" +
  " gl_PointSize = 7.0; }",
  "precision mediump float; uniform vec3 c; uniform float lit; varying float s; varying float w;" +
  "void main(){ if (w > 0.0) discard; gl_FragColor = vec4(c * mix(1.0, s, lit), 1.0); }");
const U = {m: gl.getUniformLocation(shaded, "m"), eye: gl.getUniformLocation(shaded, "eye"),
           c: gl.getUniformLocation(shaded, "c"), lit: gl.getUniformLocation(shaded, "lit"),
           cut: gl.getUniformLocation(shaded, "cut")};
// Flat normals: each triangle's own.
function flatNormals(tri) {
  const nrm = new Float32Array(tri.length);
  for (let t = 0; t < tri.length; t += 9) {
    const ax = tri[t+3]-tri[t], ay = tri[t+4]-tri[t+1], az = tri[t+5]-tri[t+2];
    const bx = tri[t+6]-tri[t], by = tri[t+7]-tri[t+1], bz = tri[t+8]-tri[t+2];
    let x = ay*bz-az*by, y = az*bx-ax*bz, z = ax*by-ay*bx; const l = Math.hypot(x, y, z) || 1;
    for (let k = 0; k < 3; ++k) { nrm[t+3*k] = x/l; nrm[t+3*k+1] = y/l; nrm[t+3*k+2] = z/l; }
  }
  return nrm;
}
function buffer(a) { const b = gl.createBuffer(); gl.bindBuffer(gl.ARRAY_BUFFER, b); gl.bufferData(gl.ARRAY_BUFFER, a, gl.STATIC_DRAW); return b; }
// Camera: orthographic, fitted to the bounding box; orbit by yaw about z and pitch.
let lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
for (const a of [P, seg, tv]) for (let i = 0; i < a.length; i += 3) for (let k = 0; k < 3; ++k) { lo[k] = Math.min(lo[k], a[i+k]); hi[k] = Math.max(hi[k], a[i+k]); }
if (!isFinite(lo[0])) { lo = [0, 0, 0]; hi = [1, 1, 1]; }
// The display mesh, each TF's triangles as one range (shown[f.id]): all of them, or above
// kDecimateAbove triangles (#decimate=N: above N) a vertex clustering on a grid of cubes of edge
// sqrt(2 area / kDisplay), about kDisplay (N) triangles: each MV moves to the first MV of its cube,
// a triangle whose corners merge is dropped, the others stay in their TF.
const kDecimateAbove = 300000, kDisplay = 250000, decArg = /decimate=(\d+)/.exec(location.hash);
const target = decArg ? Math.max(1, +decArg[1]) : kDisplay;
const decimated = I.length / 3 > (decArg ? target : kDecimateAbove);
const shown = [];
let J = I;
if (decimated) {
  const h = Math.sqrt(2 * D.faces.reduce((a, f) => a + f.area, 0) / target) || 1;
  const nx = Math.floor((hi[0] - lo[0]) / h) + 1, ny = Math.floor((hi[1] - lo[1]) / h) + 1;
  const first = new Map(), to = new Uint32Array(P.length / 3);
  for (let v = 0; v < to.length; ++v) {
    const key = Math.floor((P[3*v] - lo[0]) / h) + nx * (Math.floor((P[3*v+1] - lo[1]) / h) + ny * Math.floor((P[3*v+2] - lo[2]) / h));
    const w = first.get(key);
    if (w === undefined) { first.set(key, v); to[v] = v; } else to[v] = w;
  }
  J = new Uint32Array(I.length);
  let m = 0;
  for (const f of D.faces) {
    const at = m / 3;
    for (let t = 3 * f.first, end = 3 * (f.first + f.count); t < end; t += 3) {
      const a = to[I[t]], b = to[I[t+1]], c = to[I[t+2]];
      if (a !== b && b !== c && a !== c) { J[m++] = a; J[m++] = b; J[m++] = c; }
    }
    shown.push({first: at, count: m / 3 - at});
  }
  J = J.subarray(0, m);
} else for (const f of D.faces) shown.push({first: f.first, count: f.count});
const tri = new Float32Array(3 * J.length);
for (let i = 0; i < J.length; ++i) { const v = 3 * J[i]; tri[3*i] = P[v]; tri[3*i+1] = P[v+1]; tri[3*i+2] = P[v+2]; }
const triBuf = buffer(tri), nrmBuf = buffer(flatNormals(tri)), segBuf = buffer(seg), tvBuf = buffer(tv);
const worstBuf = buffer(worst), worstNrmBuf = buffer(flatNormals(worst));
const zero = buffer(new Float32Array(Math.max(seg.length, tv.length, 3)));
const centre = [0, 1, 2].map(k => (lo[k] + hi[k]) / 2);
const radius = Math.max(Math.hypot(hi[0]-lo[0], hi[1]-lo[1], hi[2]-lo[2]) / 2, 1e-30);
// The cut: everything above a plane normal to an axis is cut away (in the view and for picking);
// the slider's 0..1000 span the box along it, 1% beyond each end (0: all cut, 1000: nothing).
const cut = {axis: 0, at: 1000};
function cutPlane() {
  const k = cut.axis, span = hi[k] - lo[k] || 1, v = lo[k] - 0.01 * span + 1.02 * span * cut.at / 1000;
  return [k === 0 ? 1 : 0, k === 1 ? 1 : 0, k === 2 ? 1 : 0, v];
}
const cam = {};
function reset() { cam.yaw = Math.PI / 4; cam.pitch = Math.asin(1 / Math.sqrt(3)); cam.zoom = 1; cam.pan = [0, 0]; }
reset();
function basis() {
  const cp = Math.cos(cam.pitch), eye = [cp * Math.cos(cam.yaw), cp * Math.sin(cam.yaw), Math.sin(cam.pitch)];
  let r = [-eye[1], eye[0], 0]; const l = Math.hypot(r[0], r[1]) || 1; r = r.map(v => v / l);  // (-eye) x z
  const u = [r[1]*(-eye[2]) - r[2]*(-eye[1]), r[2]*(-eye[0]) - r[0]*(-eye[2]), r[0]*(-eye[1]) - r[1]*(-eye[0])];
  return {eye, r, u};
}
// The basis and the scales from it to clip coordinates: x = sx r.(p - centre) + pan[0], ...
function view() {
  const {eye, r, u} = basis();
  const w = canvas.width, h = canvas.height, k = cam.zoom / radius / 1.1;
  return {eye, r, u, sx: k * Math.min(w, h) / w, sy: k * Math.min(w, h) / h, sz: -1 / (radius * 1.05)};
}
function matrix() {
  const {eye, r, u, sx, sy, sz} = view();
  const row = (a, s, t) => [a[0]*s, a[1]*s, a[2]*s, -(a[0]*centre[0] + a[1]*centre[1] + a[2]*centre[2]) * s + t];
  const X = row(r, sx, cam.pan[0]), Y = row(u, sy, cam.pan[1]), Z = row(eye, sz, 0);
  return {eye, m: new Float32Array([X[0], Y[0], Z[0], 0, X[1], Y[1], Z[1], 0, X[2], Y[2], Z[2], 0, X[3], Y[3], Z[3], 1])};
}
function attrib(b, loc) { gl.bindBuffer(gl.ARRAY_BUFFER, b); gl.vertexAttribPointer(loc, 3, gl.FLOAT, false, 0, 0); gl.enableVertexAttribArray(loc); }
function scene() {
  const {eye, m} = matrix();
  gl.viewport(0, 0, canvas.width, canvas.height);
  gl.clearColor(1, 1, 1, 1);
  gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
  gl.enable(gl.DEPTH_TEST); gl.depthFunc(gl.LEQUAL);
  gl.useProgram(shaded);
  gl.uniformMatrix4fv(U.m, false, m); gl.uniform3fv(U.eye, eye); gl.uniform1f(U.lit, 1);
  gl.uniform4fv(U.cut, cutPlane());
  attrib(triBuf, 0); attrib(nrmBuf, 1);
  gl.enable(gl.POLYGON_OFFSET_FILL); gl.polygonOffset(1, 1);
  for (const f of D.faces) {
    const g = shown[f.id];
    if (!g.count || !faceShown(f)) continue;
    gl.uniform3f(U.c, f.colour[0] / 255, f.colour[1] / 255, f.colour[2] / 255);
    gl.drawArrays(gl.TRIANGLES, g.first * 3, g.count * 3);
  }
  gl.disable(gl.POLYGON_OFFSET_FILL);
  attrib(zero, 1); gl.uniform1f(U.lit, 0); gl.uniform3f(U.c, 0.12, 0.12, 0.12);
  attrib(segBuf, 0);
  const shownFace = D.faces.map(faceShown);
  for (const e of D.edges) if (e.count && (!e.faces.length || e.faces.some(f => shownFace[f]))) gl.drawArrays(gl.LINES, e.first * 2, e.count * 2);
  if (tv.length) { attrib(tvBuf, 0); gl.uniform3f(U.c, 0, 0, 0); gl.drawArrays(gl.POINTS, 0, tv.length / 3); }
  // The worst tets in red over everything (they are mostly inside), shaded like the TFs.
  if (worstOn && worst.length) {
    gl.disable(gl.DEPTH_TEST);
    attrib(worstBuf, 0); attrib(worstNrmBuf, 1); gl.uniform1f(U.lit, 1); gl.uniform3f(U.c, 0.85, 0.05, 0.05);
    gl.drawArrays(gl.TRIANGLES, 0, worst.length / 3);
    gl.enable(gl.DEPTH_TEST);
  }
}
// The TF at canvas pixel (x, y) in CSS pixels from the top left, -1 for none: the ray through the
// pixel's centre along the view against the exact triangles of every shown TF (never the display
// mesh; Moller-Trumbore in doubles), the nearest hit inside the depth range drawn and not cut away.
// O(triangles shown), some 20 ms a million.
function faceAt(x, y) {
  fit();
  const q = window.devicePixelRatio || 1, w = canvas.width, h = canvas.height;
  const px = Math.floor(x * q), py = h - 1 - Math.floor(y * q);
  if (px < 0 || py < 0 || px >= w || py >= h) return -1;
  const {eye, r, u, sx, sy} = view();
  const a = ((px + 0.5) / w * 2 - 1 - cam.pan[0]) / sx, b = ((py + 0.5) / h * 2 - 1 - cam.pan[1]) / sy;
  const ox = centre[0] + a * r[0] + b * u[0], oy = centre[1] + a * r[1] + b * u[1], oz = centre[2] + a * r[2] + b * u[2];
  const [dx, dy, dz] = eye, [cx, cy, cz, cw] = cutPlane(), far = radius * 1.05;
  let best = -1, near = -Infinity;  // the hit's distance toward the eye from the plane through centre
  for (const f of D.faces) {
    if (!f.count || !faceShown(f)) continue;
    for (let t = 3 * f.first, end = 3 * (f.first + f.count); t < end; t += 3) {
      const i = 3 * I[t], j = 3 * I[t+1], k = 3 * I[t+2], ax = P[i], ay = P[i+1], az = P[i+2];
      const e1x = P[j] - ax, e1y = P[j+1] - ay, e1z = P[j+2] - az, e2x = P[k] - ax, e2y = P[k+1] - ay, e2z = P[k+2] - az;
      const qx = dy * e2z - dz * e2y, qy = dz * e2x - dx * e2z, qz = dx * e2y - dy * e2x;
      const det = e1x * qx + e1y * qy + e1z * qz;
      if (det === 0) continue;
      const sx_ = ox - ax, sy_ = oy - ay, sz_ = oz - az, uu = (sx_ * qx + sy_ * qy + sz_ * qz) / det;
      if (!(uu >= 0 && uu <= 1)) continue;
      const rx = sy_ * e1z - sz_ * e1y, ry = sz_ * e1x - sx_ * e1z, rz = sx_ * e1y - sy_ * e1x;
      const vv = (dx * rx + dy * ry + dz * rz) / det;
      if (!(vv >= 0 && uu + vv <= 1)) continue;
      const s = (e2x * rx + e2y * ry + e2z * rz) / det;
      if (!(s > near && s <= far && s >= -far)) continue;
      if (cx * (ox + s * dx) + cy * (oy + s * dy) + cz * (oz + s * dz) - cw > 0) continue;
      near = s; best = f.id;
    }
  }
  return best;
}
function fit() {
  const q = window.devicePixelRatio || 1;
  const w = Math.max(1, Math.round(canvas.clientWidth * q)), h = Math.max(1, Math.round(canvas.clientHeight * q));
  if (canvas.width !== w || canvas.height !== h) { canvas.width = w; canvas.height = h; }
}
function draw() { fit(); gl.bindFramebuffer(gl.FRAMEBUFFER, null); scene(false); }
function show(id) {
  const p = el("pick");
  if (id < 0) { p.textContent = "no face there"; return; }
  const f = D.faces[id];
  p.innerHTML = "";
  const sw = document.createElement("span"); sw.className = "swatch";
  sw.style.background = "rgb(" + f.colour.join(",") + ")";
  const head = document.createElement("div"); head.append(sw, "TF " + f.id); p.appendChild(head);
  for (const line of ["in front (normal side): " + f.front, "behind: " + f.back,
                      "surface tag: " + (f.surface === null ? "none" : f.surface),
                      "area: " + f.area.toPrecision(6), "loops: " + f.loops, "triangles: " + f.count,
                      "shells: " + (f.shells.length ? f.shells.join(", ") : "none")]) p.appendChild(text("div", line));
}
el("reset").addEventListener("click", () => { reset(); draw(); });
// The remesh report: histograms before (grey) and after (blue) as SVG, each bar's count in its
// data-count, the region table, the checks and problems, the worst tets' toggle and list.
// SVG markup parsed by the HTML parser (which puts <svg> in the SVG namespace): numbers and fixed
// words only.
function histogramSvg(name, h, digits) {
  const W = 360, H = 140, L = 36, B = 24, n = h.after.length, bw = (W - L - 4) / n;
  const top = Math.max(1, ...h.after, ...(h.before || []));
  let s = '<svg width="' + W + '" height="' + H + '" data-histogram="' + name + '">' +
          '<line x1="' + L + '" y1="' + (H - B) + '" x2="' + (W - 2) + '" y2="' + (H - B) + '" stroke="#444"></line>';
  const label = (x, y, t, anchor) => '<text x="' + x + '" y="' + y + '" font-size="9" text-anchor="' + anchor + '">' + t + '</text>';
  s += label(L - 3, 12, top, "end") + label(L - 3, H - B, 0, "end");
  for (const [which, counts, colour, dx] of [["before", h.before, "#999", 0], ["after", h.after, "#2a6fd6", 0.5]]) {
    if (!counts) continue;
    counts.forEach((c, i) => {
      const hgt = (H - B - 8) * c / top;
      s += '<rect x="' + (L + (i + dx) * bw) + '" y="' + (H - B - hgt) + '" width="' + bw / 2 + '" height="' + hgt +
           '" fill="' + colour + '" data-which="' + which + '" data-count="' + c + '"><title>' + which + ' [' + h.edges[i] +
           ', ' + (i === n - 1 ? '\u221e' : h.edges[i + 1]) + '): ' + c + '</title></rect>';
    });
  }
  for (let i = 0; i <= n; i += 2) s += label(L + i * bw, H - B + 11, h.edges[i].toFixed(digits), "middle");
  const d = document.createElement("div"); d.innerHTML = s + '</svg>';
  return d;
}
if (R) {
  const rp = el("report");
  rp.appendChild(text("h2", "remesh report"));
  rp.appendChild(text("div", "tets: " + (R.tets.before === null ? "-" : R.tets.before) + " before (grey), " + R.tets.after + " after (blue)"));
  rp.appendChild(text("div", "smallest dihedral angle per tet (degrees):"));
  rp.appendChild(histogramSvg("dihedral", R.histograms.dihedral, 0));
  rp.appendChild(text("div", "radius-edge ratio per tet (the last bin open):"));
  rp.appendChild(histogramSvg("radiusEdge", R.histograms.radiusEdge, 2));
  rp.appendChild(text("h2", "regions"));
  const rt = document.createElement("table"); rt.id = "regiontable";
  const rh = document.createElement("tr");
  for (const k of ["tag", "tets before", "volume before", "tets after", "volume after"]) rh.appendChild(text("th", k));
  rt.appendChild(rh);
  const num = v => v === null ? "-" : typeof v === "number" && !Number.isInteger(v) ? v.toPrecision(8) : String(v);
  for (const g of R.regions) {
    const tr = document.createElement("tr");
    for (const v of [g.tag, g.tetsBefore, g.volumeBefore, g.tetsAfter, g.volumeAfter]) tr.appendChild(text("td", num(v)));
    rt.appendChild(tr);
  }
  rp.appendChild(rt);
  rp.appendChild(text("h2", "checks"));
  for (const c of R.checks) rp.appendChild(text("div", "check: " + c + ": ok"));
  for (const p of R.problems) { const d = text("div", "problem: " + p); d.className = "bad"; rp.appendChild(d); }
  rp.appendChild(text("h2", "worst tets"));
  const wl = document.createElement("label"), wc = document.createElement("input");
  wc.type = "checkbox"; wc.id = "worst"; wc.checked = worstOn;
  wc.addEventListener("change", () => { worstOn = wc.checked; draw(); });
  wl.append(wc, " the " + R.worst.length + " tets with the smallest dihedral angle, in red"); rp.appendChild(wl);
  if (R.worst.length)
    rp.appendChild(text("div", "smallest dihedral " + R.worst[0].minDihedral.toFixed(2) + " to " +
                                R.worst[R.worst.length - 1].minDihedral.toFixed(2) + " deg"));
  api.report = {histograms: R.histograms, regions: R.regions, checks: R.checks, problems: R.problems, tets: R.tets};
  api.worstTets = R.worst;
  api.showWorst = on => { worstOn = on; wc.checked = on; draw(); };
}
let drag = null;
canvas.addEventListener("contextmenu", e => e.preventDefault());
canvas.addEventListener("mousedown", e => { drag = {x: e.clientX, y: e.clientY, x0: e.clientX, y0: e.clientY, pan: e.shiftKey || e.button === 2}; });
window.addEventListener("mouseup", e => {
  if (drag && Math.abs(e.clientX - drag.x0) + Math.abs(e.clientY - drag.y0) < 3) {
    const b = canvas.getBoundingClientRect();
    show(faceAt(e.clientX - b.left, e.clientY - b.top));
  }
  drag = null;
});
window.addEventListener("mousemove", e => {
  if (!drag) return;
  const dx = e.clientX - drag.x, dy = e.clientY - drag.y; drag.x = e.clientX; drag.y = e.clientY;
  if (drag.pan) {
    cam.pan[0] += 2 * dx / canvas.clientWidth; cam.pan[1] -= 2 * dy / canvas.clientHeight;
  } else {
    cam.yaw -= dx * 0.01; cam.pitch = Math.max(-1.55, Math.min(1.55, cam.pitch + dy * 0.01));
  }
  draw();
});
canvas.addEventListener("wheel", e => { e.preventDefault(); cam.zoom *= Math.exp(-e.deltaY * 0.001); draw(); }, {passive: false});
window.addEventListener("resize", draw);
fit();
api.faceAt = faceAt;
api.draw = draw;
api.reset = () => { reset(); draw(); };
// The cut from a script: axis 0..2, at 0..1000 (the slider's scale).
api.setCut = (axis, at) => { cut.axis = axis; cut.at = at; el("cutaxis").selectedIndex = axis; el("cut").value = at; draw(); };
const cutArg = /cut=(\d+)/.exec(location.hash);
if (cutArg) api.setCut(0, +cutArg[1]);
const b = canvas.getBoundingClientRect();
const cf = faceAt(b.width / 2, b.height / 2);
document.body.setAttribute("data-centre-face", String(cf));
document.body.setAttribute("data-canvas", b.width + "x" + b.height);
document.body.setAttribute("data-triangles", String(I.length / 3));
document.body.setAttribute("data-display-triangles", String(tri.length / 9));
// With #selftest in the address, the toggles are exercised once at load, the results left in the
// body's attributes for tests/cli/view_html.py: TFs shown with "interfaces only", the TF at the
// centre with every shell hidden (-1: nothing drawn); with #selftest&probe=X,Y the TF at that pixel,
// shown in the picked-face box as a click would show it.
if (location.hash.includes("selftest")) {
  interfacesOnly = true;
  document.body.setAttribute("data-interfaces-shown", String(api.visibleFaces().length));
  interfacesOnly = false;
  shellOn.fill(false);
  document.body.setAttribute("data-hidden-centre-face", String(faceAt(b.width / 2, b.height / 2)));
  const at = cut.at;
  cut.at = 0;  // everything cut away: nothing picked
  document.body.setAttribute("data-cut-centre-face", String(faceAt(b.width / 2, b.height / 2)));
  cut.at = at;
  shellOn.fill(true);
  if (R) {  // the report's numbers, for tests/cli/remesh_report.py
    const out = document.createElement("pre"); out.id = "selftest-report"; out.hidden = true;
    out.textContent = JSON.stringify({report: api.report, worstTets: api.worstTets});
    document.body.appendChild(out);
  }
  const probe = /probe=(\d+),(\d+)/.exec(location.hash);
  if (probe) {  // as a click there would
    const f = faceAt(+probe[1] + 0.5, +probe[2] + 0.5);
    document.body.setAttribute("data-probe-face", String(f));
    show(f);
  }
  const probes = /probes=([\d,]+)/.exec(location.hash);  // probes=X,Y,X,Y,...: data-probe-faces
  if (probes) {
    const v = probes[1].split(",").map(Number), got = [];
    for (let i = 0; i + 1 < v.length; i += 2) got.push(faceAt(v[i] + 0.5, v[i + 1] + 0.5));
    document.body.setAttribute("data-probe-faces", got.join(","));
  }
}
draw();
gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));  // waits for the picture
api.ready = true;
if (api.status !== "error") { api.status = "ok"; document.body.setAttribute("data-status", "ok"); }
} catch (e) { fail(String(e && e.stack || e)); }
})();
</script>
</body></html>
)MBPAGE";

}  // namespace meshbrep::view
