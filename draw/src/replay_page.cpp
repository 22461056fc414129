#include "intervote/draw/replay_page.hpp"

#include "svg.hpp"

namespace intervote::draw {

using detail::escape;
using detail::num;

namespace {

// The page's style and script: static text; the run comes as JSON in a script element of type
// application/json and the decisions as one <template> a step (their SVG ids would clash if
// they were all in the document at once: one is cloned into view at a time).
constexpr const char* kStyle = R"css(
body { font-family: "DejaVu Sans", Helvetica, Arial, sans-serif; margin: 16px; color: #111; }
h1 { font-size: 17px; margin: 0 0 8px; }
#controls { display: flex; gap: 10px; align-items: center; margin: 8px 0; }
#controls input[type=range] { width: 420px; }
#main { display: flex; gap: 18px; align-items: flex-start; }
#grid { background: #fff; }
#status { font-size: 13px; margin: 6px 0; min-height: 1.3em; }
#legend { font-size: 12px; color: #333; max-width: 480px; }
.swatch { display: inline-block; width: 12px; height: 12px; vertical-align: middle; margin: 0 3px 0 10px; }
)css";

constexpr const char* kScript = R"js(
"use strict";
const errors = [];
window.onerror = (msg, src, line) => { errors.push(msg + " (line " + line + ")"); };
const run = JSON.parse(document.getElementById("run").textContent);
const svgNS = "http://www.w3.org/2000/svg";
const cell = Math.max(12, Math.floor(480 / Math.max(run.width, run.height)));
const grid = document.getElementById("grid");
const pad = 10;  // room for an agent on the grid's edge
grid.setAttribute("width", run.width * cell + 2 * pad);
grid.setAttribute("height", run.height * cell + 2 * pad);
const X = x => pad + x * cell, Y = y => pad + (run.height - y) * cell;  // +y is heading 0: up
function el(name, attrs, parent) {
  const e = document.createElementNS(svgNS, name);
  for (const k in attrs) e.setAttribute(k, attrs[k]);
  if (parent) parent.appendChild(e);
  return e;
}
// The static layer: grid lines and the target.
const base = el("g", {}, grid);
for (let i = 0; i <= run.width; ++i)
  el("line", {x1: X(i), y1: Y(run.height), x2: X(i), y2: Y(0), stroke: "#ddd"}, base);
for (let j = 0; j <= run.height; ++j)
  el("line", {x1: X(0), y1: Y(j), x2: X(run.width), y2: Y(j), stroke: "#ddd"}, base);
el("rect", {x: X(0), y: Y(run.height), width: run.width * cell, height: run.height * cell,
            fill: "none", stroke: "#999"}, base);
el("rect", {class: "target", x: X(run.target[0]), y: Y(run.target[1] + 1), width: cell, height: cell,
            fill: "#2ca02c", "fill-opacity": 0.35, stroke: "#2ca02c", "stroke-width": 2}, base);
const obstacles = el("g", {class: "obstacles"}, grid);
const seen = el("g", {class: "perceived"}, grid);
const path = el("path", {class: "trajectory", fill: "none", stroke: "#1f77b4",
                             "stroke-width": 2, "stroke-linejoin": "round"}, grid);
const agent = el("circle", {class: "agent", r: cell * 0.3, fill: "#1f77b4", stroke: "#fff",
                            "stroke-width": 1.5}, grid);
const marks = el("g", {class: "locks"}, grid);  // above the agent: a lock is where it stayed
const slider = document.getElementById("step");
slider.max = run.frames.length;
const status = document.getElementById("status");
const decision = document.getElementById("decision");
let shown = 0;
// Frame k: the world during step k and the agent after it (0: before the first step).
function show(k) {
  shown = k;
  slider.value = k;
  const f = k > 0 ? run.frames[k - 1] : null;
  obstacles.replaceChildren();
  for (const [x, y] of (f || run.frames[0] || {obstacles: []}).obstacles)
    el("rect", {x: X(x), y: Y(y + 1), width: cell, height: cell, fill: "#555"}, obstacles);
  marks.replaceChildren();
  seen.replaceChildren();
  if (f) {  // what the agent perceived, from where it decided (its position before the step)
    const [px, py] = k > 1 ? run.frames[k - 2].position : run.start;
    el("circle", {cx: X(px), cy: Y(py), r: run.radius * cell, fill: "none", stroke: "#d62728",
                  "stroke-dasharray": "4 3", "stroke-opacity": 0.7}, seen);
    for (const [x, y] of f.perceived)
      el("rect", {x: X(x) + 1.5, y: Y(y + 1) + 1.5, width: cell - 3, height: cell - 3, fill: "none",
                  stroke: "#d62728", "stroke-width": 2.5}, seen);
  }
  const points = [run.start];
  for (let i = 0; i < k; ++i) {
    const g = run.frames[i];
    points.push(g.position);
    if (g.lock === "none") continue;
    const [x, y] = g.position;
    const c = g.lock === "blocked" ? "#ff7f0e" : "#d62728";
    el("path", {class: "lock " + g.lock, d: `M${X(x) - 5} ${Y(y) - 5}l10 10m0 -10l-10 10`,
                stroke: c, "stroke-width": 2.5}, marks);
  }
  // A move across a wrapping edge is not drawn across the grid: the line breaks there.
  path.setAttribute("d", points.map((p, i) => {
    const q = points[Math.max(0, i - 1)];
    const jump = Math.abs(p[0] - q[0]) > run.width / 2 || Math.abs(p[1] - q[1]) > run.height / 2;
    return (i === 0 || jump ? "M" : "L") + X(p[0]) + " " + Y(p[1]);
  }).join(""));
  const p = points[points.length - 1];
  agent.setAttribute("cx", X(p[0]));
  agent.setAttribute("cy", Y(p[1]));
  decision.replaceChildren();
  if (!f) {
    status.textContent = "Before the first step: the agent at its start (obstacles as in step 1).";
    return;
  }
  const a = f.action ? `speed ${f.action[0].toFixed(3)}, heading ${f.action[1].toFixed(1)}` : "none";
  const why = {none: "moved", no_action: "locked: no action found",
               blocked: "locked: the move was blocked"}[f.lock];
  status.textContent = `Step ${f.step} of ${run.frames.length}: ${why}; action ${a}; ` +
                       `agenda ${f.agenda}; ${f.obstacles.length} obstacles.`;
  const t = document.getElementById("d" + k);
  if (t) decision.appendChild(t.content.cloneNode(true));
}
let timer = null;
const play = document.getElementById("play");
function stop() { clearInterval(timer); timer = null; play.textContent = "Play"; }
play.onclick = () => {
  if (timer) return stop();
  if (shown >= run.frames.length) show(0);
  play.textContent = "Pause";
  timer = setInterval(() => shown < run.frames.length ? show(shown + 1) : stop(),
                      Number(document.getElementById("speed").value));
};
slider.oninput = () => { stop(); show(Number(slider.value)); };
document.addEventListener("keydown", e => {
  if (e.key === "ArrowRight") { stop(); show(Math.min(run.frames.length, shown + 1)); }
  if (e.key === "ArrowLeft") { stop(); show(Math.max(0, shown - 1)); }
});
// "#selftest": every frame shown and checked against the run's data, then the verdict in the
// title (what the headless browser test reads). "#step=K" opens at frame K.
function selftest() {
  const bad = [];
  for (let k = 0; k <= run.frames.length; ++k) {
    show(k);
    const f = k > 0 ? run.frames[k - 1] : null;
    const want = f ? f.obstacles.length : (run.frames[0] ? run.frames[0].obstacles.length : 0);
    if (obstacles.childElementCount !== want) bad.push(`frame ${k}: ${obstacles.childElementCount} obstacles`);
    const p = f ? f.position : run.start;
    if (Math.abs(Number(agent.getAttribute("cx")) - X(p[0])) > 1e-6 ||
        Math.abs(Number(agent.getAttribute("cy")) - Y(p[1])) > 1e-6) bad.push(`frame ${k}: agent misplaced`);
    const locks = run.frames.slice(0, k).filter(g => g.lock !== "none").length;
    if (marks.childElementCount !== locks) bad.push(`frame ${k}: ${marks.childElementCount} lock marks`);
    if (f && !decision.querySelector("svg.intervote-decision .plot")) bad.push(`frame ${k}: no decision`);
    if (f && seen.querySelectorAll("rect").length !== f.perceived.length)
      bad.push(`frame ${k}: perceived cells misdrawn`);
  }
  bad.push(...errors);
  document.title = bad.length ? "selftest failed: " + bad.slice(0, 5).join("; ")
                              : "selftest ok " + (run.frames.length + 1);
  const out = document.createElement("pre");
  out.id = "selftest";
  out.textContent = document.title;
  document.body.appendChild(out);
}
const hash = location.hash;
if (hash === "#selftest") selftest();
else show(hash.startsWith("#step=") ? Math.min(run.frames.length, Number(hash.slice(6)) || 0) : 0);
)js";

std::string cells(const std::vector<std::array<int, 2>>& cs) {
  std::string j = "[";
  for (std::size_t i = 0; i < cs.size(); ++i)
    j += (i ? ",[" : "[") + std::to_string(cs[i][0]) + "," + std::to_string(cs[i][1]) + "]";
  return j + "]";
}

std::string frames_json(const ReplayRun& run) {
  std::string j = "{\"width\":" + std::to_string(run.width) +
                  ",\"height\":" + std::to_string(run.height) + ",\"start\":[" +
                  num(run.start[0], -1) + "," + num(run.start[1], -1) + "],\"target\":[" +
                  std::to_string(run.target[0]) + "," + std::to_string(run.target[1]) +
                  "],\"radius\":" + num(run.perception_radius, -1) + ",\"frames\":[";
  for (std::size_t k = 0; k < run.frames.size(); ++k) {
    const ReplayFrame& f = run.frames[k];
    j += (k ? ",{" : "{");
    j += "\"step\":" + std::to_string(f.step) + ",\"position\":[" + num(f.position[0], -1) + "," +
         num(f.position[1], -1) + "],\"lock\":\"" + escape(f.lock) +
         "\",\"agenda\":" + std::to_string(f.agenda) + ",\"action\":";
    j += f.action ? "[" + num((*f.action)[0], -1) + "," + num((*f.action)[1], -1) + "]" : "null";
    j += ",\"obstacles\":" + cells(f.obstacles) + ",\"perceived\":" + cells(f.perceived) + "}";
  }
  return j + "]}";
}

}  // namespace

