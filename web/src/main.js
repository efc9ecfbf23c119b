// seatsim report.html front end: builds the page from the three data blocks the C++ assembler
// (src/report/report_html.cpp) embeds. Layout: header, time bar (play, slider, views; sticky),
// 3D view, plots, then the summary tables.
import './style.css';
import { readJsonBlock, decodeChannels, formatNumber } from './data.js';
import { el, section, note } from './dom.js';
import { renderHeader, renderSummary } from './summary.js';
import { Plots } from './plots.js';
import { View3D } from './view3d.js';

const kSpeeds = [0.01, 0.02, 0.05, 0.1, 0.25, 1]; // playback speed, simulated s per real s

function start() {
  const summary = readJsonBlock('seatsim-summary') ?? {};
  const model = readJsonBlock('seatsim-model') ?? {};
  const limits = readJsonBlock('seatsim-limits') ?? {};
  const ch = decodeChannels(readJsonBlock('seatsim-channels'));
  const time = ch.col.get('time_s');
  const app = document.getElementById('app');
  app.textContent = '';
  document.title = `seatsim — ${summary.case?.name ?? 'report'}`;
  app.appendChild(renderHeader(summary));

  // Time bar.
  const slider = el('input', { type: 'range', id: 'time-slider', min: '0', max: String(Math.max(0, ch.rows - 1)), value: '0', step: '1', 'aria-label': 'time' });
  const timeText = el('span', { id: 'time-text', class: 'time-text' });
  const play = el('button', { id: 'play', type: 'button', text: 'Play' });
  const speed = el('select', { id: 'speed', 'aria-label': 'playback speed' },
    kSpeeds.map((s) => el('option', { value: String(s), text: `${s}×`, ...(s === 0.05 ? { selected: 'selected' } : {}) })));
  const views = ['side', 'front', 'top'].map((v) => el('button', { type: 'button', class: 'view-button', 'data-view': v, text: v[0].toUpperCase() + v.slice(1) }));
  app.appendChild(el('div', { class: 'timebar', id: 'timebar' }, [play, slider, timeText, el('label', {}, ['speed ', speed]), el('span', { class: 'views' }, ['view: ', ...views])]));

  const main = el('main');
  app.appendChild(main);
  const viewBox = el('div', { id: 'view3d', class: 'view3d' });
  const viewNotes = el('div', { id: 'view3d-notes' });
  const legend = el('div', { class: 'legend' });
  main.appendChild(section('scene', '3D view (aircraft axes: x forward, y left, z up)', [viewBox, legend, viewNotes]));
  const plotBox = el('div', { id: 'plots', class: 'plots' });
  main.appendChild(section('plots-section', 'Time histories', [
    note('Drag across a plot to zoom, double-click to reset; hover for values; click to move the 3D view to that time.'), plotBox]));
  for (const s of renderSummary(summary, model, ch)) main.appendChild(s);
  main.appendChild(el('footer', { text: `seatsim ${summary.seatsim_version ?? ''} — report built from channels.csv, summary.json and model.json. Plots: uPlot (MIT, © Leon Sorokin); 3D: three.js (MIT, © three.js authors).` }));

  let frame = 0;
  const view = new View3D(ch, summary, model);
  let viewError = null;
  const plots = new Plots(ch, summary, model, limits, (i) => setFrame(i));
  const missing = plots.build(plotBox);
  try {
    view.build(viewBox);
  } catch (e) {
    viewError = String(e?.message ?? e);
    viewBox.appendChild(note(`The 3D view could not start: ${viewError}`, 'note error'));
  }
  if (view.missing.length) viewNotes.appendChild(note(`Not in this run: ${view.missing.join('; ')}.`));
  if (view.maxTension !== undefined && view.belts?.length) {
    legend.append(
      el('span', { class: 'key' }, ['belt tension ', el('span', { class: 'ramp' }), ` 0 … ${formatNumber(view.maxTension)} N`]),
      el('span', { class: 'key' }, ['head path ', el('span', { class: 'swatch head' })]),
      el('span', { class: 'key' }, ['contact event (seat, floor, cabin) ', el('span', { class: 'swatch contact' })]),
      el('span', { class: 'key', text: 'drag to rotate, wheel to zoom, right-drag to pan' }));
  }

  function setFrame(i) {
    frame = Math.max(0, Math.min(ch.rows - 1, i | 0));
    slider.value = String(frame);
    timeText.textContent = `t = ${time[frame].toFixed(4)} s`;
    if (!viewError) view.setFrame(frame);
    plots.setTimeIndex(frame);
  }
  slider.addEventListener('input', () => { stop(); setFrame(Number(slider.value)); });
  for (const b of views) b.addEventListener('click', () => { if (!viewError) view.setView(b.dataset.view); });

  // Playback in slowed simulated time.
  let playing = false; let last = 0; let simT = 0;
  function tick(now) {
    if (!playing) return;
    simT += ((now - last) / 1000) * Number(speed.value);
    last = now;
    let i = frame;
    while (i + 1 < ch.rows && time[i + 1] <= simT) ++i;
    setFrame(i);
    if (i >= ch.rows - 1) { stop(); return; }
    requestAnimationFrame(tick);
  }
  function stop() { playing = false; play.textContent = 'Play'; }
  play.addEventListener('click', () => {
    if (playing) { stop(); return; }
    if (frame >= ch.rows - 1) setFrame(0);
    playing = true; play.textContent = 'Pause'; simT = time[frame]; last = performance.now();
    requestAnimationFrame(tick);
  });
  window.addEventListener('resize', () => { if (!viewError) view.resize(); plots.resize(); });

  setFrame(0);
  // What a test (tests/report/browser_test.mjs) or a curious user can inspect.
  window.seatsimReport = {
    ready: true,
    rows: ch.rows,
    channels: ch.names.length,
    viewError,
    missingPlots: missing.map((g) => g.id),
    plots: plots.plots.map((p) => ({ id: p.id, title: p.title, unit: p.unit, names: p.names })),
    setFrame,
    get frame() { return frame; },
    plotScale: (id) => plots.scale(id),
    view: () => (viewError ? null : view.state()),
  };
}

try {
  start();
} catch (e) {
  const app = document.getElementById('app');
  if (app) app.appendChild(el('p', { class: 'note error', text: `The report could not be built: ${e?.message ?? e}` }));
  throw e;
}
