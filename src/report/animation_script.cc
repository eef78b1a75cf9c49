#include "report/animation_script.h"

namespace sixbar::report {

const char* const kErrorRecorderScript = R"JS(
window.reportErrors = [];
window.recordReportError = function (message) {
  window.reportErrors.push(String(message));
  document.documentElement.setAttribute('data-report-errors', String(window.reportErrors.length));
  var list = document.getElementById('report-errors');
  if (list) {
    var item = document.createElement('li');
    item.textContent = String(message);
    list.appendChild(item);
    list.hidden = false;
  }
};
window.addEventListener('error', function (e) {
  window.recordReportError((e.message || 'error') + ' (' + (e.filename || 'page') + ':' + (e.lineno || 0) + ')');
});
window.addEventListener('unhandledrejection', function (e) {
  window.recordReportError('unhandled rejection: ' + e.reason);
});
(function () {
  var original = console.error;
  console.error = function () {
    window.recordReportError(Array.prototype.join.call(arguments, ' '));
    original.apply(console, arguments);
  };
})();
)JS";

const char* const kAnimationScript = R"JS(
(function () {
  var source = document.getElementById('animation-data');
  if (!source) return;
  var data = JSON.parse(source.textContent);
  var n = data.theta.length;
  if (n === 0) return;
  var NS = 'http://www.w3.org/2000/svg';
  function element(parent, name, attributes) {
    var e = document.createElementNS(NS, name);
    for (var key in attributes) e.setAttribute(key, attributes[key]);
    parent.appendChild(e);
    return e;
  }
  // A map from data (x, y) to the SVG's box, one scale for both axes, y up.
  function fitting(points, width, height, pad) {
    var xmin = Infinity, xmax = -Infinity, ymin = Infinity, ymax = -Infinity;
    points.forEach(function (p) {
      xmin = Math.min(xmin, p[0]); xmax = Math.max(xmax, p[0]);
      ymin = Math.min(ymin, p[1]); ymax = Math.max(ymax, p[1]);
    });
    var scale = Math.min((width - 2 * pad) / Math.max(xmax - xmin, 1e-9),
                         (height - 2 * pad) / Math.max(ymax - ymin, 1e-9));
    var x0 = (width - scale * (xmax - xmin)) / 2, y0 = (height - scale * (ymax - ymin)) / 2;
    return function (p) { return [x0 + scale * (p[0] - xmin), height - y0 - scale * (p[1] - ymin)]; };
  }
  function text(points) {
    return points.map(function (q) { return q[0].toFixed(2) + ',' + q[1].toFixed(2); }).join(' ');
  }
  var drawers = [];

  var views = [{name: 'lateral', h: 1, v: 2}, {name: 'cephalad', h: 0, v: 2}, {name: 'dorsal', h: 0, v: 1}];
  if (data.chain.length === n) views.forEach(function (view) {
    var svg = document.getElementById('wing-' + view.name);
    if (!svg) return;
    var project = function (p) { return [p[view.h], p[view.v]]; };
    var all = [];
    data.chain.forEach(function (frame) { frame.forEach(function (p) { all.push(project(p)); }); });
    var map = fitting(all, 320, 320, 24);
    var trace = data.chain.map(function (f) { return map(project(f[3])); });
    element(svg, 'polyline', {points: text(trace), 'class': 'trace'});
    var shoulder = map(project(data.chain[0][0]));
    element(svg, 'circle', {cx: shoulder[0], cy: shoulder[1], r: 5, 'class': 'ground'});
    var chain = element(svg, 'polyline', {id: 'wing-' + view.name + '-chain', 'class': 'chain'});
    var joints = [0, 1, 2, 3].map(function () { return element(svg, 'circle', {r: 3.5, 'class': 'joint'}); });
    drawers.push(function (i) {
      var placed = data.chain[i].map(function (p) { return map(project(p)); });
      chain.setAttribute('points', text(placed));
      joints.forEach(function (c, k) {
        c.setAttribute('cx', placed[k][0].toFixed(2));
        c.setAttribute('cy', placed[k][1].toFixed(2));
      });
    });
  });

  data.generators.forEach(function (g) {
    var svg = document.getElementById('generator-' + g.joint);
    if (!svg || g.frames.length !== n) return;
    var all = [];
    g.frames.forEach(function (f) { f.forEach(function (p) { all.push(p); }); });
    var map = fitting(all, 240, 240, 16);
    var output = element(svg, 'polygon', {'class': 'output'});
    var coupler = element(svg, 'polygon', {'class': 'coupler'});
    var dyadG = element(svg, 'polyline', {'class': 'dyad'});
    var dyadH = element(svg, 'polyline', {'class': 'dyad'});
    var crank = element(svg, 'polyline', {id: 'generator-' + g.joint + '-crank', 'class': 'crank'});
    [0, 1].forEach(function (k) {  // the ground pivots A and B stay put
      var p = map(g.frames[0][k]);
      element(svg, 'circle', {cx: p[0], cy: p[1], r: 5, 'class': 'ground'});
    });
    drawers.push(function (i) {
      var p = g.frames[i].map(map);  // A, B, C, D, F, G, H
      crank.setAttribute('points', text([p[0], p[2]]));
      output.setAttribute('points', text([p[1], p[3], p[4]]));
      coupler.setAttribute('points', text([p[2], p[5], p[6]]));
      dyadG.setAttribute('points', text([p[3], p[5]]));
      dyadH.setAttribute('points', text([p[4], p[6]]));
    });
  });

  var slider = document.getElementById('frame-slider');
  var label = document.getElementById('frame-label');
  var button = document.getElementById('frame-play');
  var frame = 0, playing = true, last = 0;
  slider.max = String(n - 1);
  function show(i) {
    frame = ((i % n) + n) % n;
    drawers.forEach(function (d) { d(frame); });
    slider.value = String(frame);
    label.textContent = 'frame ' + frame + ' of ' + n + ', crank angle ' +
                        (data.theta[frame] * 180 / Math.PI).toFixed(1) + '\u00b0';
    document.documentElement.setAttribute('data-animation-frame', String(frame));
  }
  function setPlaying(on) { playing = on; button.textContent = on ? 'pause' : 'play'; }
  function fromHash() {
    var m = /frame=(\d+)/.exec(location.hash);
    if (!m) return false;
    setPlaying(false);
    show(parseInt(m[1], 10));
    return true;
  }
  slider.addEventListener('input', function () { setPlaying(false); show(parseInt(slider.value, 10)); });
  button.addEventListener('click', function () { setPlaying(!playing); });
  window.addEventListener('hashchange', fromHash);
  if (!fromHash()) show(0);
  function tick(time) {
    if (playing && time - last > 40) { last = time; show(frame + 1); }
    requestAnimationFrame(tick);
  }
  requestAnimationFrame(tick);
  document.documentElement.setAttribute('data-animation-ready', '1');
})();
)JS";

const char* const kReadyScript = R"JS(
if (typeof window.recordReportError === 'function') document.documentElement.setAttribute('data-report-ready', '1');
)JS";

}  // namespace sixbar::report
