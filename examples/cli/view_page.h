// Copyright (c) 2026 Intrinsic Triangulations for CGAL contributors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The page of `intrinsic view`: one self-contained HTML file. three.js and its
// OrbitControls (compiled into the tool, cmake/IntrinsicThreeJs.cmake) are
// ES modules of an import map with data: URLs, so the page needs no network
// and no other file; the scene is a JSON block the page's module reads.

#ifndef INTRINSIC_CLI_VIEW_PAGE_H
#define INTRINSIC_CLI_VIEW_PAGE_H

#include "cli_common.h"

#include <charconv>
#include <cstddef>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace intrinsic_view_assets {
extern const unsigned char three_module_js[];
extern const std::size_t three_module_js_size;
extern const unsigned char orbit_controls_js[];
extern const std::size_t orbit_controls_js_size;
extern const char three_js_version[];
} // namespace intrinsic_view_assets

namespace {

// What the page draws, in the file's unit.
struct View_scene {
  std::vector<float> positions;                // xyz per point
  std::vector<std::uint32_t> triangles;        // three points each
  std::vector<float> triangle_angles;          // smallest intrinsic angle (degrees) per triangle, or
  std::vector<float> point_angles;             // ... per point (then the colours are interpolated)
  std::vector<std::uint32_t> edge_points;      // intrinsic edges: polylines of points, one after the other,
  std::vector<std::uint32_t> edge_offsets{0};  // polyline i is edge_points[edge_offsets[i] .. edge_offsets[i + 1])
  std::vector<std::uint32_t> input_segments;   // input edges: pairs of points
  std::vector<std::uint32_t> marked_points;    // inserted (or kept) vertices
  std::string edges_label, points_label, colour_label;
  bool input_edges_shown = true;               // at first (the legend switches every layer)
  Json_object legend;                          // the counts, in the order shown
};

inline bool view_has_three_js() {
  return intrinsic_view_assets::three_module_js_size > 0 && intrinsic_view_assets::orbit_controls_js_size > 0;
}

inline std::string base64(const unsigned char* data, std::size_t n) {
  static constexpr char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string o;
  o.reserve((n + 2) / 3 * 4);
  for (std::size_t i = 0; i < n; i += 3) {
    const unsigned b0 = data[i], b1 = i + 1 < n ? data[i + 1] : 0u, b2 = i + 2 < n ? data[i + 2] : 0u;
    o += digits[b0 >> 2];
    o += digits[((b0 & 3u) << 4) | (b1 >> 4)];
    o += i + 1 < n ? digits[((b1 & 15u) << 2) | (b2 >> 6)] : '=';
    o += i + 2 < n ? digits[b2 & 63u] : '=';
  }
  return o;
}

template <class T>
void append_json_array(std::string& o, const std::vector<T>& v) {
  o += '[';
  char buf[32];
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (i > 0) o += ',';
    if constexpr (std::is_floating_point_v<T>) {
      if (!std::isfinite(v[i])) {
        o += "null";
        continue;
      }
    }
    const auto r = std::to_chars(buf, buf + sizeof buf, v[i]);
    o.append(buf, r.ptr);
  }
  o += ']';
}

// The scene as JSON, safe inside a <script> element ("</" becomes "<\/").
inline std::string scene_json(const View_scene& s) {
  std::string o = "{\"positions\":";
  append_json_array(o, s.positions);
  o += ",\"triangles\":";
  append_json_array(o, s.triangles);
  o += ",\"triangleAngles\":";
  append_json_array(o, s.triangle_angles);
  o += ",\"pointAngles\":";
  append_json_array(o, s.point_angles);
  o += ",\"edgePoints\":";
  append_json_array(o, s.edge_points);
  o += ",\"edgeOffsets\":";
  append_json_array(o, s.edge_offsets);
  o += ",\"inputSegments\":";
  append_json_array(o, s.input_segments);
  o += ",\"markedPoints\":";
  append_json_array(o, s.marked_points);
  o += ",\"edgesLabel\":" + json_string(s.edges_label) + ",\"pointsLabel\":" + json_string(s.points_label) +
       ",\"colourLabel\":" + json_string(s.colour_label) + ",\"inputEdgesShown\":" + (s.input_edges_shown ? "true" : "false") +
       ",\"legend\":" + s.legend.text() + "}";
  std::string safe;
  safe.reserve(o.size());
  for (std::size_t i = 0; i < o.size(); ++i) {
    if (o[i] == '<' && i + 1 < o.size() && o[i + 1] == '/') safe += "<\\";
    else safe += o[i];
  }
  return safe;
}

