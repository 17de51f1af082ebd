// The viewer's page: everything inline (no network, scripts or fonts from elsewhere), drawn on
// canvases. The script reads the data from a JSON script element, so the page is a document a
// program can parse too. `#t=0.5` opens it half way; `#selftest` reports what it drew into
// <pre id="selftest"> (the test suite loads it in headless chromium).
#include "viz/view_page.hpp"

#include <string_view>

namespace clutterplan::detail {
namespace {

constexpr std::string_view kHead = R"html(<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>clutterplan view</title>
<style>
body { font-family: sans-serif; margin: 12px; color: #212121; background: #fafafa; }
h1 { font-size: 17px; margin: 0 0 4px 0; }
#step { font-size: 13px; color: #424242; min-height: 17px; }
#controls { display: flex; gap: 14px; align-items: center; margin: 8px 0; font-size: 13px; flex-wrap: wrap; }
#time { width: 420px; }
#views { display: flex; gap: 10px; }
figure { margin: 0; background: #ffffff; border: 1px solid #bdbdbd; }
figcaption { font-size: 12px; padding: 3px 6px; background: #eeeeee; }
canvas { display: block; }
#tooltip { position: fixed; pointer-events: none; background: #212121; color: #ffffff; font-size: 12px;
           padding: 3px 6px; border-radius: 3px; display: none; white-space: pre; }
#legend { font-size: 12px; margin-top: 8px; display: flex; flex-wrap: wrap; gap: 4px 16px; max-width: 1200px; }
.swatch { display: inline-block; width: 22px; height: 10px; margin-right: 4px; vertical-align: middle; }
#selftest { display: none; }
</style>
</head>
<body>
<h1 id="title"></h1>
<div id="step"></div>
<div id="controls">
  <button id="play" type="button">Play</button>
  <input id="time" type="range" min="0" max="0" value="0" aria-label="time">
  <span id="clock"></span>
  <label>pressure distribution <select id="track"></select></label>
  <label id="replayToggle"><input id="showReplay" type="checkbox" checked> replay beside</label>
  <label id="candidatesToggle"><input id="showCandidates" type="checkbox"> rejection map</label>
</div>
<div id="views">
  <figure><figcaption id="leftCaption"></figcaption><canvas id="left" width="640" height="520"></canvas></figure>
  <figure id="rightFigure"><figcaption id="rightCaption"></figcaption><canvas id="right" width="640" height="520"></canvas></figure>
</div>
<div id="legend"></div>
<div id="tooltip"></div>
<ul id="objects" hidden></ul>
<pre id="selftest"></pre>
<script id="data" type="application/json">)html";

constexpr std::string_view kScript = R"html(</script>
<script>
"use strict";
const data = JSON.parse(document.getElementById("data").textContent);
const frames = data.frames;
const frameCount = frames.hand.length;
const predicted = frames.tracks.filter(t => t.kind === "predicted");
const replays = frames.tracks.filter(t => t.kind === "replay");
const $ = id => document.getElementById(id);
const deg = r => r * 180 / Math.PI;
const fmt = (v, d) => (Math.abs(v) < 0.5 * Math.pow(10, -d) ? 0 : v).toFixed(d);
const poseText = p => "[" + fmt(p[0], 4) + ", " + fmt(p[1], 4) + ", " + fmt(deg(p[2]), 1) + "]";

const transform = (pose, pt) => {
  const c = Math.cos(pose[2]), s = Math.sin(pose[2]);
  return [pose[0] + c * pt[0] - s * pt[1], pose[1] + s * pt[0] + c * pt[1]];
};

// World bounds over everything any frame shows.
const bounds = { lo: [Infinity, Infinity], hi: [-Infinity, -Infinity] };
const grow = p => { bounds.lo = [Math.min(bounds.lo[0], p[0]), Math.min(bounds.lo[1], p[1])];
                    bounds.hi = [Math.max(bounds.hi[0], p[0]), Math.max(bounds.hi[1], p[1])]; };
data.obstacles.forEach(o => o.outline.forEach(grow));
const radius = data.objects.map(o => Math.max(...o.outline.map(p => Math.hypot(p[0], p[1]))));
const handRadius = Math.max(...data.hand.parts.flatMap(p => p.outline.map(q => Math.hypot(q[0], q[1]))));
frames.tracks.forEach(t => t.poses.forEach(f => f.forEach((p, i) => {
  grow([p[0] - radius[i], p[1] - radius[i]]); grow([p[0] + radius[i], p[1] + radius[i]]); })));
frames.hand.forEach(h => { grow([h[0] - handRadius, h[1] - handRadius]); grow([h[0] + handRadius, h[1] + handRadius]); });
data.candidates.forEach(c => { grow(c.tail); grow(c.tip); });
const margin = 0.03;
bounds.lo = bounds.lo.map(v => v - margin); bounds.hi = bounds.hi.map(v => v + margin);

function view(canvas) {
  const w = canvas.width, h = canvas.height;
  const scale = Math.min(w / (bounds.hi[0] - bounds.lo[0]), h / (bounds.hi[1] - bounds.lo[1]));
  const ox = (w - scale * (bounds.hi[0] - bounds.lo[0])) / 2, oy = (h - scale * (bounds.hi[1] - bounds.lo[1])) / 2;
  return { scale,
    px: p => [ox + (p[0] - bounds.lo[0]) * scale, h - oy - (p[1] - bounds.lo[1]) * scale],
    world: (x, y) => [bounds.lo[0] + (x - ox) / scale, bounds.lo[1] + (h - oy - y) / scale] };
}

function path(ctx, v, points, close) {
  ctx.beginPath();
  points.forEach((p, i) => { const q = v.px(p); if (i === 0) ctx.moveTo(q[0], q[1]); else ctx.lineTo(q[0], q[1]); });
  if (close) ctx.closePath();
}

function arrow(ctx, v, a, b, colour, width) {
  const pa = v.px(a), pb = v.px(b);
  ctx.strokeStyle = colour; ctx.fillStyle = colour; ctx.lineWidth = width;
  ctx.beginPath(); ctx.moveTo(pa[0], pa[1]); ctx.lineTo(pb[0], pb[1]); ctx.stroke();
  const ang = Math.atan2(pb[1] - pa[1], pb[0] - pa[0]);
  ctx.beginPath(); ctx.moveTo(pb[0], pb[1]);
  ctx.lineTo(pb[0] - 7 * Math.cos(ang - 0.4), pb[1] - 7 * Math.sin(ang - 0.4));
  ctx.lineTo(pb[0] - 7 * Math.cos(ang + 0.4), pb[1] - 7 * Math.sin(ang + 0.4));
  ctx.closePath(); ctx.fill();
}

function objectOutline(i, pose) { return data.objects[i].outline.map(p => transform(pose, p)); }

function draw(canvas, track, f) {
  const ctx = canvas.getContext("2d"), v = view(canvas);
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  ctx.fillStyle = "#ffffff"; ctx.fillRect(0, 0, canvas.width, canvas.height);
  // The world frame at its origin, when it is in view.
  const o = v.px([0, 0]);
  if (o[0] >= 0 && o[0] <= canvas.width && o[1] >= 0 && o[1] <= canvas.height) {
    arrow(ctx, v, [0, 0], [0.05, 0], "#c62828", 1.5); arrow(ctx, v, [0, 0], [0, 0.05], "#2e7d32", 1.5);
  }
  data.obstacles.forEach(ob => { path(ctx, v, ob.outline, true); ctx.fillStyle = "#9e9e9e"; ctx.fill();
                                 ctx.strokeStyle = "#424242"; ctx.lineWidth = 1; ctx.stroke(); });
  if ($("showCandidates").checked) {
    data.candidates.filter(c => !c.feasible).forEach(c => { ctx.globalAlpha = 0.45; arrow(ctx, v, c.tail, c.tip, c.colour, 1); });
    ctx.globalAlpha = 1;
    data.candidates.filter(c => c.feasible).forEach(c => arrow(ctx, v, c.tail, c.tip, c.colour, 2));
  }
  const poses = track.poses[f];
  data.objects.forEach((ob, i) => {
    const first = track.poses[0][i];
    const moved = track.poses.some(p => Math.hypot(p[i][0] - first[0], p[i][1] - first[1]) > 1e-4 || Math.abs(p[i][2] - first[2]) > 1e-4);
    if (!moved) return;
    // Where it started (dashed) and its path so far, in the track's colour.
    path(ctx, v, objectOutline(i, first), true); ctx.setLineDash([4, 3]); ctx.strokeStyle = track.colour;
    ctx.lineWidth = 1; ctx.stroke(); ctx.setLineDash([]);
    path(ctx, v, track.poses.slice(0, f + 1).map(p => p[i]), false); ctx.lineWidth = 2; ctx.stroke();
  });
  data.objects.forEach((ob, i) => {
    const held = frames.held[f] === i;
    path(ctx, v, objectOutline(i, poses[i]), true);
    ctx.globalAlpha = held ? 0.55 : 1;
    ctx.fillStyle = ob.target ? "#a5d6a7" : "#90caf9"; ctx.fill();
    ctx.strokeStyle = ob.target ? "#1b5e20" : "#1565c0"; ctx.lineWidth = ob.target ? 2 : 1.2;
    if (held) ctx.setLineDash([5, 3]);
    ctx.stroke(); ctx.setLineDash([]); ctx.globalAlpha = 1;
    const c = v.px(poses[i]); ctx.fillStyle = "#0d0d0d"; ctx.font = "11px sans-serif"; ctx.textAlign = "center";
    ctx.fillText(ob.name + (held ? " (held)" : ""), c[0], c[1] + 4);
  });
  const hand = frames.hand[f], closed = frames.closed[f] === 1;
  data.hand.parts.forEach(part => {
    path(ctx, v, part.outline.map(p => transform(hand, p)), true);
    ctx.fillStyle = closed ? "#8d6e63" : "#d7ccc8"; ctx.globalAlpha = 0.9; ctx.fill(); ctx.globalAlpha = 1;
    ctx.strokeStyle = "#3e2723"; ctx.lineWidth = 1.5; ctx.stroke();
  });
  // 10 cm scale bar.
  const a = [14, canvas.height - 12], len = 0.1 * v.scale;
  ctx.strokeStyle = "#000000"; ctx.lineWidth = 1.5; ctx.beginPath(); ctx.moveTo(a[0], a[1] - 6); ctx.lineTo(a[0], a[1]);
  ctx.lineTo(a[0] + len, a[1]); ctx.lineTo(a[0] + len, a[1] - 6); ctx.stroke();
  ctx.fillStyle = "#000000"; ctx.textAlign = "center"; ctx.fillText("10 cm", a[0] + len / 2, a[1] - 8);
}

const select = $("track");
predicted.forEach((t, i) => { const o = document.createElement("option"); o.value = i; o.textContent = t.pressure; select.appendChild(o); });
const slider = $("time");
slider.max = String(frameCount - 1);
$("title").textContent = "clutterplan view: " + data.title + " (" + data.kind + " of scene '" + data.scene.name + "')";
document.title = "clutterplan view: " + data.title;
if (replays.length === 0) { $("rightFigure").style.display = "none"; $("replayToggle").style.display = "none"; }
if (data.candidates.length === 0) $("candidatesToggle").style.display = "none";

function current() { return predicted[Number(select.value) || 0]; }
function currentReplay() { const p = current().pressure; return replays.find(r => r.pressure === p); }

function render() {
  const f = Number(slider.value);
  const track = current();
  draw($("left"), track, f);
  $("leftCaption").textContent = "predicted (" + track.pressure + " pressure for every object)";
  const replay = currentReplay();
  const showReplay = replay && $("showReplay").checked;
  $("rightFigure").style.display = showReplay ? "" : "none";
  if (showReplay) { draw($("right"), replay, f); $("rightCaption").textContent = replay.name + " (full contact)"; }
  $("step").textContent = frames.labels[frames.label[f]] + " — hand travel " + frames.travel[f].toFixed(3) + " m";
  $("clock").textContent = "frame " + (f + 1) + " of " + frameCount;
  const list = $("objects"); list.innerHTML = "";
  data.objects.forEach((o, i) => { const li = document.createElement("li"); li.dataset.name = o.name;
    li.textContent = o.name + " " + poseText(track.poses[f][i]); list.appendChild(li); });
}

let timer = null;
$("play").addEventListener("click", () => {
  if (timer) { clearInterval(timer); timer = null; $("play").textContent = "Play"; return; }
  if (Number(slider.value) >= frameCount - 1) slider.value = "0";
  $("play").textContent = "Pause";
  timer = setInterval(() => {
    const f = Number(slider.value) + 1;
    if (f >= frameCount) { clearInterval(timer); timer = null; $("play").textContent = "Play"; return; }
    slider.value = String(f); render();
  }, 30);
});
[slider, select, $("showReplay"), $("showCandidates")].forEach(e => e.addEventListener("input", render));
select.addEventListener("change", render);

// Hover: the object, obstacle or candidate under the pointer, with its pose.
function inside(points, q) {
  let hit = false;
  for (let i = 0, j = points.length - 1; i < points.length; j = i++) {
    const a = points[i], b = points[j];
    if ((a[1] > q[1]) !== (b[1] > q[1]) && q[0] < (b[0] - a[0]) * (q[1] - a[1]) / (b[1] - a[1]) + a[0]) hit = !hit;
  }
  return hit;
}
function hover(canvas, trackOf) {
  canvas.addEventListener("mousemove", ev => {
    const rect = canvas.getBoundingClientRect(), v = view(canvas);
    const q = v.world(ev.clientX - rect.left, ev.clientY - rect.top);
    const f = Number(slider.value), track = trackOf();
    let text = "";
    data.objects.forEach((o, i) => { if (!text && inside(objectOutline(i, track.poses[f][i]), q))
      text = o.name + (o.target ? " (target)" : "") + "\n" + poseText(track.poses[f][i]) + " (" + track.name + ")"; });
    if (!text) data.obstacles.forEach(o => { if (!text && inside(o.outline, q)) text = o.name + " (obstacle)\n" + poseText(o.pose); });
    if (!text && $("showCandidates").checked) data.candidates.forEach(c => {
      const a = v.px(c.tail), b = v.px(c.tip), p = [ev.clientX - rect.left, ev.clientY - rect.top];
      const t = Math.max(0, Math.min(1, ((p[0] - a[0]) * (b[0] - a[0]) + (p[1] - a[1]) * (b[1] - a[1])) / (Math.hypot(b[0] - a[0], b[1] - a[1]) ** 2 || 1)));
      if (!text && Math.hypot(p[0] - a[0] - t * (b[0] - a[0]), p[1] - a[1] - t * (b[1] - a[1])) < 4) text = c.text; });
    if (!text) text = "[" + fmt(q[0], 4) + ", " + fmt(q[1], 4) + "]";
    const tip = $("tooltip"); tip.textContent = text; tip.style.display = "block";
    tip.style.left = (ev.clientX + 14) + "px"; tip.style.top = (ev.clientY + 10) + "px";
  });
  canvas.addEventListener("mouseleave", () => { $("tooltip").style.display = "none"; });
}
hover($("left"), current);
hover($("right"), () => currentReplay() || current());

// The legend: every mark drawn.
function legend(colour, label, style) {
  const span = document.createElement("span");
  const sw = document.createElement("span"); sw.className = "swatch";
  sw.style.cssText = style || ("background:" + colour);
  span.appendChild(sw); span.appendChild(document.createTextNode(label)); $("legend").appendChild(span);
}
legend("#9e9e9e", "obstacle");
legend("#90caf9", "movable object");
legend("#a5d6a7", "target");
legend("#d7ccc8", "hand, fingers open", "background:#d7ccc8;border:1px solid #3e2723");
legend("#8d6e63", "hand, fingers closed", "background:#8d6e63;border:1px solid #3e2723");
legend("", "held object (lifted above the scene)", "border:1px dashed #1565c0;background:#90caf988");
predicted.forEach(t => legend("", "path and start pose (dashed) of a moved object, " + t.pressure + " pressure",
                              "border-top:2px solid " + t.colour + ";height:0"));
legend("", "world x axis", "border-top:2px solid #c62828;height:0");
legend("", "world y axis", "border-top:2px solid #2e7d32;height:0");
if (replays.length) legend("", "right: the " + replays[0].name.split(" ")[0] + " replay of the same plan, full contact", "border:1px solid #757575");
const codes = {};
data.candidates.forEach(c => { codes[c.code] = codes[c.code] || { colour: c.colour, n: 0 }; codes[c.code].n++; });
Object.keys(codes).sort().forEach(k => legend("", "rejection map: " + k + " (" + codes[k].n + ")",
                                              "border-top:2px solid " + codes[k].colour + ";height:0"));

// #t=FRACTION opens at that point of the plan; #selftest reports what the page drew.
const hash = new URLSearchParams(location.hash.replace(/^#/, ""));
if (hash.has("t")) slider.value = String(Math.round(Number(hash.get("t")) * (frameCount - 1)));
if (hash.has("candidates")) $("showCandidates").checked = true;
render();
if (hash.has("selftest")) {
  const listed = () => Array.from(document.querySelectorAll("#objects li")).map(li => li.textContent);
  const pixels = () => $("left").toDataURL();
  slider.value = "0"; render();
  const firstList = listed(), firstPixels = pixels();
  slider.value = String(frameCount - 1); render();
  const lastList = listed(), lastPixels = pixels();
  const movedObjects = data.objects.filter((o, i) => firstList[i] !== lastList[i]).map(o => o.name);
  $("selftest").textContent = JSON.stringify({
    objects: data.objects.map(o => o.name), listed: lastList.length, frames: frameCount,
    tracks: frames.tracks.map(t => t.name), movedObjects, pixelsChanged: firstPixels !== lastPixels,
    steps: frames.labels.length, candidates: data.candidates.length, legend: $("legend").children.length });
}
</script>
</body>
</html>
)html";

}  // namespace

std::string viewPage(const std::string& dataJson) {
  // "</" would end the script element early (a name may hold "</script>"): JSON allows "<\/".
  std::string safe;
  safe.reserve(dataJson.size());
  for (std::size_t i = 0; i < dataJson.size(); ++i) {
    if (dataJson[i] == '<' && i + 1 < dataJson.size() && dataJson[i + 1] == '/') {
      safe += "<\\/";
      ++i;
    } else {
      safe += dataJson[i];
    }
  }
  std::string out;
  out.reserve(kHead.size() + safe.size() + kScript.size());
  out.append(kHead).append(safe).append(kScript);
  return out;
}

}  // namespace clutterplan::detail
