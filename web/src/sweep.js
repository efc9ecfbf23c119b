// seatsim sweep_report.html front end: built from the one data block the C++ assembler
// (src/sweep/sweep_result.cpp) embeds: the sweep's parameters, criteria (with the limit of the
// chosen rule), Spearman rank correlations and the points. Layout: header, influence ranking,
// then one scatter plot (uPlot) of the chosen criterion against each parameter, runs coloured by
// pass/fail against the rule's limit, the limit drawn as the pass/fail boundary.
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';
import './style.css';
import { readJsonBlock, formatNumber } from './data.js';
import { el, section, note, table } from './dom.js';

const kPass = '#17803d';
const kFail = '#c0262d';
const kOther = '#1f77b4';

function rhoCell(v) {
  if (v === null || v === undefined) return el('td', { class: 'num', text: '—' });
  const a = Math.min(1, Math.abs(v));
  const bg = v >= 0 ? `rgba(192,38,45,${0.08 + 0.6 * a})` : `rgba(31,119,180,${0.08 + 0.6 * a})`;
  return el('td', { class: 'num', style: `background:${bg}`, text: v.toFixed(3) });
}

// Criteria ordered by their strongest |rho|, those with a limit first.
function rankedCriteria(data) {
  const strength = (c) => Math.max(0, ...c.spearman_rho.map((v) => (v === null ? 0 : Math.abs(v))));
  return data.criteria.map((c, i) => ({ ...c, i, strength: strength(c) }))
    .sort((a, b) => (b.limit !== undefined) - (a.limit !== undefined) || b.strength - a.strength || a.key.localeCompare(b.key));
}

function scatter(box, data, ci, pi, width) {
  const p = data.parameters[pi];
  const c = data.criteria[ci];
  const xs = data.points.parameters[pi];
  const ys = data.points.criteria[ci];
  const idx = [];
  // Completed runs only (as the correlations): a failed run's criteria cover only part of the crash.
  const done = data.points.status;
  for (let i = 0; i < xs.length; ++i) if (done[i] === 'completed' && typeof xs[i] === 'number' && typeof ys[i] === 'number') idx.push(i);
  idx.sort((a, b) => xs[a] - xs[b]);
  const x = idx.map((i) => xs[i]);
  const limit = c.limit;
  const pass = idx.map((i) => (limit !== undefined && ys[i] <= limit ? ys[i] : null));
  const fail = idx.map((i) => (limit !== undefined && ys[i] > limit ? ys[i] : null));
  const other = idx.map((i) => (limit === undefined ? ys[i] : null));
  const dot = (stroke) => ({ show: true, size: 6, stroke, fill: stroke });
  const series = [{ label: `${p.key} (${p.unit || '1'})`, value: (u, v) => formatNumber(v) }];
  const cols = [x];
  if (limit !== undefined) {
    series.push({ label: 'pass', stroke: kPass, paths: () => null, points: dot(kPass) });
    series.push({ label: 'fail', stroke: kFail, paths: () => null, points: dot(kFail) });
    series.push({ label: `limit ${formatNumber(limit)} (${c.paragraph ?? data.rule})`, stroke: kFail, dash: [6, 4], width: 1.5, points: { show: false } });
    cols.push(pass, fail, x.map(() => limit));
  } else {
    series.push({ label: c.key, stroke: kOther, paths: () => null, points: dot(kOther) });
    cols.push(other);
  }
  const rho = c.spearman_rho[pi];
  const title = el('h3', { text: `${c.key} against ${p.key}` + (rho === null ? '' : `  (Spearman ρ = ${rho.toFixed(3)})`) });
  const holder = el('div');
  const card = el('div', { class: 'card plot' }, [title, holder]);
  box.appendChild(card);
  if (x.length === 0) {
    holder.appendChild(note('No completed run has both values.'));
    return null;
  }
  return new uPlot({
    width, height: 260, series,
    scales: { x: { time: false } },
    axes: [{ label: `${p.key} (${p.unit || '1'})` }, { label: c.key, size: 70 }],
    cursor: { drag: { x: true, y: true } },
  }, cols, holder);
}

function start() {
  const data = readJsonBlock('seatsim-sweep') ?? {};
  const app = document.getElementById('app');
  app.textContent = '';
  document.title = `seatsim sweep — ${data.name ?? ''}`;
  const counts = data.counts ?? {};
  app.appendChild(el('header', { class: 'top' }, [
    el('h1', {}, [el('span', { class: 'app', text: 'seatsim sweep · ' }), data.name ?? '']),
    el('span', { class: `status ${data.status === 'completed' ? 'completed' : 'interrupted'}`, text: data.status ?? '' }),
    el('p', { class: 'description', text: `${data.runs} runs: ${counts.completed ?? 0} completed, ${counts.failed ?? 0} failed, ` +
      `${counts.error ?? 0} refused, ${counts.not_run ?? 0} not run` + (data.rule ? `; pass/fail by ${data.rule}` : '; no rule chosen (rule: in the sweep file)') }),
  ]));
  const main = el('main');
  app.appendChild(main);

  const ranked = rankedCriteria(data);
  const headers = ['criterion', 'limit', ...data.parameters.map((p) => p.key)];
  const rows = ranked.map((c) => el('tr', {}, [el('td', { text: c.key }), el('td', { class: 'num', text: c.limit === undefined ? '' : formatNumber(c.limit) }),
    ...c.spearman_rho.map(rhoCell)]));
  main.appendChild(section('influence', 'Parameter influence (Spearman rank correlation ρ, completed runs)', [
    note('ρ near +1: the criterion rises with the parameter; near −1: it falls; near 0: no monotone influence. Criteria with a limit of the rule first, then by their strongest |ρ|.'),
    table(headers, rows, { id: 'influence-table' })]));

  const select = el('select', { id: 'criterion', 'aria-label': 'criterion' }, ranked.map((c) => el('option', { value: String(c.i), text: c.key })));
  const box = el('div', { id: 'scatter', class: 'plots' });
  main.appendChild(section('scatter-section', 'Criterion against each parameter', [
    el('label', {}, ['criterion ', select]), note('Drag to zoom, double-click to reset. Points: one completed run each; with a rule, green passes and red fails the limit (dashed line), the pass/fail boundary.'), box]));
  let plots = [];
  function draw() {
    for (const u of plots) if (u) u.destroy();
    box.textContent = '';
    const width = Math.max(360, Math.min(720, (box.clientWidth || 1000) / 2 - 30));
    plots = data.parameters.map((p, pi) => (p.numeric ? scatter(box, data, Number(select.value), pi, width) : null));
  }
  select.addEventListener('change', draw);
  if (ranked.length) draw();
  else box.appendChild(note('No completed run yet: nothing to plot.'));
  window.seatsimSweep = { ready: true, criteria: data.criteria.length, parameters: data.parameters.length, get plots() { return plots.filter(Boolean).length; } };
}

try {
  start();
} catch (e) {
  const app = document.getElementById('app');
  if (app) app.appendChild(el('p', { class: 'note error', text: `The sweep report could not be built: ${e?.message ?? e}` }));
  throw e;
}
