// The script of report.html (docs/report-html.md#what-the-page-shows). Plain ES2017, no
// modules, so the page works from file:// with no server. window.qtReport exposes the plot
// ids and a ready flag for the headless-browser test (tests/html/browser_check.py).
namespace quadtwist::html {

extern const char* const kPageScript;
const char* const kPageScript = R"js(
(function () {
'use strict';
const R = window.qtReport = {ready: false, plots: [], timePlots: [], errors: [], gl: false};
window.addEventListener('error', function (e) { R.errors.push(String(e.message)); });
const D = JSON.parse(document.getElementById('qt-data').textContent);
const $plots = document.getElementById('qt-plots');
const nav = document.getElementById('qt-nav');
function el(tag, attrs, text) {
  const e = document.createElement(tag);
  for (const k in (attrs || {})) e.setAttribute(k, attrs[k]);
  if (text !== undefined) e.textContent = text;
  return e;
}
function section(id, title) {
  const s = el('section', {id: 'sec-' + id});
  s.appendChild(el('h2', {}, title));
  $plots.appendChild(s);
  const a = el('a', {href: '#sec-' + id}, title);
  nav.appendChild(a);
  return s;
}
nav.appendChild(el('a', {href: '#report'}, 'Report'));
function finish() {
  R.ready = true;
  document.body.setAttribute('data-ready', '1');
}
if (typeof Plotly === 'undefined') {
  const b = document.getElementById('qt-banner');
  b.className = 'banner';
  b.textContent = 'The plotting library (assets/plotly.min.js) is missing next to this page: ' +
    'install npm, run "bash scripts/setup.sh", rebuild and run "quadtwist report DIR" again. ' +
    'The report\'s text and tables are below.';
  finish();
  return;
}
R.gl = (function () {
  try { const c = document.createElement('canvas'); return !!(c.getContext('webgl2') || c.getContext('webgl')); }
  catch (e) { return false; }
})();
// Time series as SVG paths ('scatter') unless ?gl=1: one WebGL context per panel costs more
// than it saves at 20 000 samples (docs/report-html.md#load-time).
const LINE = R.gl && /[?&]gl=1/.test(location.search) ? 'scattergl' : 'scatter';
const COLORS = ['#1f77b4', '#d62728', '#2ca02c', '#ff7f0e', '#9467bd', '#8c564b', '#e377c2', '#17becf', '#7f7f7f', '#bcbd22'];
const DASHES = ['solid', 'dot', 'dash', 'longdash', 'dashdot', 'longdashdot'];
const CONFIG = {responsive: true, displaylogo: false, scrollZoom: true};
const pending = [];
function plot(div, traces, layout) {
  layout = Object.assign({margin: {l: 60, r: 20, t: 36, b: 40}, height: 280,
    legend: {orientation: 'h', y: -0.22}, hovermode: 'closest'}, layout);
  if (R.plots.indexOf(div.id) < 0) R.plots.push(div.id);
  const p = Plotly.react(div, traces, layout, CONFIG);
  pending.push(p);
  return p;
}
function f32(b64) {
  const s = atob(b64), n = s.length, u = new Uint8Array(n);
  for (let i = 0; i < n; ++i) u[i] = s.charCodeAt(i);
  return new Float32Array(u.buffer);
}
function num(s) { return s === '' || s === undefined || s === null ? NaN : Number(s); }
function shq(s) { return /^[A-Za-z0-9_.,\/=:\[\]+-]+$/.test(s) ? s : "'" + String(s).replace(/'/g, "'\\''") + "'"; }
function wilson(k, n) {
  if (n <= 0) return [0, 1];
  const z = 1.959963984540054, p = k / n, z2 = z * z, d = 1 + z2 / n;
  const c = (p + z2 / (2 * n)) / d, h = z * Math.sqrt(p * (1 - p) / n + z2 / (4 * n * n)) / d;
  return [Math.max(0, c - h), Math.min(1, c + h)];
}
function band(x, lo, hi, color, name, group) {
  const xs = x.concat(x.slice().reverse()), ys = hi.concat(lo.slice().reverse());
  return {type: 'scatter', x: xs, y: ys, fill: 'toself', line: {width: 0}, hoverinfo: 'skip',
    fillcolor: color + '33', name: name, legendgroup: group, showlegend: false};
}

// ---- time series: every sample of each run, linked x axes --------------------------------
const GROUPS = [
  {id: 'position', title: 'Position and reference [m]', cols: ['x', 'x_d', 'y', 'y_d', 'z', 'z_d']},
  {id: 'attitude', title: 'Attitude and its command [rad]', cols: ['phi', 'phi_d', 'theta', 'theta_d', 'psi', 'psi_d']},
  {id: 'thrust', title: 'Thrust input u1 [N]', cols: ['u1']},
  {id: 'torques', title: 'Torque inputs u2, u3, u4 [N m]', cols: ['u2', 'u3', 'u4']},
  {id: 'sliding', title: 'Sliding variables s', cols: ['s_x', 's_y', 's_z', 's_phi', 's_theta', 's_psi']},
  {id: 'lambda1', title: 'Gains λ1', cols: ['lambda1_x', 'lambda1_y', 'lambda1_z', 'lambda1_phi', 'lambda1_theta', 'lambda1_psi']},
  {id: 'lambda2', title: 'Gains λ2', cols: ['lambda2_x', 'lambda2_y', 'lambda2_z', 'lambda2_phi', 'lambda2_theta', 'lambda2_psi']},
  {id: 'rotors', title: 'Rotor thrusts f1…f4 [N]', cols: ['f1', 'f2', 'f3', 'f4']},
  {id: 'wind', title: 'Wind [m/s]', cols: ['wind_x', 'wind_y', 'wind_z']}
];
const runs = D.runs || [];
const cache = {};
function col(ri, name) {
  const key = ri + ':' + name;
  if (!(key in cache)) cache[key] = runs[ri].cols[name] ? f32(runs[ri].cols[name]) : null;
  return cache[key];
}
let syncing = false;
function linkX(div) {
  div.on('plotly_relayout', function (ev) {
    if (syncing) return;
    let upd = null;
    if (ev['xaxis.range[0]'] !== undefined) upd = {'xaxis.range': [ev['xaxis.range[0]'], ev['xaxis.range[1]']]};
    else if (ev['xaxis.range']) upd = {'xaxis.range': ev['xaxis.range']};
    else if (ev['xaxis.autorange']) upd = {'xaxis.autorange': true};
    if (!upd) return;
    syncing = true;
    const others = R.timePlots.filter(function (id) { return id !== div.id; }).map(function (id) {
      return Plotly.relayout(document.getElementById(id), upd);
    });
    Promise.all(others).then(function () { syncing = false; }, function () { syncing = false; });
  });
}
if (runs.length > 0) {
  const s = section('series', 'Time series');
  s.appendChild(el('p', {class: 'hint'}, 'Every logged sample. Drag to zoom (the x axes are linked), ' +
    'double-click to reset, scroll to zoom, shift-drag to pan; click a legend entry to hide a curve.'));
  const chooser = el('div', {class: 'runs', id: 'qt-runs'});
  const initial = D.kind === 'compare' || D.kind === 'run' ? runs.length : 1;
  runs.forEach(function (r, i) {
    const lab = el('label');
    const box = el('input', {type: 'checkbox', 'data-run': String(i)});
    box.checked = i < initial;
    lab.appendChild(box);
    lab.appendChild(document.createTextNode(' ' + r.name + (r.status && r.status !== 'ok' ? ' (' + r.status + ')' : '')));
    chooser.appendChild(lab);
  });
  if (runs.length > 1) s.appendChild(chooser);
  const divs = {};
  GROUPS.forEach(function (g) {
    const d = el('div', {class: 'plot', id: 'plot-' + g.id});
    s.appendChild(d);
    divs[g.id] = d;
  });
  const s3 = section('trajectory', '3-D trajectory');
  s3.appendChild(el('p', {class: 'hint'}, 'Drag to rotate, scroll to zoom, right-drag to pan.'));
  const d3 = el('div', {class: 'plot3d', id: 'plot-trajectory3d'});
  s3.appendChild(d3);
  function selected() {
    return Array.prototype.filter.call(chooser.querySelectorAll('input'), function (b) { return b.checked; })
      .map(function (b) { return Number(b.getAttribute('data-run')); });
  }
  function drawRuns() {
    const sel = selected();
    const multi = sel.length > 1;
    GROUPS.forEach(function (g) {
      const traces = [];
      sel.forEach(function (ri, k) {
        const t = col(ri, 't');
        g.cols.forEach(function (c, j) {
          const y = col(ri, c);
          if (!y || !t) return;
          const ref = c.endsWith('_d');
          if (multi && ref && k > 0) return;  // the reference once
          const color = multi ? (ref ? '#555' : COLORS[k % COLORS.length]) : COLORS[Math.floor(j / (g.cols.length > 3 && g.cols.some(function (x) { return x.endsWith('_d'); }) ? 2 : 1)) % COLORS.length];
          const dash = multi ? (ref ? 'dot' : DASHES[(ref ? 0 : g.cols.filter(function (x) { return !x.endsWith('_d'); }).indexOf(c)) % DASHES.length]) : (ref ? 'dash' : 'solid');
          traces.push({type: LINE, mode: 'lines', x: t, y: y, name: (multi ? runs[ri].name + ' ' : '') + c,
            line: {width: 1.2, color: color, dash: dash}, legendgroup: multi ? runs[ri].name : c});
        });
      });
      const d = divs[g.id];
      if (traces.length === 0) {
        d.style.display = 'none';
        const i = R.timePlots.indexOf(d.id);
        if (i >= 0) R.timePlots.splice(i, 1);
        return;
      }
      d.style.display = '';
      const first = !d.classList.contains('js-plotly-plot');
      const range = first || !d._fullLayout ? undefined : d._fullLayout.xaxis.range;
      const layout = {title: {text: g.title, font: {size: 14}}, xaxis: {title: {text: 't [s]'}}, uirevision: 'keep'};
      if (range && !d._fullLayout.xaxis.autorange) layout.xaxis.range = range.slice();
      plot(d, traces, layout).then(function () { if (first) linkX(d); });
      if (R.timePlots.indexOf(d.id) < 0) R.timePlots.push(d.id);
    });
    if (!R.gl) {
      d3.textContent = 'The 3-D view needs WebGL, which this browser does not offer.';
      return;
    }
    const t3 = [];
    sel.forEach(function (ri, k) {
      const x = col(ri, 'x'), y = col(ri, 'y'), z = col(ri, 'z');
      if (x && y && z) t3.push({type: 'scatter3d', mode: 'lines', x: x, y: y, z: z, name: runs[ri].name,
        line: {width: 4, color: COLORS[k % COLORS.length]}});
      if (k === 0 && col(ri, 'x_d')) t3.push({type: 'scatter3d', mode: 'lines', x: col(ri, 'x_d'), y: col(ri, 'y_d'),
        z: col(ri, 'z_d'), name: 'reference', line: {width: 3, color: '#555', dash: 'dash'}});
    });
    plot(d3, t3, {height: 560, margin: {l: 0, r: 0, t: 10, b: 0}, uirevision: 'keep',
      scene: {xaxis: {title: {text: 'x [m]'}}, yaxis: {title: {text: 'y [m]'}}, zaxis: {title: {text: 'z [m]'}},
        aspectmode: 'auto', camera: {eye: {x: 1.7, y: -1.7, z: 1.0}}}, legend: {orientation: 'h'}});
  }
  chooser.addEventListener('change', drawRuns);
  drawRuns();
}

// ---- campaigns: scatter per drawn key, success rate per key, envelopes -------------------
function flightCommand(c, i) {
  const cols = c.columns, ctrl = cols.controller[i], flight = cols.flight[i];
  const prefix = c.dir ? c.dir + '/' : '';
  // Folder names: every character outside [A-Za-z0-9_-] becomes '_' (docs/controller.md#law-names).
  const folder = String(ctrl).replace(/[^A-Za-z0-9_-]/g, '_');
  const worst = prefix + 'worst/' + folder + '/flight-' + flight + '.yaml';
  if (c.worstSet[worst]) return 'quadtwist run ' + worst;
  const parts = ['quadtwist run', shq(c.base)];
  (c.sets || []).forEach(function (s) { parts.push('--set ' + shq(s)); });
  const vectors = {};
  c.drawn.forEach(function (k) {
    const m = /^(.*)\[(\d+)\]$/.exec(k);
    if (m && c.vary.indexOf(m[1]) >= 0) {
      (vectors[m[1]] = vectors[m[1]] || []).push(cols[k][i]);
      return;
    }
    if (k === 'sweep' || k === 'sweep_value') return;
    parts.push('--set ' + shq(k + '=' + cols[k][i]));
  });
  for (const v in vectors) parts.push('--set ' + shq(v + '=[' + vectors[v].join(',') + ']'));
  if (cols.sweep && cols.sweep_value && cols.sweep[i] !== '') {
    cols.sweep[i].split(/[;+ ]+/).forEach(function (k) { if (k) parts.push('--set ' + shq(k + '=' + cols.sweep_value[i])); });
  }
  parts.push('--set seed=' + cols.seed[i], '--set controller.type=' + ctrl);
  return parts.join(' ');
}
R.command = function (ci, i) { return flightCommand(D.campaigns[ci], i); };
(D.campaigns || []).forEach(function (c, ci) {
  c.worstSet = {};
  (c.worst || []).forEach(function (w) { c.worstSet[w] = true; });
  const cols = c.columns, n = cols.flight ? cols.flight.length : 0;
  const title = 'Campaign' + (c.dir ? ' ' + c.dir : '');
  const s = section('campaign' + ci, title);
  const flights = {};
  for (let i = 0; i < n; ++i) flights[cols.flight[i]] = true;
  s.appendChild(el('p', {class: 'hint'}, Object.keys(flights).length + ' flights, ' + n + ' runs. Hover a point for its flight and the ' +
    'command that re-runs it (from this folder); click it to copy the command below.'));
  const cmd = el('pre', {class: 'cmd', id: 'cmd-campaign' + ci}, 'click a point');
  const controllers = [];
  for (let i = 0; i < n; ++i) if (controllers.indexOf(cols.controller[i]) < 0) controllers.push(cols.controller[i]);
  const texts = [];
  for (let i = 0; i < n; ++i) {
    texts.push('flight ' + cols.flight[i] + ' (' + cols.controller[i] + '), ' + cols.status[i] +
      (cols.steady_rmse_p ? ', steady RMSE ' + cols.steady_rmse_p[i] : '') + '<br>' + flightCommand(c, i));
  }
  const metric = cols.steady_rmse_p ? 'steady_rmse_p' : 'rmse_p';
  const keys = c.drawn.filter(function (k) { return k !== 'sweep' && k !== 'sweep_value'; });
  if (cols.sweep_value) keys.push('sweep_value');
  if (!keys.length) keys.push('flight');  // nothing drawn (a held-back set without vary)
  keys.forEach(function (k, kj) {
    const traces = [];
    let ymax = 0;
    for (let i = 0; i < n; ++i) { const y = num(cols[metric][i]); if (isFinite(y)) ymax = Math.max(ymax, y); }
    controllers.forEach(function (ctrl, j) {
      const ok = {x: [], y: [], text: [], idx: []}, bad = {x: [], y: [], text: [], idx: []};
      for (let i = 0; i < n; ++i) {
        if (cols.controller[i] !== ctrl) continue;
        const y = num(cols[metric][i]), dst = isFinite(y) ? ok : bad;
        dst.x.push(num(cols[k][i])); dst.y.push(isFinite(y) ? y : (ymax || 1) * 2); dst.text.push(texts[i]); dst.idx.push(i);
      }
      traces.push({type: 'scatter', mode: 'markers', x: ok.x, y: ok.y, text: ok.text, customdata: ok.idx,
        hovertemplate: '%{text}<extra></extra>', name: ctrl, marker: {color: COLORS[j % COLORS.length], size: 7}, legendgroup: ctrl});
      if (bad.x.length) traces.push({type: 'scatter', mode: 'markers', x: bad.x, y: bad.y, text: bad.text, customdata: bad.idx,
        hovertemplate: '%{text}<extra></extra>', name: ctrl + ' (no ' + metric + ': diverged or no steady window)',
        marker: {color: COLORS[j % COLORS.length], size: 9, symbol: 'x'}, legendgroup: ctrl});
    });
    const d = el('div', {class: 'plot', id: 'plot-campaign' + ci + '-scatter' + kj});
    s.appendChild(d);
    plot(d, traces, {title: {text: metric + ' against ' + k, font: {size: 14}}, xaxis: {title: {text: k}},
      yaxis: {type: 'log', title: {text: metric + ' [m]'}}, height: 320}).then(function () {
      d.on('plotly_click', function (ev) {
        const pt = ev.points && ev.points[0];
        if (pt && pt.customdata !== undefined) cmd.textContent = flightCommand(c, pt.customdata);
      });
    });
  });
  s.appendChild(cmd);
  // Success rate against each drawn key (bins of summary.json), with 95 % Wilson bands.
  const byKey = c.by_key || {};
  const binKeys = [];
  controllers.forEach(function (ctrl) { for (const k in (byKey[ctrl] || {})) if (binKeys.indexOf(k) < 0) binKeys.push(k); });
  binKeys.forEach(function (k, kj) {
    const traces = [];
    controllers.forEach(function (ctrl, j) {
      const bins = (byKey[ctrl] || {})[k];
      if (!bins || !bins.length) return;
      const x = [], y = [], lo = [], hi = [];
      bins.forEach(function (b) {
        const nn = b.flights, kk = Math.round(b.success_rate * nn), w = wilson(kk, nn);
        x.push((b.from + b.to) / 2); y.push(b.success_rate); lo.push(w[0]); hi.push(w[1]);
      });
      const color = COLORS[j % COLORS.length];
      traces.push(band(x, lo, hi, color, ctrl, ctrl));
      traces.push({type: 'scatter', mode: 'lines+markers', x: x, y: y, name: ctrl, legendgroup: ctrl, line: {color: color}});
    });
    if (!traces.length) return;
    const d = el('div', {class: 'plot', id: 'plot-campaign' + ci + '-success' + kj});
    s.appendChild(d);
    plot(d, traces, {title: {text: 'Success rate against ' + k + ' (bins; band: 95 % Wilson interval)', font: {size: 14}},
      xaxis: {title: {text: k}}, yaxis: {title: {text: 'success rate'}, range: [-0.02, 1.02]}, height: 300});
  });
  // Envelope curves (envelope.csv): success rate against the swept value, Wilson band.
  const env = c.envelope;
  if (env) {
    const names = Object.keys(env);
    function find(re) { for (const h of names) if (re.test(h)) return h; return null; }
    const kc = find(/^(sweep|key|sweep_key)$/) || names[0], vc = find(/^(value|sweep_value)$/) || names[1];
    const cc = find(/^controller$/), rc = find(/^(rate|success_rate)$/);
    const lc = find(/(wilson.*lo|lo.*wilson|^low$|wilson_low)/), hc = find(/(wilson.*hi|hi.*wilson|^high$|wilson_high)/);
    const mc = find(/median.*steady_rmse/);
    const sweeps = [];
    env[kc].forEach(function (k) { if (sweeps.indexOf(k) < 0) sweeps.push(k); });
    sweeps.forEach(function (sk, sj) {
      const tr = [], tm = [];
      const ctrls = [];
      env[cc].forEach(function (x, i) { if (env[kc][i] === sk && ctrls.indexOf(x) < 0) ctrls.push(x); });
      ctrls.forEach(function (ctrl, j) {
        const x = [], y = [], lo = [], hi = [], m = [];
        env[kc].forEach(function (k, i) {
          if (k !== sk || env[cc][i] !== ctrl) return;
          x.push(num(env[vc][i])); y.push(num(env[rc][i]));
          lo.push(lc ? num(env[lc][i]) : NaN); hi.push(hc ? num(env[hc][i]) : NaN); m.push(mc ? num(env[mc][i]) : NaN);
        });
        const color = COLORS[j % COLORS.length];
        if (lc && hc) tr.push(band(x, lo, hi, color, ctrl, ctrl));
        tr.push({type: 'scatter', mode: 'lines+markers', x: x, y: y, name: ctrl, legendgroup: ctrl, line: {color: color}});
        if (mc) tm.push({type: 'scatter', mode: 'lines+markers', x: x, y: m, name: ctrl, line: {color: color}});
      });
      const d = el('div', {class: 'plot', id: 'plot-campaign' + ci + '-envelope' + sj});
      s.appendChild(d);
      plot(d, tr, {title: {text: 'Envelope: success rate against ' + sk + ' (band: 95 % Wilson interval)', font: {size: 14}},
        xaxis: {title: {text: sk}}, yaxis: {title: {text: 'success rate'}, range: [-0.02, 1.02]}, height: 300});
      if (mc) {
        const d2 = el('div', {class: 'plot', id: 'plot-campaign' + ci + '-envelope-rmse' + sj});
        s.appendChild(d2);
        plot(d2, tm, {title: {text: 'Median steady RMSE against ' + sk, font: {size: 14}},
          xaxis: {title: {text: sk}}, yaxis: {type: 'log', title: {text: 'median steady RMSE [m]'}}, height: 300});
      }
    });
  }
});

// ---- tuning: the objective of every evaluation and the best so far -----------------------
if (D.kind !== 'falsify' && D.history && D.history.objective) {
  const h = D.history, s = section('tuning', 'Tuning convergence');
  const x = h.evaluation ? h.evaluation.map(num) : h.objective.map(function (_, i) { return i; });
  const traces = [{type: 'scatter', mode: 'markers', x: x, y: h.objective.map(num), name: 'objective',
    text: h.objective.map(function (_, i) {
      return Object.keys(h).filter(function (k) { return k !== 'objective'; }).map(function (k) { return k + ' = ' + h[k][i]; }).join('<br>');
    }), hovertemplate: 'objective %{y}<br>%{text}<extra></extra>', marker: {color: COLORS[0], size: 6}}];
  if (h.best_so_far) traces.push({type: 'scatter', mode: 'lines', x: x, y: h.best_so_far.map(num), name: 'best so far',
    line: {color: COLORS[1], shape: 'hv'}});
  const d = el('div', {class: 'plot', id: 'plot-tuning-history'});
  s.appendChild(d);
  plot(d, traces, {title: {text: 'Objective of every evaluation', font: {size: 14}}, xaxis: {title: {text: 'evaluation'}},
    yaxis: {type: 'log', title: {text: 'objective'}}, height: 320});
}

// ---- falsification: the robustness of every evaluation per run, the searched values coloured
// by it (docs/falsify.md#outputs); the worst point's flight is among the runs above ----------
if (D.kind === 'falsify' && D.history && D.history.controller) {
  const h = D.history, s = section('falsify', 'Falsification');
  // A falsification's page opens on its search; the worst point's flight follows.
  $plots.insertBefore(s, $plots.firstChild);
  const req = 'rho_' + (D.falsify && D.falsify.requirement ? D.falsify.requirement : '');
  const fixed = ['controller', 'run', 'evaluation', 'status'];
  const searched = Object.keys(h).filter(function (k) { return fixed.indexOf(k) < 0 && k.indexOf('rho_') !== 0; });
  const ctls = [];
  h.controller.forEach(function (c) { if (ctls.indexOf(c) < 0) ctls.push(c); });
  const rhoOf = function (i) { const v = num(h[req] ? h[req][i] : NaN); return isFinite(v) ? v : NaN; };
  ctls.forEach(function (c, ci) {
    const idx = [];
    h.controller.forEach(function (x, i) { if (x === c) idx.push(i); });
    const numbers = [];  // the runs of this controller
    idx.forEach(function (i) { if (numbers.indexOf(h.run[i]) < 0) numbers.push(h.run[i]); });
    let last = 1;
    const traces = numbers.map(function (r, ri) {
      const ii = idx.filter(function (i) { return h.run[i] === r; });
      ii.forEach(function (i) { last = Math.max(last, num(h.evaluation[i])); });
      return {type: 'scatter', mode: 'lines+markers', x: ii.map(function (i) { return num(h.evaluation[i]); }),
        y: ii.map(rhoOf), name: 'run ' + r, line: {color: COLORS[ri % COLORS.length], width: 1},
        marker: {size: 5, color: COLORS[ri % COLORS.length]}};
    });
    traces.push({type: 'scatter', mode: 'lines', x: [1, last], y: [0, 0], name: 'ρ = 0 (below: falsified)',
      line: {color: '#d62728', dash: 'dash'}});
    const d = el('div', {class: 'plot', id: 'plot-falsify' + ci + '-rho'});
    s.appendChild(d);
    plot(d, traces, {title: {text: c + ': robustness of every evaluation', font: {size: 14}},
      xaxis: {title: {text: 'evaluation'}}, yaxis: {title: {text: 'robustness ρ'}}, height: 320});
    searched.forEach(function (k, kj) {
      const d2 = el('div', {class: 'plot', id: 'plot-falsify' + ci + '-value' + kj});
      s.appendChild(d2);
      plot(d2, [{type: 'scatter', mode: 'markers', x: idx.map(function (i) { return num(h.evaluation[i]); }),
        y: idx.map(function (i) { return num(h[k][i]); }),
        text: idx.map(function (i) { return 'run ' + h.run[i] + ', ρ = ' + h[req][i]; }),
        hovertemplate: '%{y}<br>%{text}<extra></extra>',
        marker: {size: 6, color: idx.map(rhoOf), colorscale: 'RdYlBu', showscale: true,
          colorbar: {title: {text: 'ρ'}}}}],
        {title: {text: c + ': ' + k + ', coloured by robustness', font: {size: 14}},
          xaxis: {title: {text: 'evaluation'}}, yaxis: {title: {text: k}}, height: 260, showlegend: false});
    });
    // The worst point's flight (worst/LABEL/): each signal the requirement bounds, with its bound.
    const label = 'worst/' + c.replace(/[^A-Za-z0-9_-]/g, '_');
    const ri = runs.findIndex(function (r) { return r.name === label; });
    const formula = D.falsify && D.falsify.formula ? D.falsify.formula : '';
    const re = /([A-Za-z_][A-Za-z0-9_]*)\s*(<=|>=|<|>)\s*(-?[0-9]*\.?[0-9]+(?:[eE][-+]?[0-9]+)?)/g;
    let m;
    let ai = 0;
    while (ri >= 0 && (m = re.exec(formula)) !== null) {
      const t = col(ri, 't'), y = col(ri, m[1]);
      if (!t || !y) continue;
      const bound = Number(m[3]);
      const d3 = el('div', {class: 'plot', id: 'plot-falsify' + ci + '-bound' + ai++});
      s.appendChild(d3);
      plot(d3, [{type: LINE, mode: 'lines', x: t, y: y, name: m[1], line: {width: 1.2, color: COLORS[0]}},
        {type: 'scatter', mode: 'lines', x: [t[0], t[t.length - 1]], y: [bound, bound],
          name: m[2] + ' ' + m[3], line: {color: '#d62728', dash: 'dash'}}],
        {title: {text: c + ', the lowest point flown again: ' + m[1] + ' against its bound', font: {size: 14}},
          xaxis: {title: {text: 't [s]'}}, yaxis: {title: {text: m[1]}}, height: 280});
    }
  });
}

Promise.all(pending).then(finish, function (e) { R.errors.push(String(e)); finish(); });
})();
)js";

}  // namespace quadtwist::html
