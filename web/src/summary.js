// The summary part of the page: case, configuration, injury criteria (with pass/fail when the
// run was checked against a rule), peaks, belt tensions, contacts, solver figures, warnings and
// assumptions. Everything comes from summary.json and model.json; the pulse figures are read off
// the aircraft channels.
import { el, table, section, note } from './dom.js';
import { formatNumber, unitOf } from './data.js';

function numCell(value, attrs = {}) {
  return el('td', { class: 'num', ...attrs, text: formatNumber(value) });
}

function kv(rows) {
  return table(['', ''], rows.filter(Boolean).map(([k, v]) =>
    el('tr', {}, [el('th', { scope: 'row', text: k }), el('td', { text: v })])), { class: 'kv' });
}

function describeValue(v) {
  if (v === null || v === undefined) return '—';
  if (typeof v === 'number') return formatNumber(v);
  if (typeof v === 'string') return v;
  if (Array.isArray(v)) return v.map(describeValue).join(', ');
  return Object.entries(v).map(([k, x]) => `${k}: ${describeValue(x)}`).join('; ');
}

// Peak of |a| of a channel and the time it occurs.
function peakOf(values, time) {
  let best = null;
  let at = null;
  for (let i = 0; i < values.length; ++i) {
    const v = values[i];
    if (v === null) continue;
    if (best === null || Math.abs(v) > Math.abs(best)) { best = v; at = time[i]; }
  }
  return { value: best, time: at };
}

function pulseDescription(ch) {
  const time = ch.col.get('time_s');
  const parts = [];
  for (const axis of ['x', 'y', 'z']) {
    const a = ch.col.get(`aircraft_a${axis}_g`);
    if (!a) continue;
    const p = peakOf(a, time);
    if (p.value !== null && p.value !== 0) {
      parts.push(`${axis}: peak ${formatNumber(p.value)} g at ${formatNumber(p.time)} s`);
    }
  }
  // Velocity change: from the aircraft velocity channels when written, else the trapezoidal
  // integral of the acceleration (a in g times kStandardGravity, 9.80665 m/s^2).
  const dv = [];
  for (const axis of ['x', 'y', 'z']) {
    const v = ch.col.get(`aircraft_v${axis}_m_s`);
    const a = ch.col.get(`aircraft_a${axis}_g`);
    let d = null;
    if (v && v[0] !== null && v[v.length - 1] !== null) d = v[v.length - 1] - v[0];
    else if (a) {
      d = 0;
      for (let i = 1; i < a.length; ++i) d += 0.5 * ((a[i] ?? 0) + (a[i - 1] ?? 0)) * (time[i] - time[i - 1]);
      d *= 9.80665;
    }
    if (d !== null && Math.abs(d) > 1e-9) dv.push(`Δv${axis} ${formatNumber(d)} m/s`);
  }
  if (!parts.length && !dv.length) return 'no aircraft acceleration channels in this run';
  return [...parts, ...dv].join('; ');
}

function configuration(summary, model, ch) {
  const segs = model.segments ?? [];
  const mass = segs.reduce((s, x) => s + (typeof x.mass_kg === 'number' ? x.mass_kg : 0), 0);
  const nSurf = segs.reduce((s, x) => s + (x.surfaces ? x.surfaces.length : 0), 0);
  const occ = model.occupant ?? {};
  const occupant = summary.occupant !== undefined ? describeValue(summary.occupant)
    : `${occ.type ? `${occ.type}, ` : ''}${formatNumber(typeof occ.mass_kg === 'number' ? occ.mass_kg : mass)} kg, ${segs.length} segments, ${nSurf} contact surfaces`;
  const seat = typeof summary.seat === 'string' ? summary.seat
    : model.seat ? `${model.seat.type ?? 'seat'}; planes ${(model.seat.planes ?? []).map((p) => p.name).join(', ') || 'none'}`
      : 'no seat in model.json';
  const belts = model.belts;
  const restraint = summary.restraint_system !== undefined ? describeValue(summary.restraint_system)
    : belts ? `${belts.configuration ? `${belts.configuration}; ` : ''}sections ${(belts.sections ?? []).map((s) => s.name).join(', ') || 'none'}; anchors ${Object.keys(belts.anchors ?? {}).join(', ') || 'none'}`
      : 'no belts in model.json';
  const pulse = summary.pulse !== undefined ? describeValue(summary.pulse) : pulseDescription(ch);
  const cabin = (model.cabin_planes ?? []).map((p) => p.name).join(', ');
  return section('configuration', 'Configuration', kv([
    ['Occupant', occupant],
    ['Seat', seat],
    ['Restraint', restraint],
    ['Pulse', pulse],
    ['Cabin planes', cabin || 'none'],
    ['Frame', model.frame ?? 'aircraft: x forward, y left, z up, m'],
  ]));
}