// The page's script: builds the three.js scene from the JSON block, renders
// it, then marks the root element (the marker the tests and the picture
// script wait for).
constexpr const char* view_page_script = R"JS(
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
const root = document.documentElement;
try {
  const s = JSON.parse(document.getElementById('scene').textContent);
  // Smallest angle 0 red, 20 orange, 30 yellow, 45 green, 60 blue (the legend's bar).
  const stops = [[0, [0.75, 0.05, 0.10]], [20, [0.95, 0.50, 0.10]], [30, [0.98, 0.85, 0.20]],
                 [45, [0.35, 0.75, 0.35]], [60, [0.20, 0.45, 0.85]]];
  const colourOf = (a) => {
    if (a === null) return [0.6, 0.6, 0.6];
    a = Math.max(0, Math.min(60, a));
    let k = 0;
    while (k + 2 < stops.length && a > stops[k + 1][0]) ++k;
    const t = (a - stops[k][0]) / (stops[k + 1][0] - stops[k][0]);
    return stops[k][1].map((c, i) => c + t * (stops[k + 1][1][i] - c));
  };
  const P = s.positions, T = s.triangles;
  const pos = new Float32Array(T.length * 3), col = new Float32Array(T.length * 3);
  for (let i = 0; i < T.length; ++i) {
    for (let c = 0; c < 3; ++c) pos[3 * i + c] = P[3 * T[i] + c];
    const rgb = colourOf(s.pointAngles.length ? s.pointAngles[T[i]] : s.triangleAngles[Math.floor(i / 3)]);
    const linear = new THREE.Color().setRGB(rgb[0], rgb[1], rgb[2], THREE.SRGBColorSpace);
    col[3 * i] = linear.r;
    col[3 * i + 1] = linear.g;
    col[3 * i + 2] = linear.b;
  }
  const surface = new THREE.BufferGeometry();
  surface.setAttribute('position', new THREE.BufferAttribute(pos, 3));
  surface.setAttribute('color', new THREE.BufferAttribute(col, 3));
  surface.computeVertexNormals();
  surface.computeBoundingSphere();
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xffffff);
  scene.add(new THREE.Mesh(surface, new THREE.MeshLambertMaterial({
    vertexColors: true, flatShading: true, side: THREE.DoubleSide,
    polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1 })));
  const allPoints = new THREE.BufferAttribute(new Float32Array(P), 3);
  const segments = (pairs, colour, opacity) => {
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', allPoints);
    g.setIndex(pairs);
    return new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color: colour, transparent: opacity < 1, opacity }));
  };
  const edgeSegments = [];
  for (let i = 0; i + 1 < s.edgeOffsets.length; ++i)
    for (let k = s.edgeOffsets[i]; k + 1 < s.edgeOffsets[i + 1]; ++k) edgeSegments.push(s.edgePoints[k], s.edgePoints[k + 1]);
  const layers = {
    input: segments(s.inputSegments, 0x9a9a9a, 0.8),
    edges: segments(edgeSegments, 0x111111, 1),
  };
  const pg = new THREE.BufferGeometry();
  pg.setAttribute('position', allPoints);
  pg.setIndex(s.markedPoints);
  layers.points = new THREE.Points(pg, new THREE.PointsMaterial({ color: 0xd000d0, size: 5, sizeAttenuation: false }));
  for (const l of Object.values(layers)) scene.add(l);
  layers.input.visible = s.inputEdgesShown;
  scene.add(new THREE.AmbientLight(0xffffff, 1.4));
  const light = new THREE.DirectionalLight(0xffffff, 1.8);
  scene.add(light);

  const sphere = surface.boundingSphere, r = Math.max(sphere.radius, 1e-30);
  const camera = new THREE.PerspectiveCamera(35, innerWidth / innerHeight, r / 100, r * 100);
  const dir = new THREE.Vector3(0.9, 0.7, 1.6).normalize();
  // `#zoom=F` in the page's address brings the camera F times closer (scripts/make_pictures.sh).
  const zoom = Number(new URLSearchParams(location.hash.slice(1)).get('zoom')) || 1;
  // Far enough that the bounding sphere fits the narrower side of the part right of the legend.
  const place = (width) => {
    const half = THREE.MathUtils.degToRad(17.5), aspect = width / innerHeight;
    const fit = Math.min(Math.sin(half), Math.sin(Math.atan(Math.tan(half) * aspect)));
    camera.position.copy(sphere.center).addScaledVector(dir, r / fit / Math.max(zoom, 1e-3));
    camera.lookAt(sphere.center);
  };
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(devicePixelRatio);
  renderer.setSize(innerWidth, innerHeight);
  document.body.appendChild(renderer.domElement);
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.copy(sphere.center);
  const render = () => {
    light.position.copy(camera.position);
    renderer.render(scene, camera);
  };
  controls.addEventListener('change', render);
  addEventListener('resize', () => {
    camera.aspect = innerWidth / innerHeight;
    camera.updateProjectionMatrix();
    frame();
    renderer.setSize(innerWidth, innerHeight);
    render();
  });

  const legend = document.getElementById('legend');
  const row = (text) => { const d = document.createElement('div'); d.textContent = text; legend.appendChild(d); return d; };
  for (const [k, v] of Object.entries(s.legend)) row(k.replaceAll('_', ' ') + ': ' + (typeof v === 'number' && !Number.isInteger(v) ? v.toFixed(2) : v));
  const bar = row(s.colourLabel);
  bar.className = 'bar';
  const toggle = (name, label) => {
    const d = row(''), box = document.createElement('input');
    box.type = 'checkbox';
    box.checked = layers[name].visible;
    box.onchange = () => { layers[name].visible = box.checked; render(); };
    const l = document.createElement('label');
    l.append(box, ' ' + label);
    d.appendChild(l);
  };
  toggle('edges', s.edgesLabel);
  toggle('input', 'input edges');
  if (s.markedPoints.length) toggle('points', s.pointsLabel);
  // The surface is centred in the part of the window right of the legend.
  const frame = () => {
    const w = legend.offsetWidth + 16;
    if (innerWidth > 2 * w) {
      camera.setViewOffset(innerWidth, innerHeight, -w / 2, 0, innerWidth, innerHeight);
      place(innerWidth - w);
    } else {
      camera.clearViewOffset();
      place(innerWidth);
    }
  };
  frame();
  render();
  requestAnimationFrame(() => { render(); root.setAttribute('data-rendered', '1'); });
} catch (e) {
  root.setAttribute('data-error', String(e && e.message || e));
  document.body.appendChild(document.createTextNode('intrinsic view: ' + e));
}
)JS";

