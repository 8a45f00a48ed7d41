// The live page: polls /api/state about 20 times a second, fetches a pane's JPEG when the
// server has a newer one, and draws the raster and the picked signals on canvases.
'use strict';

const client = Array.from(crypto.getRandomValues(new Uint32Array(2)), (x) => x.toString(36)).join('');
const palette = ['#4fc3f7', '#ff8a65', '#aed581', '#ba68c8', '#ffd54f', '#4db6ac', '#f06292', '#90a4ae'];
const signalWindowS = 10;
const maxEventRows = 300;

let info = null;
let last = null;                 // the latest state
let spikes = [];                 // [t_ms, neuron] in the raster window
let spikesAfter = -1, eventsAfter = -1;
const history = new Map();       // signal index → [[t_s, value], …]
const panes = [];                // {img, seq, loading}
const sounds = [];               // an Audio per clip of the scene's sounds
let over = false;
let primed = false;              // the events from before the page opened are in

const $ = (id) => document.getElementById(id);
const api = (path) => `/api/${path}${path.includes('?') ? '&' : '?'}client=${client}`;
// the address the run printed carries the token; the server also keeps it in a cookie for the
// images and sounds, which a page cannot give headers
const token = new URLSearchParams(location.search).get('token') || '';
const nativeFetch = window.fetch.bind(window);
window.fetch = (url, init = {}) => nativeFetch(url, { ...init, headers: { ...(init.headers || {}), 'X-NeuroLoop-Token': token } });
const refusal = (status) => status === 403 ? 'refused: open the address the run printed (it has the token)'
  : status === 503 ? 'too many pages open on this run' : `server says ${status}`;

async function control(what) {
  const r = await fetch(api(what), { method: 'POST' });
  if (!r.ok) console.warn(`${what}: HTTP ${r.status}`);
}

function setUp() {
  $('scene').textContent = info.name;
  $('window').textContent = info.raster_window_s;
  const box = $('panes');
  info.panes.forEach((p, i) => {
    const fig = document.createElement('figure');
    const img = document.createElement('img');
    img.id = `pane-${i}`;
    img.width = Math.max(p.width, 240);
    img.height = Math.round(img.width * p.height / p.width);
    img.alt = p.name;
    const cap = document.createElement('figcaption');
    cap.textContent = `${p.name} (${p.kind === 'dvs' ? 'DVS events: ON green, OFF red' : 'camera'}, ${p.width}×${p.height})`;
    fig.append(img, cap);
    box.append(fig);
    const pane = { img, seq: 0, loading: false };
    img.onload = img.onerror = () => { pane.loading = false; };
    panes.push(pane);
  });
  const picker = $('signal-picker');
  info.signals.forEach((name, i) => {
    const o = document.createElement('option');
    o.value = i;
    o.textContent = name;
    o.selected = info.default_signals.includes(name);
    picker.append(o);
  });
  const rates = $('rates').tBodies[0];
  info.populations.forEach((p, i) => {
    const tr = rates.insertRow();
    tr.innerHTML = `<td><span class="swatch" style="background:${palette[i % palette.length]}"></span></td><td>${p.size}</td><td id="rate-${i}">0</td>`;
    tr.cells[0].append(p.name);
  });
  $('pause').onclick = () => control('pause');
  $('resume').onclick = () => control('resume');
  $('step').onclick = () => control('step');
  $('stop').onclick = () => control('stop');
  $('realtime').onchange = (e) => control(`realtime?on=${e.target.checked ? 1 : 0}`);
  info.sounds.forEach((s, i) => { sounds.push(new Audio(api(`sound/${i}.wav`))); });
  $('sound').disabled = !info.sounds.length;
  setUpWebcams(info, api);
}

function picked() {
  return Array.from($('signal-picker').selectedOptions, (o) => Number(o.value));
}