// The check tables of summary.json: `seatsim check DIR --rule R` stores checks.<R> = {rule,
// overall, rows}; a single {rule, rows} table is read too (src/report/rule_checks.cpp).
export function ruleTables(checks) {
  if (!checks || typeof checks !== 'object') return [];
  if (Array.isArray(checks.rows)) return [checks];
  return Object.entries(checks).filter(([, t]) => t && Array.isArray(t.rows)).map(([rule, t]) => ({ rule, ...t }));
}

const kVerdicts = { pass: 'PASS', fail: 'FAIL', not_applicable: 'n/a', missing: 'missing' };

// A value or limit of a checks row: a number, a flag (true/false: the condition holds or not),
// or null (the run has no such figure).
function checkCell(v, attrs) {
  if (typeof v === 'boolean') return el('td', { ...attrs, text: v ? 'yes' : 'no' });
  return numCell(v, attrs);
}

function checksTable(tbl, index) {
  const rows = tbl.rows.map((r, i) => {
    const verdict = r.status ? (kVerdicts[r.status] ?? r.status) : (r.pass ? 'PASS' : 'FAIL');
    return el('tr', { class: r.status ?? (r.pass ? 'pass' : 'fail'), 'data-check-index': String(i) }, [
      el('td', { text: r.criterion ?? '' }),
      checkCell(r.value, { 'data-field': 'value', 'data-criterion': r.criterion ?? '' }),
      checkCell(r.limit, { 'data-field': 'limit' }),
      el('td', { text: r.unit === 'flag' ? '' : (r.unit ?? '') }),
      numCell(r.margin, { 'data-field': 'margin' }),
      el('td', { class: 'verdict', text: verdict }),
      el('td', { text: r.paragraph ?? '' }),
    ]);
  });
  const failed = tbl.rows.some((r) => (r.status ? r.status === 'fail' : !r.pass));
  const incomplete = tbl.rows.some((r) => r.status === 'missing');
  const overall = tbl.overall ?? (failed ? 'fail' : 'pass');
  const text = overall === 'pass' ? 'All criteria met' : overall === 'fail' ? 'Criteria not met'
    : `${failed ? 'Criteria not met' : 'No criterion failed'}${incomplete ? '; some figures are missing' : ''}`;
  return [
    el('p', { class: overall === 'pass' ? 'verdict-line pass' : 'verdict-line fail', text: `${text} against ${tbl.rule ?? 'the rule given'}` }),
    table(['Criterion', 'Value', 'Limit', 'Unit', 'Margin', 'Result', 'Paragraph'], rows,
      { id: index === 0 ? 'checks-table' : `checks-table-${index}`, class: 'data checks', 'data-rule': tbl.rule ?? '' }),
  ];
}

// Units of the plain-number injury entries, from the key's suffix (hic_t1_s -> s,
// lumbar_compression_N -> N); criteria without a suffix (hic, si_head, dri) are dimensionless.
function injuryUnit(key) {
  const u = unitOf(key).unit;
  return u === '1' ? '' : u;
}

function injurySection(summary) {
  const out = [];
  const tables = ruleTables(summary.checks);
  tables.forEach((t, i) => out.push(...checksTable(t, i)));
  if (!tables.length) out.push(note('No certification rule was given for this run: values only, no pass/fail (seatsim check DIR --rule 14cfr25.562 adds it).'));
  const inj = summary.injury ?? {};
  const keys = Object.keys(inj);
  if (keys.length) {
    const rows = keys.map((k) => el('tr', { 'data-injury-key': k }, [
      el('td', { text: k }), numCell(inj[k], { class: 'num value' }), el('td', { text: injuryUnit(k) }),
    ]));
    out.push(el('h3', { text: 'All injury figures' }));
    out.push(table(['Quantity', 'Value', 'Unit'], rows, { id: 'injury-table', class: 'data' }));
  } else {
    out.push(note('summary.json holds no injury figures.'));
  }
  return section('injury', 'Injury criteria', out);
}

