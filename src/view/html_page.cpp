// The page `extract --html` writes, everything inline (no network): a WebGL canvas (orbit: drag,
// pan: shift- or right-drag, zoom: wheel, reset), each TF drawn as one range of triangles in its
// palette colour with the PNG's Lambert shading, TEs as lines, TVs as points; check boxes per
// region, shell and surface tag and "interfaces only"; a click picks the TF under the cursor from
// an offscreen framebuffer where every TF is drawn in the colour id + 1 (exact); the summary box
// and the per-shell table (paper §9 checks), the notes. window.meshbrep: ready, status, faceAt(x,
// y) (the TF at a canvas pixel, -1 for none), visibleFaces(), draw(), reset(). Errors go into
// body[data-status] and #errors; #selftest in the address runs the toggles once for the tests.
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
const D = JSON.parse(document.getElementById("meshbrep-data").textContent);
function floats(id) {
  const s = atob(document.getElementById(id).textContent.trim());
  const bytes = new Uint8Array(s.length);
  for (let i = 0; i < s.length; ++i) bytes[i] = s.charCodeAt(i);
  return new Float32Array(bytes.buffer);
}
const tri = floats("meshbrep-triangles"), seg = floats("meshbrep-segments"), tv = floats("meshbrep-vertices");
const el = id => document.getElementById(id);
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
const triBuf = buffer(tri), nrmBuf = buffer(flatNormals(tri)), segBuf = buffer(seg), tvBuf = buffer(tv);
const worstBuf = buffer(worst), worstNrmBuf = buffer(flatNormals(worst));
const zero = buffer(new Float32Array(Math.max(seg.length, tv.length, 3)));

// Camera: orthographic, fitted to the bounding box; orbit by yaw about z and pitch.
let lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
for (const a of [tri, seg, tv]) for (let i = 0; i < a.length; i += 3) for (let k = 0; k < 3; ++k) { lo[k] = Math.min(lo[k], a[i+k]); hi[k] = Math.max(hi[k], a[i+k]); }
if (!isFinite(lo[0])) { lo = [0, 0, 0]; hi = [1, 1, 1]; }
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
function matrix() {
  const {eye, r, u} = basis();
  const w = canvas.width, h = canvas.height, k = cam.zoom / radius / 1.1;
  const sx = k * Math.min(w, h) / w, sy = k * Math.min(w, h) / h, sz = -1 / (radius * 1.05);
  const row = (a, s, t) => [a[0]*s, a[1]*s, a[2]*s, -(a[0]*centre[0] + a[1]*centre[1] + a[2]*centre[2]) * s + t];
  const X = row(r, sx, cam.pan[0]), Y = row(u, sy, cam.pan[1]), Z = row(eye, sz, 0);
  return {eye, m: new Float32Array([X[0], Y[0], Z[0], 0, X[1], Y[1], Z[1], 0, X[2], Y[2], Z[2], 0, X[3], Y[3], Z[3], 1])};
}
function attrib(b, loc) { gl.bindBuffer(gl.ARRAY_BUFFER, b); gl.vertexAttribPointer(loc, 3, gl.FLOAT, false, 0, 0); gl.enableVertexAttribArray(loc); }
function scene(pick) {
  const {eye, m} = matrix();
  gl.viewport(0, 0, canvas.width, canvas.height);
  gl.clearColor(pick ? 0 : 1, pick ? 0 : 1, pick ? 0 : 1, 1);
  gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
  gl.enable(gl.DEPTH_TEST); gl.depthFunc(gl.LEQUAL);
  gl.useProgram(shaded);
  gl.uniformMatrix4fv(U.m, false, m); gl.uniform3fv(U.eye, eye); gl.uniform1f(U.lit, pick ? 0 : 1);
  gl.uniform4fv(U.cut, cutPlane());
  attrib(triBuf, 0); attrib(nrmBuf, 1);
  gl.enable(gl.POLYGON_OFFSET_FILL); gl.polygonOffset(1, 1);
  for (const f of D.faces) {
    if (!f.count || !faceShown(f)) continue;
    const id = f.id + 1;
    if (pick) gl.uniform3f(U.c, (id & 255) / 255, ((id >> 8) & 255) / 255, ((id >> 16) & 255) / 255);
    else gl.uniform3f(U.c, f.colour[0] / 255, f.colour[1] / 255, f.colour[2] / 255);
    gl.drawArrays(gl.TRIANGLES, f.first * 3, f.count * 3);
  }
  gl.disable(gl.POLYGON_OFFSET_FILL);
  if (pick) return;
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
// The id framebuffer (an RGBA8 texture: exact ids up to 2^24 - 1), the canvas's size.
const fb = gl.createFramebuffer(), idTex = gl.createTexture(), depth = gl.createRenderbuffer();
let fbSize = [0, 0];
function pickBuffer() {
  gl.bindFramebuffer(gl.FRAMEBUFFER, fb);
  if (fbSize[0] !== canvas.width || fbSize[1] !== canvas.height) {
    gl.bindTexture(gl.TEXTURE_2D, idTex);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA, canvas.width, canvas.height, 0, gl.RGBA, gl.UNSIGNED_BYTE, null);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.CLAMP_TO_EDGE);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.CLAMP_TO_EDGE);
    gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0, gl.TEXTURE_2D, idTex, 0);
    gl.bindRenderbuffer(gl.RENDERBUFFER, depth);
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT16, canvas.width, canvas.height);
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, depth);
    fbSize = [canvas.width, canvas.height];
  }
}
// The TF at canvas pixel (x, y) in CSS pixels from the top left: -1 for none.
function faceAt(x, y) {
  const q = window.devicePixelRatio || 1;
  const px = Math.floor(x * q), py = canvas.height - 1 - Math.floor(y * q);
  if (px < 0 || py < 0 || px >= canvas.width || py >= canvas.height) return -1;
  pickBuffer();
  scene(true);
  const c = new Uint8Array(4);
  gl.readPixels(px, py, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, c);
  gl.bindFramebuffer(gl.FRAMEBUFFER, null);
  return (c[0] | (c[1] << 8) | (c[2] << 16)) - 1;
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
draw();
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
}
draw();
api.ready = true;
if (api.status !== "error") { api.status = "ok"; document.body.setAttribute("data-status", "ok"); }
} catch (e) { fail(String(e && e.stack || e)); }
})();
</script>
</body></html>
)MBPAGE";

}  // namespace meshbrep::view