function update(s) {
  const fresh = !last || s.seq !== last.seq;
  last = s;
  const t = $('sim-time');
  t.textContent = `${s.t_s.toFixed(3)} s`;
  t.dataset.t = s.t_s;
  t.dataset.steps = s.steps;
  $('rtf').textContent = s.paused || s.over ? '–' : s.rtf.toFixed(2);
  $('dropped').textContent = s.dropped;
  $('clients').textContent = s.clients;
  const lag = s.lag_ms;
  $('lag').textContent = s.realtime ? `${lag.median.toFixed(1)} / ${lag.p99.toFixed(1)} / ${lag.max.toFixed(1)} ms` : 'not paced';
  const status = $('status');
  status.textContent = s.over ? (s.stopped ? 'stopped' : 'over') : s.paused ? 'paused' : 'running';
  status.className = s.over ? 'over' : s.paused ? 'paused' : '';
  if (document.activeElement !== $('realtime')) $('realtime').checked = s.realtime;
  s.frame_seq.forEach((seq, i) => {
    const p = panes[i];
    if (seq > p.seq && !p.loading) {
      p.loading = true;
      p.seq = seq;
      p.img.src = api(`pane/${i}.jpg?seq=${seq}`);
    }
  });
  for (const sp of s.spikes) spikes.push(sp);
  if (s.spikes.length) spikesAfter = s.spikes[s.spikes.length - 1][0];
  const oldest = s.t_s * 1000 - info.raster_window_s * 1000;
  let cut = 0;
  while (cut < spikes.length && spikes[cut][0] < oldest) cut++;
  if (cut) spikes = spikes.slice(cut);
  s.rates_hz.forEach((r, i) => { $(`rate-${i}`).textContent = r.toFixed(1); });
  if (fresh) {
    for (const i of picked()) {
      if (!history.has(i)) history.set(i, []);
      const h = history.get(i);
      if (!h.length || h[h.length - 1][0] < s.t_s) h.push([s.t_s, s.signals[i]]);
      while (h.length && h[0][0] < s.t_s - signalWindowS) h.shift();
    }
  }
  addEvents(s.events);
  drawRaster();
  drawSignals();
}

function addEvents(events) {
  const live = primed && $('sound').checked;
  primed = true;
  if (!events.length) return;
  eventsAfter = events[events.length - 1][0];
  const body = $('events').tBodies[0];
  // the rows from before the page opened stay silent; a browser may refuse to play before a click
  for (const [, tMs, source, what, detail, sound] of events) {
    if (live && sound >= 0) sounds[sound].cloneNode().play().catch(() => {});
    if (what === 'sequence') {
      $('behaviour').textContent = detail;
      $('behaviour').dataset.sequence = detail;
    }
    const tr = body.insertRow(0);
    for (const x of [tMs.toFixed(1), source, what, detail]) tr.insertCell().textContent = x;
  }
  while (body.rows.length > maxEventRows) body.deleteRow(-1);
}

function drawRaster() {
  const c = $('raster'), g = c.getContext('2d');
  g.clearRect(0, 0, c.width, c.height);
  const n = Math.max(1, info.n_neurons), w = info.raster_window_s * 1000, t1 = last.t_s * 1000, t0 = t1 - w;
  const pop = (neuron) => info.populations.findIndex((p) => neuron >= p.first && neuron < p.first + p.size);
  const dotH = Math.max(1, c.height / n);
  for (const [t, neuron] of spikes) {
    g.fillStyle = palette[pop(neuron) % palette.length];
    g.fillRect(((t - t0) / w) * c.width, (neuron / n) * c.height, 2, dotH);
  }
  g.strokeStyle = '#555';
  for (const p of info.populations) {
    const y = (p.first / n) * c.height;
    g.beginPath(); g.moveTo(0, y); g.lineTo(c.width, y); g.stroke();
  }
}

function drawSignals() {
  const c = $('signals'), g = c.getContext('2d');
  g.clearRect(0, 0, c.width, c.height);
  const chosen = picked();
  const legend = $('legend');
  legend.textContent = '';
  if (!chosen.length) return;
  const band = c.height / chosen.length, t1 = last.t_s, t0 = t1 - signalWindowS;
  chosen.forEach((i, k) => {
    const h = (history.get(i) || []).filter(([, v]) => v !== null);
    const colour = palette[k % palette.length];
    let lo = Math.min(...h.map(([, v]) => v)), hi = Math.max(...h.map(([, v]) => v));
    if (!h.length) lo = hi = 0;
    if (hi - lo < 1e-12) { lo -= 1; hi += 1; }
    g.strokeStyle = colour;
    g.beginPath();
    h.forEach(([t, v], j) => {
      const x = ((t - t0) / signalWindowS) * c.width, y = k * band + band - 4 - ((v - lo) / (hi - lo)) * (band - 8);
      if (j) g.lineTo(x, y); else g.moveTo(x, y);
    });
    g.stroke();
    const span = document.createElement('span');
    span.style.color = colour;
    const now = last.signals[i];
    span.textContent = `${info.signals[i]} = ${now === null ? 'not finite' : Number(now).toPrecision(4)} [${lo.toPrecision(3)}, ${hi.toPrecision(3)}]`;
    legend.append(span);
  });
}

async function poll() {
  try {
    const r = await fetch(api(`state?spikes_after=${spikesAfter}&events_after=${eventsAfter}`));
    if (r.ok) {
      const s = await r.json();
      update(s);
      over = s.over;
    } else {
      $('status').textContent = refusal(r.status);
    }
  } catch (e) {
    // the run ended and its server with it
    over = true;
    $('status').textContent = 'over';
  }
  if (!over) setTimeout(poll, 50);
}

(async () => {
  const r = await fetch(api('info'));
  if (!r.ok) {
    $('status').textContent = refusal(r.status);
    return;
  }
  info = await r.json();
  setUp();
  poll();
})();