function peaksSection(summary) {
  const peaks = summary.peaks ?? {};
  const segs = Object.keys(peaks).filter((k) => k !== 'cfc');
  const out = [];
  if (segs.length) {
    out.push(table(['Segment', 'x (g)', 'y (g)', 'z (g)', 'resultant (g)'], segs.map((s) => el('tr', { 'data-peak': s }, [
      el('td', { text: s }), numCell(peaks[s].x_g), numCell(peaks[s].y_g), numCell(peaks[s].z_g), numCell(peaks[s].resultant_g),
    ])), { id: 'peaks-table', class: 'data' }));
    if (peaks.cfc !== undefined) out.push(note(`Filter classes: ${describeValue(peaks.cfc)}`));
  } else {
    out.push(note('summary.json holds no peak accelerations.'));
  }
  const tens = summary.restraint?.peak_tension_N ?? {};
  if (Object.keys(tens).length) {
    out.push(el('h3', { text: 'Peak belt tensions' }));
    out.push(table(['Belt section', 'Peak tension (N)'], Object.entries(tens).map(([k, v]) =>
      el('tr', { 'data-belt': k }, [el('td', { text: k }), numCell(v)])), { id: 'belt-table', class: 'data' }));
  }
  return section('peaks', 'Peak accelerations and belt loads', out);
}

function contactsSection(summary) {
  const list = summary.contacts;
  if (!list || !list.length) {
    return section('contacts', 'Contact events', note(list ? 'No contact event in this run.' : 'summary.json lists no contact events for this run.'));
  }
  return section('contacts', 'Contact events (seat pan, back, floor and cabin planes)', table(
    ['Surface', 'Plane', 'First contact (s)', 'Normal velocity (m/s)', 'Peak force (N)', 'Point (m, aircraft axes)'],
    list.map((c) => el('tr', {}, [
      el('td', { text: c.surface ?? c.segment_surface ?? '' }), el('td', { text: c.plane ?? '' }), numCell(c.t_first_s),
      numCell(c.normal_velocity_m_s), numCell(c.peak_force_N),
      el('td', { class: 'num', text: (c.point_m ?? []).map(formatNumber).join(', ') }),
    ])), { id: 'contacts-table', class: 'data' }));
}

// summary.json `seat` (a deformable seat's results: peak floor reactions, stroke, hinge events),
// shown as written, one line per key.
function seatSection(summary) {
  const seat = summary.seat;
  if (!seat || typeof seat !== 'object') return null;
  return section('seat-results', 'Seat structure', kv(Object.entries(seat).map(([k, v]) => [k, describeValue(v)])));
}

function runSection(summary, ch) {
  const s = summary.solver ?? {};
  return section('run', 'Run', kv([
    ['Status', summary.status ?? 'unknown'],
    summary.failure !== undefined ? ['Failure', describeValue(summary.failure)] : null,
    ['Simulated time', summary.duration_s !== undefined ? `${formatNumber(summary.duration_s)} s` : '—'],
    ['Solver', s.method ?? '—'],
    ['Steps', formatNumber(s.steps)],
    ['Right-hand-side evaluations', formatNumber(s.rhs_evaluations)],
    ['Rejected steps', formatNumber(s.rejected_steps)],
    ['Output', `${ch.rows} rows × ${ch.names.length} channels`],
    ['seatsim version', summary.seatsim_version ?? '—'],
  ]));
}

function warningsSection(summary) {
  const w = summary.warnings ?? [];
  return section('warnings', `Warnings (${w.length})`, w.length
    ? el('ul', { class: 'warnings' }, w.map((x) => el('li', { text: String(x) })))
    : note('The run reported no warnings.'));
}

function assumptionsSection(summary) {
  const a = summary.assumptions ?? [];
  return section('assumptions', `Assumptions (${a.length})`, a.length
    ? table(['Key', 'Value', 'Source'], a.map((x) => el('tr', {}, [
      el('td', { text: x.key ?? '' }), el('td', { text: describeValue(x.value) }), el('td', { text: x.source ?? '' }),
    ])), { id: 'assumptions-table', class: 'data' })
    : note('The run listed no assumptions.'));
}

export function renderHeader(summary) {
  const c = summary.case ?? {};
  const status = summary.status ?? 'unknown';
  return el('header', { class: 'top' }, [
    el('h1', {}, [el('span', { class: 'app', text: 'seatsim' }), ' ', el('span', { id: 'case-name', text: c.name ?? '(unnamed case)' })]),
    el('span', { class: `status ${status}`, text: status }),
    c.description ? el('p', { class: 'description', text: c.description }) : null,
    summary.failure !== undefined ? el('p', { class: 'failure', text: `Run stopped: ${describeValue(summary.failure)}` }) : null,
  ]);
}

export function renderSummary(summary, model, ch) {
  return [
    injurySection(summary),
    peaksSection(summary),
    configuration(summary, model, ch),
    seatSection(summary),
    runSection(summary, ch),
    contactsSection(summary),
    warningsSection(summary),
    assumptionsSection(summary),
  ].filter(Boolean);
}