std::string replay_html(const ReplayRun& run) {
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
                  escape(run.title) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n";
  h += "<h1>" + escape(run.title) + "</h1>\n";
  h += "<div id=\"controls\"><button id=\"play\" type=\"button\">Play</button>"
       "<input id=\"step\" type=\"range\" min=\"0\" value=\"0\" aria-label=\"step\">"
       "<label>delay <select id=\"speed\"><option value=\"400\">400 ms</option>"
       "<option value=\"150\" selected>150 ms</option><option value=\"50\">50 ms</option>"
       "</select></label></div>\n<div id=\"status\"></div>\n";
  h += "<div id=\"main\"><div><svg id=\"grid\" xmlns=\"http://www.w3.org/2000/svg\"></svg>\n"
       "<div id=\"legend\"><span class=\"swatch\" style=\"background:#555\"></span>obstacle"
       "<span class=\"swatch\" style=\"background:#9fd39f\"></span>target"
       "<span class=\"swatch\" style=\"background:#1f77b4;border-radius:6px\"></span>agent "
       "and trajectory<span class=\"swatch\" style=\"border:2px solid #d62728\"></span>"
       "perceived (within the dashed radius)<br><span "
       "style=\"color:#d62728;margin-left:10px\">&#x2716;</span> "
       "locked: no action <span style=\"color:#ff7f0e;margin-left:10px\">&#x2716;</span> "
       "locked: blocked move. Arrow keys step; the slider picks a step.</div></div>\n"
       "<div id=\"decision\"></div></div>\n";
  // JSON inside a script element: "</" would end it, so it is written "<\/".
  std::string data = frames_json(run);
  for (std::size_t p = data.find("</"); p != std::string::npos; p = data.find("</", p + 2))
    data.replace(p, 2, "<\\/");
  h += "<script id=\"run\" type=\"application/json\">" + data + "</script>\n";
  for (std::size_t k = 0; k < run.frames.size(); ++k)
    h += "<template id=\"d" + std::to_string(k + 1) + "\">" + run.frames[k].decision_svg +
         "</template>\n";
  h += std::string("<script>") + kScript + "</script>\n</body>\n</html>\n";
  return h;
}

}  // namespace intervote::draw