// Writes the page of `scene`, titled after `title`, to `path`; returns its size in bytes.
inline std::size_t write_view_page(const std::string& path, const View_scene& scene, const std::string& title) {
  namespace A = intrinsic_view_assets;
  std::string html;
  html.reserve((A::three_module_js_size + A::orbit_controls_js_size) * 4 / 3 + scene.positions.size() * 12 + 20000);
  std::string escaped_title;
  for (const char c : title) {
    if (c == '<') escaped_title += "&lt;";
    else if (c == '&') escaped_title += "&amp;";
    else if (static_cast<unsigned char>(c) >= 0x20) escaped_title += c;
  }
  html += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>intrinsic view: ";
  html += escaped_title;
  html += "</title>\n<meta name=\"generator\" content=\"intrinsic view (three.js ";
  html += A::three_js_version;
  html += ")\">\n<style>\nhtml,body{margin:0;height:100%;overflow:hidden;background:#fff;font:13px/1.35 sans-serif}\n"
          "#legend{position:absolute;top:8px;left:8px;padding:5px 8px;font-size:12px;background:rgba(255,255,255,.88);"
          "border:1px solid #bbb;border-radius:4px;color:#111}\n"
          "#legend .bar{margin:4px 0;padding:2px 6px;color:#000;background:linear-gradient(90deg,"
          "rgb(191,13,26) 0%,rgb(242,128,26) 33.3%,rgb(250,217,51) 50%,rgb(89,191,89) 75%,rgb(51,115,217) 100%)}\n</style>\n"
          "<script type=\"importmap\">{\"imports\":{\"three\":\"data:text/javascript;base64,";
  html += base64(A::three_module_js, A::three_module_js_size);
  html += "\",\"three/addons/controls/OrbitControls.js\":\"data:text/javascript;base64,";
  html += base64(A::orbit_controls_js, A::orbit_controls_js_size);
  html += "\"}}</script>\n<script type=\"application/json\" id=\"scene\">";
  html += scene_json(scene);
  html += "</script>\n</head>\n<body>\n<div id=\"legend\"><b>";
  html += escaped_title;
  html += "</b></div>\n<script type=\"module\">";
  html += view_page_script;
  html += "</script>\n</body>\n</html>\n";
  std::ofstream os(path, std::ios::binary | std::ios::trunc);
  if (!os) throw IT::Intrinsic_error("cannot open '" + path + "' for writing");
  os << html;
  os.flush();
  if (!os) throw IT::Intrinsic_error("cannot write '" + path + "'");
  return html.size();
}

} // namespace

#endif // INTRINSIC_CLI_VIEW_PAGE_H
